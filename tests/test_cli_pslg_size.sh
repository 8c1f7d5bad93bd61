#!/bin/bash
# qtmesh mesh X.poly --max-size H: the mesh is written, `qtmesh check --input X.poly`
# passes (valid, input points and segments present), and every triangle edge,
# measured from the .node/.ele conversion, is <= H.
# Usage: bash test_cli_pslg_size.sh QTMESH DATA_DIR
Q=$1
D=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
one() { # one FILE H
    "$Q" mesh "$D/$1" --max-size "$2" -o "$T/out.msh" >"$T/log" 2>&1 || { echo "FAIL mesh $1 H=$2"; cat "$T/log"; fail=1; return; }
    "$Q" check "$T/out.msh" --input "$D/$1" >"$T/chk" 2>&1 || { echo "FAIL check $1 H=$2"; cat "$T/chk"; fail=1; return; }
    grep -q "result: valid" "$T/chk" || { echo "FAIL $1: not valid"; fail=1; }
    "$Q" convert "$T/out.msh" "$T/out.ele" >/dev/null 2>&1 || { echo "FAIL convert $1"; fail=1; return; }
    # longest edge from the .node / .ele pair (first index may be 0 or 1: keyed by index)
    longest=$(awk 'FNR == NR { if (FNR > 1 && $1 !~ /^#/ && NF >= 3) { x[$1] = $2; y[$1] = $3 } next }
        FNR > 1 && $1 !~ /^#/ && NF >= 4 {
            for (i = 2; i <= 4; i++) { a = $i; b = $(i == 4 ? 2 : i + 1)
                d = sqrt((x[a] - x[b]) ^ 2 + (y[a] - y[b]) ^ 2); if (d > m) m = d } }
        END { printf "%.17g", m }' "$T/out.node" "$T/out.ele")
    awk -v m="$longest" -v h="$2" 'BEGIN { exit !(m > 0 && m <= h * (1 + 1e-12)) }' ||
        { echo "FAIL $1: longest edge $longest > $2"; fail=1; }
    echo "$1 --max-size $2: $(grep -o '[0-9]* triangles' "$T/log" | head -1), longest edge $longest"
}
one square_holes.poly 0.05
one naca0012_box.poly 1
one poly/degree6_interface.poly 0.05
one poly/sharp5.poly 0.1
exit $fail
