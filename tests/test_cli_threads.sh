#!/bin/bash
# --threads N: the mesh of a point set (hull domain: the polygon mesher, which reduces
# blocks in a second thread) is byte-identical for 1, 2 and the default; bad counts are
# usage errors (exit 2) and leave no output.
# Usage: bash test_cli_threads.sh QTMESH DATA_DIR
Q=$1
D=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
in="$D/uniform_200.node"
[ -e "$in" ] || in=$(ls "$D"/*.node | head -1)
for n in 1 2 0; do
    "$Q" mesh "$in" -o "$T/t$n.ele" --quiet --threads $n || { echo "FAIL: --threads $n exit $?"; fail=1; }
done
for n in 2 0; do
    cmp -s "$T/t1.node" "$T/t$n.node" && cmp -s "$T/t1.ele" "$T/t$n.ele" ||
        { echo "FAIL: --threads $n differs from --threads 1"; fail=1; }
done
for bad in -1 1.5 x 100000; do
    "$Q" mesh "$in" -o "$T/bad.ele" --quiet --threads "$bad" 2>"$T/err"
    rc=$?
    [ $rc -eq 2 ] || { echo "FAIL: --threads $bad exit $rc, want 2"; fail=1; }
    grep -q -- "--threads" "$T/err" || { echo "FAIL: --threads $bad: message does not name the flag: $(cat "$T/err")"; fail=1; }
    [ -e "$T/bad.ele" ] && { echo "FAIL: --threads $bad left an output"; fail=1; }
done
[ $fail -eq 0 ] && echo "ok: --threads"
exit $fail
