#!/bin/bash
# A limit hit is exit 3 with the limit's own message (issue 11 class 6): a 50-tip star
# with inner radius 1e-3 (tip angles of 0.007 degrees, a huge mesh under Theorem 8's
# bounds) with --max-vertices 100000 is refused as over the limit, not as "not
# supported", and leaves no output file.
# Usage: bash test_cli_limits.sh QTMESH DATA_DIR
Q=$1
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
/usr/bin/env awk 'BEGIN {
    n = 100; print n, 2, 0, 0
    for (i = 0; i < n; i++) {
        a = 3.141592653589793 * i / 50; r = (i % 2 == 0) ? 1.0 : 1e-3
        printf "%d %.17g %.17g\n", i + 1, r * cos(a), r * sin(a)
    }
    print n, 0
    for (i = 0; i < n; i++) print i + 1, i + 1, (i + 1) % n + 1
    print 0
}' >"$T/star.poly"
"$Q" mesh "$T/star.poly" -o "$T/star.ele" --max-vertices 100000 >"$T/out" 2>"$T/err"
rc=$?
[ $rc = 3 ] || { echo "FAIL: exit $rc (want 3): $(cat "$T/err")"; fail=1; }
grep -q "more than --max-vertices 100000" "$T/err" || { echo "FAIL: message: $(cat "$T/err")"; fail=1; }
grep -q "not supported" "$T/err" && { echo "FAIL: a limit reported as not supported"; fail=1; }
ls "$T"/star.ele "$T"/star.node >/dev/null 2>&1 && { echo "FAIL: output written"; fail=1; }
[ $fail = 0 ] && echo "test_cli_limits: ok"
exit $fail
