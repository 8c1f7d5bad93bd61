#!/bin/bash
# .vtu as an input of check and convert: a mesh written as .vtu and converted to
# .node/.ele/.edge gives the same files, byte for byte, as writing those directly
# (coordinates bit-exact, triangles, regions, segment edges and markers); check reads
# it; malformed .vtu files fail with exit 1 and FILE:LINE. Needs no external tool.
# Usage: bash test_cli_vtu.sh QTMESH DATA_DIR
Q=$1
D=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
say() { echo "FAIL: $*"; fail=1; }
n=0
for src in "$D/poly/two_regions.poly" "$D/square_holes.poly" "$D/circle_1000.node"; do
    b=$(basename "$src"); b=${b%.*}
    "$Q" mesh "$src" -o "$T/$b.vtu" --quiet || { say "mesh $b.vtu"; continue; }
    "$Q" mesh "$src" -o "$T/$b.ele" --quiet || { say "mesh $b.ele"; continue; }
    "$Q" mesh "$src" -o "$T/$b.edge" --quiet || { say "mesh $b.edge"; continue; }
    "$Q" convert "$T/$b.vtu" "$T/$b.back.ele" 2>"$T/err" || { say "convert $b.vtu"; cat "$T/err"; continue; }
    for e in node ele; do
        cmp -s "$T/$b.$e" "$T/$b.back.$e" || say "$b: .$e differs after .vtu"
    done
    "$Q" convert "$T/$b.vtu" "$T/$b.back.edge" || say "convert $b.vtu to .edge"
    cmp -s "$T/$b.edge" "$T/$b.back.edge" || say "$b: .edge (segment edges, markers) differs after .vtu"
    "$Q" check "$T/$b.vtu" --input "$src" >"$T/out" 2>&1 || { say "check $b.vtu"; cat "$T/out"; }
    grep -q "result: valid" "$T/out" || say "$b: check does not say valid"
    # .vtu -> .vtu is the same file
    "$Q" convert "$T/$b.vtu" "$T/$b.again.vtu" && cmp -s "$T/$b.vtu" "$T/$b.again.vtu" ||
        say "$b: .vtu -> .vtu changed the file"
    n=$((n + 1))
done
# the segment edges are there: two_regions has 3 markers
[ "$(tail -n +2 "$T/two_regions.back.edge" | awk '{print $4}' | sort -u | tr '\n' ' ')" = "1 2 4 " ] ||
    say "two_regions: markers of the segment edges are not 1 2 4"
# malformed input: exit 1, FILE:LINE
sed 's/NumberOfCells="[0-9]*"/NumberOfCells="12"/' "$T/two_regions.vtu" >"$T/bad1.vtu"
sed '7s/ 0$/ x/' "$T/two_regions.vtu" >"$T/bad2.vtu"
head -c 3000 "$T/two_regions.vtu" >"$T/bad3.vtu"
for k in 1 2 3; do
    "$Q" check "$T/bad$k.vtu" >/dev/null 2>"$T/err"
    rc=$?
    [ $rc = 1 ] || say "bad$k.vtu: exit $rc, expected 1"
    grep -Eq "bad$k.vtu:[0-9]+: " "$T/err" || { say "bad$k.vtu: no FILE:LINE in the message"; cat "$T/err"; }
done
"$Q" check "$T/bad2.vtu" 2>&1 | grep -q "bad2.vtu:7: points: expected a number, found 'x'" ||
    say "bad2.vtu: message does not name line 7 and the token"
[ $fail -eq 0 ] && echo "test_cli_vtu: $n meshes through .vtu identical (.node .ele .edge), check reads .vtu, bad files rejected at their lines"
exit $fail
