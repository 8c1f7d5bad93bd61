#!/bin/bash
# Every malformed file in data/bad/EXPECT must give exit status 1, a message on stderr
# that names FILE:LINE, and leave no output file behind.
# Usage: bash test_cli_bad_input.sh QTMESH DATA_DIR
Q=$1
D=$2/bad
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
n=0
while read -r cmd file line; do
    case "$cmd" in ''|'#'*) continue ;; esac
    n=$((n + 1))
    if [ "$cmd" = mesh ]; then
        "$Q" mesh "$D/$file" -o "$T/out.msh" --quiet >"$T/stdout" 2>"$T/stderr"
    else
        "$Q" check "$D/$file" >"$T/stdout" 2>"$T/stderr"
    fi
    rc=$?
    if [ $rc -ne 1 ]; then
        echo "FAIL $file: exit status $rc, expected 1"; cat "$T/stderr"; fail=1
    fi
    if ! grep -q "$file:$line: " "$T/stderr"; then
        echo "FAIL $file: stderr does not name $file:$line:"; cat "$T/stderr"; fail=1
    fi
    if [ "$(ls -A "$T" | grep -v -e '^stdout$' -e '^stderr$')" != "" ]; then
        echo "FAIL $file: left files behind:"; ls -A "$T"; fail=1
    fi
done < "$D/EXPECT"
# a file that does not exist
"$Q" mesh "$T/nope.node" -o "$T/out.msh" 2>"$T/stderr"
rc=$?
[ $rc -eq 1 ] && grep -q "nope.node" "$T/stderr" || { echo "FAIL missing input: rc=$rc"; cat "$T/stderr"; fail=1; }
"$Q" check "$T/nope.msh" 2>"$T/stderr"
rc=$?
[ $rc -eq 1 ] && grep -q "nope.msh" "$T/stderr" || { echo "FAIL missing mesh: rc=$rc"; fail=1; }
# a .node/.ele pair with the .ele missing
cp "$D/mesh_inverted.node" "$T/lonely.node"
"$Q" check "$T/lonely.node" 2>"$T/stderr"
rc=$?
[ $rc -eq 1 ] && grep -q "lonely.ele" "$T/stderr" || { echo "FAIL missing .ele: rc=$rc"; fail=1; }
[ $n -ge 30 ] || { echo "FAIL only $n cases read from EXPECT"; fail=1; }
[ $fail -eq 0 ] && echo "test_cli_bad_input: $n bad files, all rejected with FILE:LINE"
exit $fail
