#!/bin/bash
# The real Gmsh (Debian's 4.8.4) reads our .msh (with regions) and what it writes back,
# in MSH 4.1 and 2.2, reads back through our readers to the same triangles and regions
# and the same points up to Gmsh's own output precision (it prints 16 significant
# digits, so its files do not round-trip doubles; ours do). A .poly mesh carries its
# segment edges: `gmsh -check` accepts the .msh and the MEDIT .mesh, and Gmsh keeps
# one line element per segment edge with the edge's marker as physical tag (.msh) or
# elementary tag (.mesh), and the names "boundary N" / "region N" / "domain", or the
# input's names; a mesh Gmsh makes from a .geo keeps its physical curves and names.
# Fails without gmsh (scripts/setup-debian.sh installs it).
# Usage: bash test_cli_gmsh.sh QTMESH DATA_DIR
Q=$1
D=$2
if ! command -v gmsh >/dev/null; then
    echo "FAIL: gmsh is not installed (scripts/setup-debian.sh installs it)"
    exit 1
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
say() { echo "FAIL: $*"; fail=1; }
# a hand-made mesh with two regions and awkward coordinates
printf '5 2 0 0\n1 0.1 -3.3000000000000003\n2 1e-7 2.5\n3 123456.78901234567 0.30000000000000004\n4 -0.0 1\n5 7 1e300\n' >"$T/r.node"
printf '3 3 1\n1 1 3 2 4\n2 2 3 4 4\n3 3 5 4 9\n' >"$T/r.ele"
"$Q" convert "$T/r.ele" "$T/r.msh" || say "convert r.msh"
meshes="r"
if "$Q" mesh "$D/circle_1000.node" -o "$T/c.msh" --quiet 2>/dev/null; then meshes="r c"; else say "mesh circle_1000"; fi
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

# gmsh -check must read the file and report no error
gmsh_check() {
    gmsh "$1" -check >"$T/check.log" 2>&1 || { say "gmsh -check $1 failed"; tail -3 "$T/check.log"; return; }
    grep -q "Error" "$T/check.log" && { say "gmsh -check $1 reports errors"; grep Error "$T/check.log" | head -3; }
    grep -q "Done reading" "$T/check.log" || say "gmsh -check did not read $1"
}
# "count tag" lines of the elements of type $2 in a MSH 2.2 file, tag column $3
# (4 = physical, 5 = elementary)
tags22() {
    awk -v ty="$2" -v col="$3" '/^\$Elements/ { e = 1; getline; next } /^\$EndElements/ { e = 0 }
        e && $2 == ty { print $col }' "$1" | sort -n | uniq -c | awk '{ print $1, $2 }'
}
# the segment edges as sorted "xa ya xb yb tag" lines (by coordinates: Gmsh may
# renumber nodes), from .node + .edge or from a MSH 2.2 file (tag column $2)
edges_of_edge() {
    awk 'FNR == 1 { f++; next } f == 1 { x[$1] = sprintf("%.12g %.12g", $2, $3); next }
        { a = x[$2]; b = x[$3]; if (a > b) { t = a; a = b; b = t } print a, b, $4 }' "$1" "$2" | sort
}
edges_of_msh22() {
    awk -v col="$2" '/^\$Nodes/ { n = 1; getline; next } /^\$EndNodes/ { n = 0 }
        n { x[$1] = sprintf("%.12g %.12g", $2, $3) }
        /^\$Elements/ { e = 1; getline; next } /^\$EndElements/ { e = 0 }
        e && $2 == 1 { k = 3 + $3; a = x[$(k + 1)]; b = x[$(k + 2)]; if (a > b) { t = a; a = b; b = t }
        print a, b, $(3 + col) }' "$1" | sort
}
for src in "$D/poly/two_regions.poly" "$D/square_holes.poly"; do
    b=$(basename "$src" .poly)
    "$Q" mesh "$src" -o "$T/$b.msh" --quiet && "$Q" mesh "$src" -o "$T/$b.mesh" --quiet &&
        "$Q" mesh "$src" -o "$T/$b.edge" --quiet && "$Q" mesh "$src" -o "$T/$b.ele" --quiet ||
        { say "mesh $b"; continue; }
    nedge=$(head -1 "$T/$b.edge" | awk '{ print $1 }')
    ntri=$(head -1 "$T/$b.ele" | awk '{ print $1 }')
    [ "$nedge" -gt 0 ] || say "$b: no segment edges"
    gmsh_check "$T/$b.msh"
    gmsh_check "$T/$b.mesh"
    grep -q "Info    : $ntri triangles" "$T/check.log" || say "$b.mesh: gmsh does not see $ntri triangles"
    grep -q "Info    : $nedge edges" "$T/check.log" || say "$b.mesh: gmsh does not see $nedge edges"
    gmsh "$T/$b.msh" -0 -o "$T/$b.22.msh" -format msh22 >/dev/null 2>&1 || say "gmsh re-save $b.msh"
    gmsh "$T/$b.mesh" -0 -o "$T/$b.m22.msh" -format msh22 -save_all >/dev/null 2>&1 || say "gmsh re-save $b.mesh"
    # one line element per segment edge, the same node pairs
    [ "$(tags22 "$T/$b.22.msh" 1 4 | awk '{ s += $1 } END { print s + 0 }')" = "$nedge" ] ||
        say "$b.msh: gmsh keeps $(tags22 "$T/$b.22.msh" 1 4 | awk '{ s += $1 } END { print s + 0 }') lines, the mesh has $nedge segment edges"
    [ "$(tags22 "$T/$b.22.msh" 2 4 | awk '{ s += $1 } END { print s + 0 }')" = "$ntri" ] ||
        say "$b.msh: gmsh does not keep the $ntri triangles"
    edges_of_edge "$T/$b.node" "$T/$b.edge" | cut -d' ' -f1-4 >"$T/want"
    edges_of_msh22 "$T/$b.22.msh" 1 | cut -d' ' -f1-4 >"$T/got"
    cmp -s "$T/want" "$T/got" || say "$b.msh: the line elements are not the segment edges"
    # MEDIT: gmsh makes the Edges refs the elementary tags: they are the markers
    edges_of_edge "$T/$b.node" "$T/$b.edge" >"$T/want"
    edges_of_msh22 "$T/$b.m22.msh" 2 >"$T/got"
    cmp -s "$T/want" "$T/got" || { say "$b.mesh: edges or their refs differ in gmsh"; diff "$T/want" "$T/got" | head -3; }
done
# two_regions: markers 1, 2, 4 are the physical curves, regions 3, 7 the surfaces
edges_of_edge "$T/two_regions.node" "$T/two_regions.edge" >"$T/want"
edges_of_msh22 "$T/two_regions.22.msh" 1 >"$T/got"
cmp -s "$T/want" "$T/got" || { say "two_regions.msh: physical tags of the lines are not the markers"; diff "$T/want" "$T/got" | head -3; }
[ "$(tags22 "$T/two_regions.22.msh" 2 4 | awk '{ print $2 }' | tr '\n' ' ')" = "3 7 " ] ||
    say "two_regions.msh: triangles not in physical surfaces 3 and 7"
for name in '1 1 "boundary 1"' '1 2 "boundary 2"' '1 4 "boundary 4"' '2 3 "region 3"' '2 7 "region 7"'; do
    grep -qx "$name" "$T/two_regions.22.msh" || say "two_regions: gmsh lost the physical name $name"
done
# square_holes: no regions, marker 0 on the boundary (Triangle's convention makes it
# 1), triangles in "domain"
grep -qx '1 1 "boundary 1"' "$T/square_holes.22.msh" && grep -qx '2 1 "domain"' "$T/square_holes.22.msh" ||
    say "square_holes: physical names \"boundary 1\" / \"domain\" missing"
# names of the input's physical groups survive convert (.msh 2.2 in, 4.1 out), and its
# lines stay segment edges with their physical tags as markers
cat >"$T/named.msh" <<'M'
$MeshFormat
2.2 0 8
$EndMeshFormat
$PhysicalNames
3
1 5 "inlet"
1 6 "no slip wall"
2 9 "fluid"
$EndPhysicalNames
$Nodes
4
1 0 0 0
2 1 0 0
3 1 1 0
4 0 1 0
$EndNodes
$Elements
6
1 1 2 5 1 1 2
2 1 2 6 2 2 3
3 1 2 6 2 3 4
4 1 2 6 2 4 1
5 2 2 9 1 1 2 3
6 2 2 9 1 1 3 4
$EndElements
M
"$Q" convert "$T/named.msh" "$T/named41.msh" || say "convert named.msh"
gmsh_check "$T/named41.msh"
gmsh "$T/named41.msh" -0 -o "$T/named22.msh" -format msh22 >/dev/null 2>&1 || say "gmsh re-save named41.msh"
for name in '1 5 "inlet"' '1 6 "no slip wall"' '2 9 "fluid"'; do
    grep -qx "$name" "$T/named41.msh" || say "named: we lost the physical name $name"
    grep -qx "$name" "$T/named22.msh" || say "named: gmsh does not keep the physical name $name"
done
[ "$(tags22 "$T/named22.msh" 1 4 | tr '\n' ' ')" = "1 5 3 6 " ] || say "named: lines are not 1 x tag 5, 3 x tag 6"
# a mesh Gmsh makes itself (physical curves "inlet" 11, "walls" 12, surface "fluid" 21)
# keeps its boundary lines, tags and names through convert to .msh and .vtu
cat >"$T/sq.geo" <<'G'
Point(1) = {0, 0, 0, 0.2};
Point(2) = {1, 0, 0, 0.2};
Point(3) = {1, 1, 0, 0.2};
Point(4) = {0, 1, 0, 0.2};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Curve("inlet", 11) = {4};
Physical Curve("walls", 12) = {1, 2, 3};
Physical Surface("fluid", 21) = {1};
G
if gmsh "$T/sq.geo" -2 -format msh22 -o "$T/g.msh" >/dev/null 2>&1; then
    want=$(tags22 "$T/g.msh" 1 4 | tr '\n' ' ')
    [ "$(echo "$want" | wc -w)" = 4 ] || say "gmsh's own mesh has no lines 11 and 12: $want"
    "$Q" convert "$T/g.msh" "$T/g41.msh" && "$Q" convert "$T/g.msh" "$T/g.vtu" || say "convert gmsh's mesh"
    "$Q" check "$T/g41.msh" | grep -q "result: valid" || say "check g41.msh"
    for name in '1 11 "inlet"' '1 12 "walls"' '2 21 "fluid"'; do
        grep -qx "$name" "$T/g41.msh" || say "gmsh's mesh: the name $name is lost in .msh"
    done
    gmsh_check "$T/g41.msh"
    gmsh "$T/g41.msh" -0 -o "$T/g22.msh" -format msh22 >/dev/null 2>&1 || say "gmsh re-save g41.msh"
    [ "$(tags22 "$T/g22.msh" 1 4 | tr '\n' ' ')" = "$want" ] || say "gmsh's mesh: lines/tags changed through our .msh"
    "$Q" convert "$T/g.vtu" "$T/gv.edge" || say "convert g.vtu"
    [ "$(tail -n +2 "$T/gv.edge" | awk '{ print $4 }' | sort -n | uniq -c | awk '{ print $1, $2 }' | tr '\n' ' ')" = "$want" ] ||
        say "gmsh's mesh: lines/markers changed through .vtu"
else
    say "gmsh -2 could not mesh sq.geo"
fi
[ $fail -eq 0 ] && echo "test_cli_gmsh: gmsh round trips of $meshes (MSH 4.1 and 2.2) identical; gmsh -check reads .msh and .mesh with the segment edges, markers and names"
exit $fail
