#!/bin/bash
# Whole-process speed of the default mesh of uniform points (issue 9 item 4), next to
# the CGAL peer in the same run: for each size, `qtmesh mesh IN.node -o OUT.ele --quiet`
# with each given qtmesh binary (runs alternate between binaries), then
# `cgal_mesh2 IN.node` (hull domain, min angle ~20.7 degrees), all under
# /usr/bin/time; prints one line per run: wall, user, system, peak RSS, triangles.
# A measurement, not a test: on a shared machine wall time depends on the load, which
# is printed with every run (compare CPU times when the load is high).
# Usage: bench/speed_run.sh GEN_POINTS CGAL_MESH2 QTMESH... [-- SIZES...]
#   e.g. bench/speed_run.sh build-bench/bench/gen_points build-bench/bench/cgal_mesh2 \
#        build/qtmesh -- 10000 100000 1000000
set -u
GEN=${1:?usage: speed_run.sh GEN_POINTS CGAL_MESH2 QTMESH... [-- SIZES...]}
CGAL=${2:?usage: speed_run.sh GEN_POINTS CGAL_MESH2 QTMESH... [-- SIZES...]}
shift 2
Q=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do Q+=("$1"); shift; done
[ $# -gt 0 ] && shift
SIZES=("$@")
[ ${#SIZES[@]} -eq 0 ] && SIZES=(10000 100000 1000000)
[ ${#Q[@]} -eq 0 ] && { echo "speed_run.sh: no qtmesh binary given" >&2; exit 2; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
for n in "${SIZES[@]}"; do
    "$GEN" uniform "$n" 3 "$T/u.node" >/dev/null || exit 1
    for q in "${Q[@]}"; do
        load=$(cut -d' ' -f1 /proc/loadavg)
        if (ulimit -v 16000000; timeout 1800 /usr/bin/time -f "%e %U %S %M" -o "$T/time" \
            "$q" mesh "$T/u.node" -o "$T/o.ele" --quiet 2>"$T/err"); then
            read -r wall user sys rss <"$T/time"
            tri=$(head -1 "$T/o.ele" | awk '{print $1}')
            printf 'uniform %-8s %-28s wall %7.2f s  user %7.2f s  sys %6.2f s  peak %8.1f MB  triangles %s  load %s\n' \
                "$n" "$q" "$wall" "$user" "$sys" "$(echo "$rss / 1000" | bc -l)" "$tri" "$load"
        else
            echo "uniform $n $q: failed: $(head -c 200 "$T/err" | tr '\n' ' ')"
        fi
        rm -f "$T"/o.*
    done
    load=$(cut -d' ' -f1 /proc/loadavg)
    if (ulimit -v 16000000; timeout 1800 /usr/bin/time -f "%e %U %S %M" -o "$T/time" \
        "$CGAL" "$T/u.node" >"$T/cgal" 2>"$T/err"); then
        read -r wall user sys rss <"$T/time"
        tri=$(grep -o -i -E '[0-9]+ triangles|triangles[^0-9]*[0-9]+' "$T/cgal" | grep -o -E '[0-9]+' | head -1)
        printf 'uniform %-8s %-28s wall %7.2f s  user %7.2f s  sys %6.2f s  peak %8.1f MB  triangles %s  load %s\n' \
            "$n" "cgal_mesh2 (hull)" "$wall" "$user" "$sys" "$(echo "$rss / 1000" | bc -l)" "$tri" "$load"
    else
        echo "uniform $n cgal_mesh2: failed: $(head -c 200 "$T/err" | tr '\n' ' ')"
    fi
done
