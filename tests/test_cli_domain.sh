#!/bin/bash
# qtmesh mesh --domain root|box|hull on a small point set whose box and hull are known:
# the lattice points (i, j), i, j >= 0, i + j <= 8 (45 points, 9 on each hull edge,
# the slanted one exactly) plus two interior points. Each mesh passes `qtmesh check
# --input`; its area is the box (64) or hull (32) area; box and hull write BASE.edge
# with marker 1 on every edge and the box corner (8, 8) as vertex 48; bad values and
# conflicting options exit 2 (a collinear hull 1) and leave no output file.
# Usage: bash test_cli_domain.sh QTMESH DATA_DIR
Q=$1
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
say() { echo "FAIL: $*"; fail=1; }

IN=$T/tri.node
{
    echo "47 2 0 0"
    k=1
    for j in 0 1 2 3 4 5 6 7 8; do
        for i in 0 1 2 3 4 5 6 7 8; do
            [ $((i + j)) -le 8 ] && { echo "$k $i $j"; k=$((k + 1)); }
        done
    done
    echo "46 2.25 1.75"
    echo "47 0.3 0.7"
} >"$IN"

# mesh area from the .node/.ele pair (awk sums in double precision)
area() {
    awk 'FNR == NR { if (FNR > 1 && $1 !~ /^#/) { x[$1] = $2; y[$1] = $3 } next }
         FNR > 1 && $1 !~ /^#/ { a += (x[$3] - x[$2]) * (y[$4] - y[$2]) - (y[$3] - y[$2]) * (x[$4] - x[$2]) }
         END { printf "%.12g\n", a / 2 }' "$1.node" "$1.ele"
}

for d in root box hull; do
    "$Q" mesh "$IN" -o "$T/$d.ele" --domain $d --quiet 2>"$T/err" || { say "--domain $d"; cat "$T/err"; }
    "$Q" check "$T/$d.ele" --input "$IN" >"$T/rep" || { say "check --domain $d"; cat "$T/rep"; }
    grep -q "result: valid" "$T/rep" || say "--domain $d: check report"
done
# the default domain of a point set (aspect guarantee) is its convex hull
"$Q" mesh "$IN" -o "$T/plain.ele" --quiet
cmp -s "$T/plain.ele" "$T/hull.ele" && cmp -s "$T/plain.node" "$T/hull.node" || say "--domain hull differs from the default"
"$Q" mesh "$IN" -o "$T/auto.ele" --domain auto --quiet
cmp -s "$T/auto.ele" "$T/hull.ele" || say "--domain auto differs from the default"
"$Q" mesh "$IN" -o "$T/plain.ele" 2>"$T/err" >/dev/null
grep -q "convex hull, reduced, bounds: aspect <= 5, angles >= 18.43" "$T/err" || { say "summary lacks the domain and bounds"; cat "$T/err"; }
# nonobtuse and acute have no hull mesher: their default is the root box, and says so
"$Q" mesh "$IN" -o "$T/no.ele" --guarantee nonobtuse 2>"$T/err" >/dev/null || say "nonobtuse default"
grep -q "root box, reduced, bounds: aspect <= 2" "$T/err" || { say "nonobtuse summary"; cat "$T/err"; }
"$Q" mesh "$IN" -o "$T/ac.ele" --guarantee acute 2>"$T/err" >/dev/null || say "acute default"
grep -q "root box, reduced, bounds: aspect <= 1.667, angles >= 36.87 and <= 80" "$T/err" || { say "acute summary"; cat "$T/err"; }
"$Q" mesh "$IN" -o "$T/acr.ele" --guarantee acute --raw 2>"$T/err" >/dev/null || say "acute raw"
grep -q "root box, raw (not reduced), bounds: aspect <= 1.667, angles >= 36.87 and <= 80" "$T/err" || { say "acute raw summary"; cat "$T/err"; }
"$Q" mesh "$IN" -o "$T/acj.ele" --guarantee acute --json 2>/dev/null | grep -q '"domain": "root", "reduced": true' || say "acute --json: domain root, reduced"
# --coarsen is the default for acute too: the same mesh
"$Q" mesh "$IN" -o "$T/acc.ele" --guarantee acute --coarsen --quiet || say "acute --coarsen refused"
cmp -s "$T/acc.ele" "$T/ac.ele" && cmp -s "$T/acc.node" "$T/ac.node" || say "acute --coarsen differs from the default"
for k in ac acr; do "$Q" check "$T/$k.ele" --input "$IN" --require acute | grep -q "result: valid" || say "acute $k: check"; done
na=$(head -1 "$T/ac.ele" | awk '{print $1}'); nr=$(head -1 "$T/acr.ele" | awk '{print $1}')
[ "$na" -lt "$nr" ] || say "acute: reduced $na triangles, raw $nr"
[ ! -e "$T/root.edge" ] || say "--domain root wrote an .edge file"
A=$(area "$T/box");  [ "$A" = 64 ] || say "box area $A, expected 64"
A=$(area "$T/hull"); [ "$A" = 32 ] || say "hull area $A, expected 32"
for d in box hull; do
    [ -s "$T/$d.edge" ] || { say "--domain $d: no $d.edge"; continue; }
    awk 'NR == 1 { n = $1; next } $1 !~ /^#/ { c++; if ($4 != 1) bad++ }
         END { exit !(c == n && c > 0 && bad == 0) }' "$T/$d.edge" || say "--domain $d: .edge markers"
done
# the box adds its missing corner (8, 8) right after the 47 input points
awk '$1 == 48 { exit !($2 == 8 && $3 == 8) }' "$T/box.node" || say "box corner is not vertex 48"
awk 'NR > 1 && $1 <= 47 { print $2, $3 }' "$T/hull.node" | cmp -s - <(awk 'NR > 1 { print $2, $3 }' "$IN") \
    || say "hull mesh: input points are not the first vertices"
# Gmsh output with the hull passes the checker too
"$Q" mesh "$IN" -o "$T/hull.msh" --domain hull --stats --quiet >"$T/stats" || say "--domain hull .msh --stats"
grep -q "result: valid" "$T/stats" || say "--stats report with --domain hull"

expect_fail() { # expect_fail STATUS TEXT ARGS...: exit STATUS, TEXT on stderr, no output
    local want=$1 text=$2
    shift 2
    rm -f "$T"/out*
    "$Q" mesh "$@" -o "$T/out.ele" >/dev/null 2>"$T/err"
    local rc=$?
    [ $rc -eq "$want" ] || { say "mesh $*: exit $rc, expected $want"; cat "$T/err"; }
    grep -q -- "$text" "$T/err" || { say "mesh $*: message lacks '$text'"; cat "$T/err"; }
    ! ls "$T"/out* >/dev/null 2>&1 || say "mesh $*: output left behind"
}
expect_fail 2 "--domain must be hull, box, root or auto" "$IN" --domain disk
expect_fail 2 "" "$IN" --domain
expect_fail 4 "only the aspect-ratio guarantee" "$IN" --domain hull --guarantee nonobtuse
expect_fail 4 "only the aspect-ratio guarantee" "$IN" --domain box --guarantee acute
{ echo "4 2 0 0"; echo "1 0 0"; echo "2 1 0"; echo "3 1 1"; echo "4 0 1"
  echo "4 0"; echo "1 1 2"; echo "2 2 3"; echo "3 3 4"; echo "4 4 1"; echo "0"; } >"$T/sq.poly"
expect_fail 2 "a .poly defines its own domain" "$T/sq.poly" --domain hull
# polygonal domains are reduced by default (--coarsen is the default, accepted); --raw
# is the untouched construction, larger; both pass the checker against the input
for args in "$T/sq.poly" "$IN --domain hull"; do
    # shellcheck disable=SC2086
    "$Q" mesh $args --coarsen -o "$T/c.ele" --quiet || say "mesh $args --coarsen failed"
    # shellcheck disable=SC2086
    "$Q" mesh $args -o "$T/d.ele" --quiet || say "mesh $args failed"
    # shellcheck disable=SC2086
    "$Q" mesh $args --raw -o "$T/r.ele" --quiet || say "mesh $args --raw failed"
    cmp -s "$T/c.ele" "$T/d.ele" || say "mesh $args: --coarsen differs from the default"
    inp=${args%% *}
    for k in c r; do
        "$Q" check "$T/$k.ele" --input "$inp" | grep -q "result: valid" || say "mesh $args ($k): check"
    done
    nc=$(head -1 "$T/c.ele" | awk '{print $1}'); nr=$(head -1 "$T/r.ele" | awk '{print $1}')
    [ "$nc" -lt "$nr" ] || say "mesh $args: reduced $nc triangles, raw $nr"
done
# an open polyline bounds no face: Theorem 6 meshes the root box, and the summary says so
printf '4 2 0 0\n1 0 0\n2 1 0.2\n3 2 0\n4 3 0.5\n3 0\n1 1 2\n2 2 3\n3 3 4\n0\n' >"$T/open.poly"
"$Q" mesh "$T/open.poly" -o "$T/open.ele" 2>"$T/err" >/dev/null || say "open polyline"
grep -q "root box, reduced, bounds: aspect <= 5, angles >= 18.43" "$T/err" || { say "open polyline summary"; cat "$T/err"; }
expect_fail 2 "contradict" "$IN" --raw --coarsen
expect_fail 2 "contradict" "$IN" --guarantee acute --raw --coarsen
{ echo "3 2 0 0"; echo "1 0 0"; echo "2 1 1"; echo "3 2 2"; } >"$T/line.node"
expect_fail 1 "collinear" "$T/line.node" --domain hull
# collinear points have no hull: the default meshes them in the root box, and says so
"$Q" mesh "$T/line.node" -o "$T/lineout.ele" 2>"$T/err" >/dev/null || say "collinear default"
grep -q "root box" "$T/err" || { say "collinear default: summary"; cat "$T/err"; }
# a sliver hull (49 collinear points and one 1e-9 off their line): whatever domain the
# default ends in, the mesh is valid, and a root box instead of the hull is announced
{ echo "50 2 0 0"; for k in $(seq 1 49); do echo "$k $k 0"; done; echo "50 25 1e-9"; } >"$T/sliver.node"
"$Q" mesh "$T/sliver.node" -o "$T/sliverout.ele" --stats 2>"$T/err" >"$T/rep" || { say "sliver default"; cat "$T/err"; }
grep -q "result: valid" "$T/rep" || say "sliver default: check"
if grep -q "construction: .*root box" "$T/rep"; then
    grep -q "warning: the convex hull could not be meshed" "$T/err" || say "sliver: root box without a warning"
fi
{ echo "3 2 0 0"; echo "1 2 0"; echo "2 2 1"; echo "3 2 3"; } >"$T/vline.node"
expect_fail 1 "the box has no area" "$T/vline.node" --domain box
# a domain 1e-13 wide and 3e-5 tall needs ~1e8 boxes: --max-vertices stops it at once
{ echo "2 2 0 0"; echo "1 -1.1680924254211469e-13 1.9113345552041e-310"
  echo "2 5.29462817e-315 3.0522147540068545e-05"; } >"$T/thin.node"
expect_fail 3 "more than --max-vertices 200000" "$T/thin.node" --domain box --max-vertices 200000
"$Q" mesh --help | grep -q -- "--domain KIND" || say "--help lacks --domain"

[ $fail -eq 0 ] && echo "test_cli_domain: all passed"
exit $fail
