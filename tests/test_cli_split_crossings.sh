#!/bin/bash
# --split-crossings (issue 11 item 2): two crossing chords in a square are an error
# naming both (exit 1, no output) without the flag; with it, a vertex is inserted at
# the crossing with a warning, the mesh is written and `qtmesh check` of the written
# .poly (which holds the split segments) against the mesh finds it valid.
# Usage: bash test_cli_split_crossings.sh QTMESH DATA_DIR
Q=$1
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
cat >"$T/x.poly" <<'POLY'
8 2 0 0
1 0 0
2 1 0
3 1 1
4 0 1
5 0.1 0.2
6 0.9 0.7
7 0.2 0.8
8 0.7 0.15
6 1
1 1 2 1
2 2 3 1
3 3 4 1
4 4 1 1
5 5 6 5
6 7 8 6
0
POLY
"$Q" mesh "$T/x.poly" -o "$T/a.ele" 2>"$T/err"
rc=$?
[ $rc = 1 ] || { echo "FAIL: unsplit exit $rc (want 1)"; fail=1; }
grep -q "x.poly:15: segments 5 and 6 cross" "$T/err" || { echo "FAIL: message: $(cat "$T/err")"; fail=1; }
ls "$T"/a.ele >/dev/null 2>&1 && { echo "FAIL: output written on error"; fail=1; }
"$Q" mesh "$T/x.poly" -o "$T/b.poly" --split-crossings --stats >"$T/stats" 2>"$T/err"
rc=$?
[ $rc = 0 ] || { echo "FAIL: split exit $rc: $(cat "$T/err")"; fail=1; }
grep -q "1 crossing point inserted" "$T/err" || { echo "FAIL: no warning: $(cat "$T/err")"; fail=1; }
grep -q "result: valid" "$T/stats" || { echo "FAIL: --stats: $(cat "$T/stats")"; fail=1; }
# the pieces keep their markers: the chords' edges in the .edge file carry 5 and 6
"$Q" mesh "$T/x.poly" -o "$T/c.ele" --split-crossings --quiet 2>"$T/err" || { echo "FAIL: .ele"; fail=1; }
"$Q" check "$T/c.ele" >"$T/chk" 2>&1 || { echo "FAIL: check: $(cat "$T/chk")"; fail=1; }
e5=$(awk 'NR > 1 && $4 == 5' "$T/c.edge" | wc -l)
e6=$(awk 'NR > 1 && $4 == 6' "$T/c.edge" | wc -l)
[ "$e5" -ge 2 ] && [ "$e6" -ge 2 ] || { echo "FAIL: chord edges with markers 5/6: $e5 $e6"; fail=1; }
[ $fail = 0 ] && echo "test_cli_split_crossings: ok (chord edges: $e5 with marker 5, $e6 with marker 6)"
exit $fail
