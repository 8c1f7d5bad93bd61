#!/bin/bash
# Signals (issue 11 class 4): SIGTERM or SIGINT during a long mesh (a fan of 1000
# segments at one vertex, whose refinement and checks run for many seconds) stops it
# within a few seconds with exit 128+N, no output and no temporary file: the library
# asks the progress callback (the CLI's cancel path) every few thousand iterations of
# its long loops, not only between stages. A file-size limit is covered by
# test_cli_files.sh.
# Usage: bash test_cli_signals.sh QTMESH DATA_DIR
Q=$1
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
awk 'BEGIN {
    k = 1000; print k + 1, 2, 0, 0; print 1, 0, 0
    for (i = 0; i < k; i++)
        printf "%d %.17g %.17g\n", i + 2, cos(6.283185307179586 * i / k), sin(6.283185307179586 * i / k)
    print k, 0
    for (i = 0; i < k; i++) print i + 1, 1, i + 2
    print 0
}' >"$T/fan.poly"
now() { date +%s.%N; }
for sig in TERM INT; do
    rm -f "$T"/out.* "$T"/*.tmp*
    "$Q" mesh "$T/fan.poly" -o "$T/out.node" --quiet 2>"$T/err" &
    pid=$!
    sleep 2
    if ! kill -0 $pid 2>/dev/null; then
        wait $pid
        echo "test_cli_signals: SIG$sig case skipped: the fan finished in under 2 s (exit $?)"
        continue
    fi
    t0=$(now)
    kill -$sig $pid
    # the tool must be gone within 5 s (measured: well under 1 s); kill it otherwise
    for i in $(seq 50); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
    if kill -0 $pid 2>/dev/null; then
        echo "FAIL: SIG$sig ignored for 5 s"; fail=1
        kill -9 $pid
    fi
    wait $pid
    rc=$?
    dt=$(echo "$(now) - $t0" | bc)
    want=$([ $sig = TERM ] && echo 143 || echo 130)
    [ $rc = $want ] || { echo "FAIL: SIG$sig: exit $rc, want $want: $(cat "$T/err")"; fail=1; }
    grep -q interrupted "$T/err" || { echo "FAIL: SIG$sig: no 'interrupted' message: $(cat "$T/err")"; fail=1; }
    left=$(ls -A "$T" | grep -v -e '^fan.poly$' -e '^err$')
    [ -z "$left" ] || { echo "FAIL: SIG$sig left files: $left"; fail=1; }
    echo "test_cli_signals: SIG$sig stopped the mesh in ${dt}s"
done
[ $fail = 0 ] && echo "test_cli_signals: ok"
exit $fail
