#!/bin/bash
# qtmesh check on valid triangles at the ends of the double range (issue 11 class 8):
# corners at +-1e308 (a centroid sum would overflow to -inf and was cast to an integer
# in the exact predicate) and at 5e-324 scale must be reported valid, not bad windings.
# Usage: bash test_cli_check_extreme.sh QTMESH DATA_DIR
Q=$1
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
check_valid() { # NAME NODE_BODY
    printf '3 2 0 0\n%s\n' "$2" >"$T/$1.node"
    printf '1 3 0\n1 1 2 3\n' >"$T/$1.ele"
    "$Q" check "$T/$1.ele" >"$T/out" 2>&1 || { echo "FAIL $1: exit $?"; cat "$T/out"; fail=1; }
    grep -q "result: valid" "$T/out" || { echo "FAIL $1: not valid"; fail=1; }
    grep -Eq "bad_windings +0 +ok" "$T/out" || { echo "FAIL $1: bad windings"; fail=1; }
}
check_valid huge "1 -1e308 -1e308
2 1e308 -1e308
3 0 1e308"
check_valid huge_offset "1 1.7976931348623157e308 1.7976931348623157e308
2 1.7976931348623155e308 1.7976931348623157e308
3 1.7976931348623155e308 1.7976931348623155e308"
check_valid tiny "1 0 0
2 1e-323 0
3 0 1e-323"
[ $fail = 0 ] && echo "test_cli_check_extreme: ok"
exit $fail
