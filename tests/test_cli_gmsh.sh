#!/bin/bash
# The real Gmsh reads our .msh (with regions) and what it writes back, in MSH 4.1 and
# 2.2, reads back through our readers to the same triangles and regions and the same
# points up to Gmsh's own output precision (it prints 16 significant digits, so its
# files do not round-trip doubles; ours do). Skips (passes with SKIP) without gmsh.
# Usage: bash test_cli_gmsh.sh QTMESH DATA_DIR
Q=$1
D=$2
if ! command -v gmsh >/dev/null; then echo "SKIP: gmsh is not installed"; exit 0; fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
say() { echo "FAIL: $*"; fail=1; }
# a hand-made mesh with two regions and awkward coordinates
printf '5 2 0 0\n1 0.1 -3.3000000000000003\n2 1e-7 2.5\n3 123456.78901234567 0.30000000000000004\n4 -0.0 1\n5 7 1e300\n' >"$T/r.node"
printf '3 3 1\n1 1 3 2 4\n2 2 3 4 4\n3 3 5 4 9\n' >"$T/r.ele"
"$Q" convert "$T/r.ele" "$T/r.msh" || say "convert r.msh"
meshes="r"
if "$Q" mesh "$D/circle_1000.node" -o "$T/c.msh" --quiet 2>/dev/null; then meshes="r c"; fi
for b in $meshes; do
    "$Q" convert "$T/$b.msh" "$T/$b.ele" || say "convert $b"
    for fmt in msh41 msh22; do
        gmsh "$T/$b.msh" -0 -o "$T/$b.$fmt.msh" -format $fmt >"$T/gmsh.log" 2>&1 ||
            { say "gmsh could not read $b.msh"; tail -3 "$T/gmsh.log"; continue; }
        "$Q" convert "$T/$b.$fmt.msh" "$T/$b.$fmt.ele" 2>"$T/err" ||
            { say "our reader rejects gmsh's $fmt output"; cat "$T/err"; continue; }
        paste -d' ' "$T/$b.node" "$T/$b.$fmt.node" | awk 'NR > 1 {
            for (k = 2; k <= 3; k++) { a = $k; b = $(k + 4); d = a - b; if (d < 0) d = -d;
                m = a < 0 ? -a : a; if (d > 1e-15 * m) bad++ } }
            END { exit bad > 0 }' || say "$b: points changed through gmsh $fmt"
        [ "$(wc -l <"$T/$b.node")" = "$(wc -l <"$T/$b.$fmt.node")" ] || say "$b: vertex count changed"
        # same triangles with the same regions (gmsh may reorder elements)
        tail -n +2 "$T/$b.ele" | cut -d' ' -f2- | sort >"$T/want"
        tail -n +2 "$T/$b.$fmt.ele" | cut -d' ' -f2- | sort >"$T/got"
        cmp -s "$T/want" "$T/got" || { say "$b: triangles/regions changed through gmsh $fmt"; diff "$T/want" "$T/got" | head -5; }
    done
done
[ $fail -eq 0 ] && echo "test_cli_gmsh: gmsh round trips of $meshes (MSH 4.1 and 2.2) identical"
exit $fail
