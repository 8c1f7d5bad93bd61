#!/bin/bash
# qtmesh mesh end to end: every output format is written and reads back (check, convert);
# the mesh passes `qtmesh check --input`; --stats/--json reports; limits and write
# failures give the documented exit status and leave no output file.
# Usage: bash test_cli_mesh.sh QTMESH DATA_DIR
Q=$1
D=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
IN=$D/uniform_1e3.node
say() { echo "FAIL: $*"; fail=1; }

if ! "$Q" mesh "$IN" -o "$T/m.msh" --quiet 2>"$T/err"; then
    if grep -q "not implemented" "$T/err"; then echo "SKIP: qtm_generate not available"; exit 0; fi
    say "mesh failed"; cat "$T/err"; exit 1
fi
for ext in ele vtu svg; do
    "$Q" mesh "$IN" -o "$T/m.$ext" --quiet || say "mesh -o m.$ext"
done
[ -s "$T/m.node" ] && [ -s "$T/m.ele" ] || say ".node/.ele pair not written"
head -c 200 "$T/m.svg" | grep -q "<svg" || say "svg header"
grep -q "</svg>" "$T/m.svg" || say "svg footer"
grep -q 'NumberOfCells=' "$T/m.vtu" || say "vtu header"
# both mesh files check valid against the input, bit-exact points
for f in m.msh m.ele; do
    "$Q" check "$T/$f" --input "$IN" --require polygon >"$T/rep" || { say "check $f"; cat "$T/rep"; }
done
# the two formats hold the same mesh: convert each to .ele and compare bytes
"$Q" convert "$T/m.msh" "$T/c.ele" || say "convert msh -> ele"
cmp -s "$T/c.ele" "$T/m.ele" || say "msh and ele differ in triangles"
# (.msh has no vertex markers: compare the coordinate columns)
cmp -s <(cut -d' ' -f1-3 "$T/c.node") <(cut -d' ' -f1-3 "$T/m.node") || say "msh and ele differ in vertices"
# deterministic output
"$Q" mesh "$IN" -o "$T/again.msh" --quiet
cmp -s "$T/m.msh" "$T/again.msh" || say "output not deterministic"
# --stats text and json
"$Q" mesh "$IN" -o "$T/s.msh" --stats --quiet >"$T/stats" || say "--stats"
grep -q "result: valid" "$T/stats" || say "--stats report"
grep -q "input_points  *1000" "$T/stats" || say "--stats input points"
"$Q" mesh "$IN" -o "$T/j.msh" --stats --json --quiet >"$T/json" || say "--stats --json"
PY=python3; [ -x /usr/bin/python3 ] && PY=/usr/bin/python3
if command -v $PY >/dev/null; then
    $PY -c 'import json,sys; r=json.load(open(sys.argv[1])); c=r["construction"]; assert r["valid"] and r["meets"]["polygon"] and r["max_aspect"] <= 5 and r["bounds_hold"] and c["domain"] == "hull" and c["reduced"] and c["max_aspect"] == 5, r' "$T/json" || say "json report"
fi
# summary on stderr unless --quiet
"$Q" mesh "$IN" -o "$T/v.msh" 2>"$T/err" >/dev/null
grep -q "1000 points" "$T/err" || say "summary on stderr"
grep -q $'\r' "$T/err" && say "progress written to a non-terminal"
"$Q" mesh "$IN" -o "$T/q.msh" --quiet 2>"$T/err"
[ ! -s "$T/err" ] || say "--quiet still prints"
# progress on a terminal: run under a pseudo-terminal (script)
if command -v script >/dev/null; then
    script -qec "'$Q' mesh '$IN' -o '$T/tty.msh'" /dev/null >"$T/tty" 2>&1 </dev/null
    grep -q "%" "$T/tty" || say "no progress on a terminal"
fi
# duplicates: merged with a warning; --strict makes them an error (exit 1)
{ echo "4 2 0 0"; echo "1 0 0"; echo "2 1 0"; echo "3 0 1"; echo "4 1 0"; } >"$T/dup.node"
"$Q" mesh "$T/dup.node" -o "$T/dup.msh" 2>"$T/err" || say "mesh with duplicates"
grep -qi "warning.*duplicate" "$T/err" || { say "duplicate warning"; cat "$T/err"; }
"$Q" check "$T/dup.msh" --input "$T/dup.node" >/dev/null || say "dup mesh check"
rm -f "$T/dup.msh"
"$Q" mesh "$T/dup.node" -o "$T/dup.msh" --strict 2>"$T/err"
rc=$?
[ $rc -eq 1 ] || say "--strict duplicates: exit $rc"
[ ! -e "$T/dup.msh" ] || say "--strict left an output"
# user limit: exit 3, no output
"$Q" mesh "$IN" -o "$T/lim.msh" --max-vertices 10 2>"$T/err"
rc=$?
[ $rc -eq 3 ] || { say "--max-vertices 10: exit $rc"; cat "$T/err"; }
[ ! -e "$T/lim.msh" ] || say "--max-vertices left an output"
# output cannot be written: a directory in the way, a missing directory -> exit 1
mkdir "$T/adir.msh"
"$Q" mesh "$IN" -o "$T/adir.msh" --quiet 2>"$T/err"
rc=$?
[ $rc -eq 1 ] && grep -q "adir.msh" "$T/err" || say "write over a directory: exit $rc"
ls "$T" | grep -q "tmp" && say "temporary file left behind"
"$Q" mesh "$IN" -o "$T/no/such/dir/x.msh" --quiet 2>"$T/err"
rc=$?
[ $rc -eq 1 ] || say "write into missing dir: exit $rc"
# an existing output is replaced atomically, never left half-written
echo old >"$T/keep.msh"
"$Q" mesh "$D/bad/node_nan.node" -o "$T/keep.msh" --quiet 2>/dev/null
[ "$(cat "$T/keep.msh")" = old ] || say "failed run touched an existing output"
[ $fail -eq 0 ] && echo "test_cli_mesh: all passed"
exit $fail
