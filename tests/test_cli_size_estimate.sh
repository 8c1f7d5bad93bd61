#!/bin/bash
# Bounded time (issue 11 item 6): inputs whose bounded-aspect mesh is huge are refused
# early with the polygon mesher's size estimate (src/mesh2d/refine_estimate.h), exit 3
# and no output file: two unit squares 1e-9 apart, stars with 1e-3 tips (50 and 100),
# a comb with 1e-5 slits; the size field's own estimate (--max-size 1e-4); a fan of
# 1000 segments at one vertex (Theorem 6, 0.36 degrees) is refused as not supported
# (exit 4) before meshing. Inputs that mesh fine still do (a notch, 50 collinear points
# with --max-size 0.05). The default limit follows the memory the process may use, so
# the default-limit cases run under ulimit -v (skipped under ASan, which needs the
# address space). `timeout 60` is only a hang guard; nothing here asserts a time.
# Usage: bash test_cli_size_estimate.sh QTMESH DATA_DIR
Q=$1
D=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0

star() { # star TIPS INNER_RADIUS
    awk -v n=$((2 * $1)) -v r0=$2 'BEGIN { print n, 2, 0, 0
        for (i = 0; i < n; i++) { a = 6.283185307179586 * i / n; r = (i % 2 == 0) ? 1.0 : r0
            printf "%d %.17g %.17g\n", i + 1, r * cos(a), r * sin(a) }
        print n, 0; for (i = 0; i < n; i++) print i + 1, i + 1, (i + 1) % n + 1; print 0 }'
}
star 50 1e-3 >"$T/star50.poly"
star 100 1e-3 >"$T/star100.poly"
cat >"$T/squares.poly" <<'POLY'
8 2 0 0
1 0 0
2 1 0
3 1 1
4 0 1
5 1.000000001 0
6 2.000000001 0
7 2.000000001 1
8 1.000000001 1
8 0
1 1 2
2 2 3
3 3 4
4 4 1
5 5 6
6 6 7
7 7 8
8 8 5
0
POLY
printf '4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n' >"$T/square.poly"
awk 'BEGIN { n = 10; w = 0.1; s = 1e-5; k = 0; X[k] = 0; Y[k] = 0; k++; X[k] = n * w; Y[k] = 0; k++
    for (i = n - 1; i >= 0; i--) { x1 = (i + 1) * w; x0 = i * w + (i > 0 ? s : 0)
        X[k] = x1; Y[k] = 1; k++; X[k] = x0; Y[k] = 1; k++
        if (i > 0) { X[k] = x0; Y[k] = 0.5; k++; X[k] = i * w; Y[k] = 0.5; k++ } }
    print k, 2, 0, 0; for (i = 0; i < k; i++) printf "%d %.17g %.17g\n", i + 1, X[i], Y[i]
    print k, 0; for (i = 0; i < k; i++) print i + 1, i + 1, (i + 1) % k + 1; print 0 }' >"$T/comb.poly"
awk -v k=1000 'BEGIN { print k + 1, 2, 0, 0; print 1, 0, 0
    for (i = 0; i < k; i++) { a = 6.283185307179586 * i / k; printf "%d %.17g %.17g\n", i + 2, cos(a), sin(a) }
    print k, 0; for (i = 0; i < k; i++) print i + 1, 1, i + 2; print 0 }' >"$T/fan.poly"
awk 'BEGIN { print 50, 2, 0, 0; for (i = 0; i < 50; i++) printf "%d %.17g 0\n", i + 1, i / 49.0 }' >"$T/collinear.node"

# expect NAME EXIT PATTERN INPUT [OPTIONS...]: exit code, message, no output left behind
expect() {
    local name=$1 want=$2 pat=$3 in=$4
    shift 4
    rm -f "$T"/out.*
    timeout 60 "$Q" mesh "$in" -o "$T/out.ele" --quiet "$@" >"$T/stdout" 2>"$T/err"
    local rc=$?
    if [ "$rc" != "$want" ]; then
        echo "FAIL $name: exit $rc (want $want): $(head -c 400 "$T/err")"
        fail=1
    elif [ -n "$pat" ] && ! grep -q -- "$pat" "$T/err"; then
        echo "FAIL $name: message: $(head -c 400 "$T/err")"
        fail=1
    elif [ "$want" != 0 ] && ls "$T"/out.* >/dev/null 2>&1; then
        echo "FAIL $name: output file left: $(ls "$T"/out.*)"
        fail=1
    else
        echo "ok $name: exit $rc $(head -c 240 "$T/err")"
    fi
}

E="the mesh needs at least"
expect "squares 1e-9 apart, --max-vertices 1e7" 3 "$E.*more than --max-vertices 10000000" "$T/squares.poly" --max-vertices 10000000
expect "comb with 1e-5 slits, --max-vertices 1e6" 3 "$E.*more than --max-vertices 1000000" "$T/comb.poly" --max-vertices 1000000
expect "star of 100 tips, --max-vertices 1e7" 3 "$E" "$T/star100.poly" --max-vertices 10000000
expect "star of 50 tips, --max-vertices 1e6" 3 "$E" "$T/star50.poly" --max-vertices 1000000
expect "unit square, --max-size 1e-4" 3 "the size field needs at least" "$T/square.poly" --max-size 1e-4
expect "fan of 1000 segments" 4 "meet at less than asin(1/5)" "$T/fan.poly"
expect "notch of 1.15 degrees" 0 "" "$D/thm8/notch_1.15.poly"
expect "50 collinear points, --max-size 0.05" 0 "" "$T/collinear.node" --max-size 0.05

if grep -q __asan_init "$Q" 2>/dev/null; then
    echo "skipped under ASan: the default limit under ulimit -v"
else
    # 3 GiB of address space: the default limit refuses what would not fit
    (
        ulimit -v 3145728
        expect "squares 1e-9 apart, default limit" 3 "$E" "$T/squares.poly"
        expect "star of 50 tips, default limit at 3 GiB" 3 "more than this machine's 3.0 GiB" "$T/star50.poly"
        expect "star of 100 tips, default limit at 3 GiB" 3 "more than this machine's 3.0 GiB" "$T/star100.poly"
        expect "notch of 1.15 degrees, 3 GiB" 0 "" "$D/thm8/notch_1.15.poly"
        exit $fail
    ) || fail=1
fi
[ $fail = 0 ] && echo "test_cli_size_estimate: ok"
exit $fail
