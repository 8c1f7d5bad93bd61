#!/bin/bash
# qtmesh mesh IN --size-field BG.node (docs/size-field.md): BG.node/BG.ele is the unit
# square with h = 0.001 + |x - 0.5| (1000x graded, exact under linear interpolation).
# In every mode (aspect hull, aspect root, nonobtuse, acute, a .poly, a hull point set):
# the mesh passes `qtmesh check --require` of its mode, every edge is <= h at its
# midpoint (measured on the .node/.ele output; no constraint outside the square), and
# triangles / integral of 1/h^2 over the square is within [0.5, C]. The summary and
# --json name the field. Then bad fields: exit 1, FILE:LINE, no output file.
# Usage: bash test_cli_size_field.sh QTMESH DATA_DIR
Q=$1
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
cat >"$T/bg.node" <<'EOF'
# the unit square: h = 0.001 + |x - 0.5|
6 2 1 0
1 0 0 0.501
2 0.5 0 0.001
3 1 0 0.501
4 0 1 0.501
5 0.5 1 0.001
6 1 1 0.501
EOF
cat >"$T/bg.ele" <<'EOF'
4 3 0
1 1 2 5
2 1 5 4
3 2 3 6
4 2 6 5
EOF
cat >"$T/sq.node" <<'EOF'
6 2 0 0
1 0 0
2 1 0
3 1 1
4 0 1
5 0.3 0.6
6 0.71 0.25
EOF
cat >"$T/sq.poly" <<'EOF'
8 2 0 0
1 0 0
2 1 0
3 1 1
4 0 1
5 0.6 0.6
6 0.8 0.6
7 0.8 0.8
8 0.6 0.8
8 0
1 1 2
2 2 3
3 3 4
4 4 1
5 5 6
6 6 7
7 7 8
8 8 5
1
1 0.7 0.7
EOF
# the integral of 1/h^2 over the square: 2 (1/0.001 - 1/0.501)
INTEGRAL=1996.007984
one() { # one LABEL INPUT REQUIRE CMAX mesh-options...
    local label=$1 in=$2 req=$3 cmax=$4
    shift 4
    rm -f "$T"/out.*
    "$Q" mesh "$T/$in" -o "$T/out.ele" --size-field "$T/bg.node" "$@" >"$T/log" 2>&1 ||
        { echo "FAIL mesh $label"; cat "$T/log"; fail=1; return; }
    grep -q "size field $T/bg.node" "$T/log" || { echo "FAIL $label: the summary does not name the field"; cat "$T/log"; fail=1; }
    "$Q" check "$T/out.ele" --input "$T/$in" --require "$req" >"$T/chk" 2>&1 ||
        { echo "FAIL check $label --require $req"; cat "$T/chk"; fail=1; return; }
    # worst edge / h(midpoint) inside the square, and the triangle count
    read -r worst nt < <(awk 'FNR == NR { if (FNR > 1 && $1 !~ /^#/ && NF >= 3) { x[$1] = $2; y[$1] = $3 } next }
        FNR > 1 && $1 !~ /^#/ && NF >= 4 { nt++
            for (i = 2; i <= 4; i++) { a = $i; b = $(i == 4 ? 2 : i + 1)
                mx = (x[a] + x[b]) / 2; my = (y[a] + y[b]) / 2
                if (mx < 0 || mx > 1 || my < 0 || my > 1) continue
                h = 0.001 + (mx > 0.5 ? mx - 0.5 : 0.5 - mx)
                r = sqrt((x[a] - x[b]) ^ 2 + (y[a] - y[b]) ^ 2) / h; if (r > w) w = r } }
        END { printf "%.6f %d\n", w, nt }' "$T/out.node" "$T/out.ele")
    awk -v w="$worst" 'BEGIN { exit !(w > 0 && w <= 1 + 1e-9) }' ||
        { echo "FAIL $label: an edge is $worst times h at its midpoint"; fail=1; }
    c=$(awk -v n="$nt" -v i="$INTEGRAL" 'BEGIN { printf "%.3f", n / i }')
    echo "$label: $nt triangles, worst edge/h $worst, triangles / integral $c"
    awk -v c="$c" -v m="$cmax" 'BEGIN { exit !(c >= 0.5 && c <= m) }' ||
        { echo "FAIL $label: triangles / integral $c outside [0.5, $cmax]"; fail=1; }
}
one "aspect, hull" sq.node polygon 6
one "aspect, root" sq.node aspect4 6 --domain root
one "nonobtuse, root" sq.node nonobtuse 16 --guarantee nonobtuse
one "acute, root" sq.node acute 12 --guarantee acute
one ".poly with a hole" sq.poly polygon 6

# --json names the field
"$Q" mesh "$T/sq.node" -o "$T/j.ele" --size-field "$T/bg.node" --json >"$T/json" 2>&1 || { echo "FAIL --json run"; fail=1; }
grep -q "\"size_field\": \"$T/bg.node\"" "$T/json" || { echo "FAIL --json lacks size_field"; cat "$T/json"; fail=1; }
"$Q" mesh "$T/sq.node" -o "$T/j.ele" --json >"$T/json" 2>&1
grep -q '"size_field": null' "$T/json" || { echo "FAIL --json without a field"; cat "$T/json"; fail=1; }
"$Q" mesh --help | grep -q -- "--size-field BG.node" || { echo "FAIL --help lacks --size-field"; fail=1; }

# bad fields: exit 1, the message names FILE:LINE (or the file), no output
bad() { # bad LABEL EXPECTED-MESSAGE-REGEX (BG files in $T/b.node, $T/b.ele)
    rm -f "$T"/o.*
    "$Q" mesh "$T/sq.node" -o "$T/o.ele" --size-field "$T/b.node" >"$T/log" 2>&1
    rc=$?
    [ $rc -eq 1 ] || { echo "FAIL bad field $1: exit $rc, not 1"; cat "$T/log"; fail=1; }
    grep -Eq -- "$2" "$T/log" || { echo "FAIL bad field $1: message lacks /$2/"; cat "$T/log"; fail=1; }
    ls "$T"/o.* >/dev/null 2>&1 && { echo "FAIL bad field $1: output written"; fail=1; }
    echo "bad field $1: $(head -1 "$T/log")"
}
cp "$T/bg.ele" "$T/b.ele"
sed 's/^2 0.5 0 0.001$/2 0.5 0 0/' "$T/bg.node" >"$T/b.node"
bad "h = 0" "b\.node:4: .*vertex 2 has length 0"
sed 's/^5 0.5 1 0.001$/5 0.5 1 -0.2/' "$T/bg.node" >"$T/b.node"
bad "h < 0" "b\.node:7: .*vertex 5"
sed 's/^3 1 0 0.501$/3 1 0 nan/' "$T/bg.node" >"$T/b.node"
bad "h = nan" "b\.node:5:"
sed 's/^6 2 1 0$/6 2 0 0/; s/ 0\.[0-9]*$//' "$T/bg.node" >"$T/b.node"
bad "no attribute" "b\.node:2: .*no attribute"
cp "$T/bg.node" "$T/b.node"
sed 's/^3 2 3 6$/3 2 6 3/' "$T/bg.ele" >"$T/b.ele"
bad "clockwise triangle" "b\.ele:4: .*clockwise"
sed 's/^3 2 3 6$/3 2 3 9/' "$T/bg.ele" >"$T/b.ele"
bad "index out of range" "b\.ele:4: .*vertex number 9"
sed 's/^4 2 6 5$/4 1 2 5/' "$T/bg.ele" >"$T/b.ele"
bad "overlap (a triangle twice)" "b\.ele:5: .*overlap"
printf '3 3 0\n1 1 2 5\n2 1 5 4\n3 1 2 3\n' >"$T/b.ele"
cp "$T/bg.node" "$T/b.node"
bad "degenerate triangle" "b\.ele:4: .*degenerate"
rm -f "$T/b.ele"
cp "$T/bg.node" "$T/b.node"
bad "missing .ele" "b\.ele"
exit $fail
