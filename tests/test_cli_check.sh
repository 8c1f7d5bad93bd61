#!/bin/bash
# qtmesh check on hand-made meshes: a valid square (2 triangles) passes; an inverted
# triangle, a T-junction, an edge in three triangles, overlapping triangles and a
# missing input point each fail with exit 1 and the right count in the report.
# Usage: bash test_cli_check.sh QTMESH DATA_DIR
Q=$1
D=$2
B=$D/bad
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0

run() { "$Q" check "$@" >"$T/out" 2>"$T/err"; echo $?; }
has() { # has REGEX: the last report must contain it
    grep -Eq "$1" "$T/out" || { echo "FAIL: report lacks /$1/"; cat "$T/out" "$T/err"; fail=1; }
}

printf '4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n' >"$T/sq.node"
printf '2 3 0\n1 1 2 3\n2 1 3 4\n' >"$T/sq.ele"
rc=$(run "$T/sq.ele" --input "$T/sq.node")
[ "$rc" = 0 ] || { echo "FAIL valid square: exit $rc"; cat "$T/out"; fail=1; }
has "2 triangles, 5 edges \(4 on the boundary\)"
has "result: valid"
has "input_points +4 +\(4 present bit-exact\)"
rc=$(run "$T/sq.node" --require nonobtuse)
[ "$rc" = 0 ] || { echo "FAIL square nonobtuse: exit $rc"; fail=1; }
rc=$(run "$T/sq.node" --require aspect4)
[ "$rc" = 0 ] || { echo "FAIL square aspect4: exit $rc"; fail=1; }
rc=$(run "$T/sq.node" --require acute)   # right angles are not acute
[ "$rc" = 1 ] || { echo "FAIL square acute: exit $rc"; fail=1; }
has "required: acute: NO"

# same square as .msh (convert), checked again
"$Q" convert "$T/sq.ele" "$T/sq.msh" || { echo "FAIL convert"; fail=1; }
rc=$(run "$T/sq.msh" --input "$T/sq.node" --json)
[ "$rc" = 0 ] || { echo "FAIL square msh: exit $rc"; fail=1; }
if command -v python3 >/dev/null; then
    python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); assert r["valid"] and r["triangles"]==2 and r["checks"]["input_points"]==4 and r["angle_histogram"][8]==2, r' "$T/out" \
        || { echo "FAIL: JSON report"; cat "$T/out"; fail=1; }
fi

check_bad() { # check_bad MESH REGEX [extra args]
    local mesh=$1 re=$2
    shift 2
    rc=$(run "$B/$mesh" "$@")
    [ "$rc" = 1 ] || { echo "FAIL $mesh: exit $rc, expected 1"; cat "$T/out"; fail=1; }
    has "$re"
    has "result: INVALID"
}
check_bad mesh_inverted.ele "inverted +1 +FAIL"
check_bad mesh_tjunction.ele "hanging_vertices +1 +FAIL"
check_bad mesh_tjunction.node "first hanging vertex: 4 on edge"
check_bad mesh_three_on_edge.ele "nonmanifold_edges +1 +FAIL"
check_bad mesh_overlap.ele "boundary_crossings +2 +FAIL"
check_bad mesh_missing_input.ele "missing_input_points +1 +FAIL" --input "$B/mesh_missing_input_points.node"
# the same mesh without --input is valid
rc=$(run "$B/mesh_missing_input.ele")
[ "$rc" = 0 ] || { echo "FAIL mesh_missing_input without --input: exit $rc"; fail=1; }
# an unreadable --input is exit 1 with file:line
rc=$(run "$T/sq.ele" --input "$B/node_nan.node")
[ "$rc" = 1 ] && grep -q "node_nan.node:3:" "$T/err" || { echo "FAIL bad --input: $rc"; cat "$T/err"; fail=1; }
# against a .poly: segments must be chains of mesh edges, hole points uncovered
printf '4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n' >"$T/sq.poly"
rc=$(run "$T/sq.ele" --input "$T/sq.poly")
[ "$rc" = 0 ] || { echo "FAIL square vs poly: exit $rc"; cat "$T/out" "$T/err"; fail=1; }
has "input_segments +4 +\(4 chains of mesh edges\)"
printf '4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n2 0\n1 1 2\n2 2 4\n1\n1 0.75 0.25\n' >"$T/bad.poly"
rc=$(run "$T/sq.ele" --input "$T/bad.poly")
[ "$rc" = 1 ] || { echo "FAIL square vs bad poly: exit $rc"; cat "$T/out" "$T/err"; fail=1; }
has "missing_segments +1 +FAIL"
has "covered_holes +1 +FAIL"
has "first segment not in the mesh: 1"
# stats: the same report, exit 0 for a readable invalid mesh, 1 for an unreadable one
"$Q" stats "$B/mesh_overlap.ele" >"$T/out" 2>"$T/err"
rc=$?
[ $rc = 0 ] || { echo "FAIL stats on an invalid mesh: exit $rc"; fail=1; }
has "boundary_crossings +2 +FAIL"
"$Q" stats "$B/msh_nan.msh" >"$T/out" 2>"$T/err"
rc=$?
[ $rc = 1 ] && grep -q "msh_nan.msh:12:" "$T/err" || { echo "FAIL stats on a bad file: exit $rc"; fail=1; }
[ $fail -eq 0 ] && echo "test_cli_check: all passed"
exit $fail
