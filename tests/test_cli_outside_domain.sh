#!/bin/bash
# Triangle's rule for input outside the domain (issue 11 failure class 1): a hole point
# in the annulus between two squares eats the annulus; the outer square's vertices
# stay in the vertex list, in no triangle, its segments are in no triangle, and mesher
# (exit 0, a warning), checker (--stats "result: valid", area = the inner square's) and
# a re-check with `qtmesh check --input` agree. The same for 4 nested squares with
# alternating holes and for an isolated vertex outside the domain. -0.0 and 0.0 are
# one point. A mesh that lost a region fails the check (area_mismatch).
# Usage: bash test_cli_outside_domain.sh QTMESH DATA_DIR
Q=$1
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# square k: corners (+-k, +-k), vertices 4k-3 .. 4k
squares() { # squares N: the .poly vertex and segment sections of N nested squares
    local n=$1 k v
    echo "$((4 * n)) 2 0 0"
    for k in $(seq 1 "$n"); do
        v=$((4 * k - 3))
        echo "$v -$k -$k"; echo "$((v + 1)) $k -$k"; echo "$((v + 2)) $k $k"; echo "$((v + 3)) -$k $k"
    done
    echo "$((4 * n)) 0"
    for k in $(seq 1 "$n"); do
        v=$((4 * k - 3))
        echo "$v $v $((v + 1))"; echo "$((v + 1)) $((v + 1)) $((v + 2))"
        echo "$((v + 2)) $((v + 2)) $((v + 3))"; echo "$((v + 3)) $((v + 3)) $v"
    done
}

# 1. annulus hole: only the inner square [-1,1]^2 (area 4) is meshed
{ squares 2; echo "1"; echo "1 1.5 0"; } >"$T/annulus.poly"
"$Q" mesh "$T/annulus.poly" -o "$T/a.ele" --stats >"$T/out" 2>"$T/err" || bad "annulus: exit $?: $(cat "$T/err")"
grep -q "result: valid" "$T/out" || bad "annulus: --stats not valid: $(tail -5 "$T/out")"
grep -q "4 segments (the first: segment 5) have the domain on neither side" "$T/err" ||
    bad "annulus: no warning naming the outer square's segments: $(cat "$T/err")"
[ "$(head -1 "$T/a.node" | cut -d' ' -f1)" -ge 8 ] || bad "annulus: input vertices dropped from the .node"
for v in "-2 -2" "2 -2" "2 2" "-2 2"; do
    grep -Eq "^[0-9]+ ${v}( |$)" "$T/a.node" || bad "annulus: vertex ($v) not in the .node"
done
"$Q" check "$T/a.ele" --input "$T/annulus.poly" >"$T/out" 2>&1 || bad "annulus: check exit $?"
grep -Eq "input_points_outside +4 " "$T/out" || bad "annulus: check does not count 4 points outside"
grep -Eq "segments_outside +4 " "$T/out" || bad "annulus: check does not count 4 segments outside"
grep -Eq "domain_area +4 " "$T/out" || bad "annulus: domain area is not 4: $(grep domain_area "$T/out")"

# 2. four nested squares, holes in rings 2 and 4: meshed area 4 + (36 - 16) = 24
{ squares 4; echo "2"; echo "1 1.5 0"; echo "2 3.5 0"; } >"$T/nested.poly"
"$Q" mesh "$T/nested.poly" -o "$T/n.ele" --stats >"$T/out" 2>"$T/err" || bad "nested: exit $?: $(cat "$T/err")"
grep -q "result: valid" "$T/out" || bad "nested: not valid: $(tail -5 "$T/out")"
grep -Eq "domain_area +24 " "$T/out" || bad "nested: domain area is not 24: $(grep domain_area "$T/out")"
[ "$(head -1 "$T/n.node" | cut -d' ' -f1)" -ge 16 ] || bad "nested: input vertices dropped"

# 3. an isolated vertex outside the domain: kept, unused, with a warning
printf '5 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 3 3\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n' >"$T/iso.poly"
"$Q" mesh "$T/iso.poly" -o "$T/i.ele" --stats >"$T/out" 2>"$T/err" || bad "isolated: exit $?"
grep -q "result: valid" "$T/out" || bad "isolated: not valid"
grep -q "isolated vertices outside the domain" "$T/err" || bad "isolated: no warning"
grep -Eq "^5 3 3( |$)" "$T/i.node" || bad "isolated: vertex (3, 3) is not vertex 5 of the .node"

# 4. -0.0 and 0.0: one point, merged with a warning, the mesh valid against both
printf '5 2 0 0\n1 -0.0 0\n2 1 0\n3 1 1\n4 0 1\n5 0.0 0\n' >"$T/zero.node"
"$Q" mesh "$T/zero.node" -o "$T/z.ele" --stats >"$T/out" 2>"$T/err" || bad "zeros: exit $?"
grep -q "result: valid" "$T/out" || bad "zeros: not valid: $(tail -4 "$T/out")"
grep -q "duplicate" "$T/err" || bad "zeros: no duplicate warning"

# 4b. a segment split at input vertices with only some pieces bounding the domain (found
# by fuzz/fuzz_generate_pslg.c): the mesher's own check must accept the mesh
printf '7 2 0 0\n0 0 0\n1 100 0\n2 100 100\n3 0 100\n4 5 0\n5 30 30\n6 70 70\n4 0\n0 1 6\n1 0 1\n2 0 2\n3 2 3\n0\n' >"$T/part.poly"
"$Q" mesh "$T/part.poly" -o "$T/p.ele" --stats >"$T/out" 2>"$T/err" || bad "partly outside: exit $?: $(cat "$T/err")"
grep -q "result: valid" "$T/out" || bad "partly outside: not valid: $(tail -4 "$T/out")"

# 5. negative control: drop the last triangle of the annulus mesh -> area mismatch
n=$(head -1 "$T/a.ele" | cut -d' ' -f1)
{ echo "$((n - 1)) 3 0"; sed -n "2,${n}p" "$T/a.ele"; } >"$T/cut.ele"
cp "$T/a.node" "$T/cut.node"
"$Q" check "$T/cut.ele" --input "$T/annulus.poly" >"$T/out" 2>&1 && bad "a mesh missing a triangle passed"
grep -Eq "area_mismatch +1 +FAIL" "$T/out" || bad "no area_mismatch FAIL: $(grep -i area "$T/out")"

[ $fail = 0 ] && echo "test_cli_outside_domain: ok"
exit $fail
