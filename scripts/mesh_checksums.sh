#!/bin/bash
# Checksums of the meshes qtmesh makes on a fixed suite (issue 10 item 5): before and
# after a refactor that must not change any mesh, run this with each build and diff
# the two lists; a line that differs names the input and mode whose .node/.ele changed.
# Suite: every .node and .poly in tests/data (top level) and tests/data/poly/good, in
# every mode that applies (aspect default and --raw; nonobtuse and acute on point sets
# of at most 1000 points, whose reductions are slow), plus --domain root and box for
# point sets.
# Usage: scripts/mesh_checksums.sh QTMESH [DATA_DIR] > checksums.txt
Q=${1:?usage: mesh_checksums.sh QTMESH [DATA_DIR]}
D=${2:-$(dirname "$0")/../tests/data}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
run() { # label input options...
    local label=$1 in=$2
    shift 2
    if "$Q" mesh "$in" -o "$T/out.ele" --quiet "$@" 2>"$T/err"; then
        echo "$(cat "$T/out.node" "$T/out.ele" | md5sum | cut -c1-32)  $label"
    else
        echo "exit-$?  $label: $(head -c 120 "$T/err" | tr '\n' ' ')"
    fi
    rm -f "$T"/out.*
}
for f in "$D"/*.node "$D"/*.poly "$D"/poly/good/*.poly; do
    [ -e "$f" ] || continue
    b=${f#"$D"/}
    run "$b default" "$f"
    run "$b raw" "$f" --raw
    case $f in
    *.node)
        n=$(awk '!/^#/ && NF { print $1; exit }' "$f")
        run "$b root" "$f" --domain root
        run "$b box" "$f" --domain box
        if [ "$n" -le 1000 ]; then
            for g in nonobtuse acute; do
                run "$b $g" "$f" --guarantee "$g"
                run "$b $g raw" "$f" --guarantee "$g" --raw
            done
        fi
        ;;
    esac
done
