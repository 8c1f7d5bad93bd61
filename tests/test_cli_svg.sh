#!/bin/bash
# SVG pictures: by default the whole mesh is inside the picture (every triangle drawn,
# every coordinate inside the viewBox), --svg-view input frames the input points;
# extreme coordinates (+-1e308, 5e-324) give a sane picture (no overflowed width);
# qtmesh check --svg writes the quality histograms with the report's counts.
# Usage: bash test_cli_svg.sh QTMESH DATA_DIR
Q=$1
D=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
say() { echo "FAIL: $*"; fail=1; }

# viewbox FILE: "W H" of the viewBox
viewbox() { sed -n 's/.*viewBox="0 0 \([0-9]*\) \([0-9]*\)".*/\1 \2/p' "$1" | head -1; }
# inside FILE: every path coordinate of the triangles lies in the viewBox; prints the
# number of triangles drawn
inside() {
    local vb
    vb=$(viewbox "$1")
    [ -n "$vb" ] || { say "$1: no viewBox"; return; }
    sed -n '/<g stroke/,/<\/g>/p' "$1" | grep -o 'd="[^"]*"' | tr 'MLZ' '\n\n\n' | grep -v '^d=\|^"' |
        awk -v W="${vb% *}" -v H="${vb#* }" 'NF == 2 { n++; if ($1 < 0 || $1 > W || $2 < 0 || $2 > H) bad++ }
            END { if (bad) print "outside " bad; print n / 3 }'
}
# triangles FILE.ele: the element count in its header
triangles() { head -1 "$1" | awk '{ print $1 }'; }

# 1. the whole mesh by default; with the root box of a quadtree the input view crops
"$Q" mesh "$D/uniform_1e3.node" --domain root -o "$T/root.ele" --quiet || say "mesh root"
"$Q" convert "$T/root.ele" "$T/root.svg" || say "convert svg"
"$Q" mesh "$D/uniform_1e3.node" --domain root -o "$T/m.svg" --quiet || say "mesh svg"
"$Q" mesh "$D/uniform_1e3.node" --domain root -o "$T/i.svg" --svg-view input --quiet || say "mesh svg input view"
nt=$(triangles "$T/root.ele")
for f in root m; do
    got=$(inside "$T/$f.svg")
    [ "$got" = "$nt" ] || say "$f.svg: drawn '$got', expected all $nt triangles inside the picture"
done
tris() { sed -n '/<g stroke/,/<\/g>/p' "$1"; }
# the same triangles either way (a mesh read back has no input points to dot)
[ "$(tris "$T/root.svg")" = "$(tris "$T/m.svg")" ] || say "mesh -o X.svg and convert to .svg draw different triangles"
drawn=$(sed -n '/<g stroke/,/<\/g>/p' "$T/i.svg" | grep -o 'Z' | wc -l)
[ "$drawn" -gt 0 ] && [ "$drawn" -lt "$nt" ] || say "input view: $drawn of $nt triangles drawn (expected a part)"
# the input points (the last path, dots) are inside the input view
vb=$(viewbox "$T/i.svg")
tail -2 "$T/i.svg" | grep -o 'd="[^"]*"' | tr 'Mh' '\n\n' | awk -v W="${vb% *}" -v H="${vb#* }" \
    'NF == 2 { n++; if ($1 < 0 || $1 > W || $2 < 0 || $2 > H) bad++ } END { exit !(n == 1000 && !bad) }' \
    || say "input view: the 1000 input points are not all inside"
"$Q" mesh "$D/uniform_1e3.node" -o "$T/x.svg" --svg-view cropped --quiet 2>/dev/null
[ $? -eq 2 ] || say "--svg-view cropped accepted"
[ -e "$T/x.svg" ] && say "bad --svg-view left a file"

# 2. extreme coordinates: no overflow, every vertex inside a picture of about 1000 px
printf '3 2 0 0\n1 -1e308 -1e308\n2 1e308 -1e308\n3 0 1e308\n' >"$T/big.node"
printf '3 2 0 0\n1 0 0\n2 5e-324 0\n3 0 5e-324\n' >"$T/tiny.node"
printf '4 2 0 0\n1 -1.7976931348623157e308 0\n2 5e-324 -1e308\n3 1.7976931348623157e308 0\n4 5e-324 1e308\n' >"$T/mixed.node"
printf '1 3 0\n1 1 2 3\n' >"$T/big.ele"
cp "$T/big.ele" "$T/tiny.ele"
printf '2 3 0\n1 1 2 3\n2 1 3 4\n' >"$T/mixed.ele"
for f in big tiny mixed; do
    "$Q" convert "$T/$f.ele" "$T/$f.svg" || { say "convert $f"; continue; }
    w=$(sed -n 's/.*<svg [^>]*width="\([^"]*\)" height="\([^"]*\)".*/\1 \2/p' "$T/$f.svg")
    case "$w" in
    *-*|"") say "$f.svg: width/height '$w'" ;;
    esac
    for v in $w; do [ "$v" -ge 100 ] && [ "$v" -le 1100 ] || say "$f.svg: size $v not about 1000 px"; done
    want=$(triangles "$T/$f.ele")
    got=$(inside "$T/$f.svg")
    [ "$got" = "$want" ] || say "$f.svg: '$got' triangles inside, expected $want"
    grep -q -- '-9223372036854775808' "$T/$f.svg" && say "$f.svg: overflowed coordinate"
done

# 3. check --svg: the histograms carry the counts of the report
"$Q" mesh "$D/uniform_1e3.node" -o "$T/u.ele" --quiet || say "mesh u"
"$Q" check "$T/u.ele" --json --svg "$T/h.svg" >"$T/h.json" || say "check --svg"
[ -s "$T/h.svg" ] || say "no histogram picture"
head -c 200 "$T/h.svg" | grep -q "<svg" || say "histogram: not an SVG"
grep -q "</svg>" "$T/h.svg" || say "histogram: not complete"
grep -Eq 'href|<image|<script|@import' "$T/h.svg" && say "histogram: not self-contained"
counts() { # counts GROUP [FILE]: the count labels of one chart, in order
    sed -n "/<g id=\"$1\">/,/<\/g>/p" "${2:-$T/h.svg}" | sed -n 's/.*class="count"[^>]*>\([0-9]*\)<.*/\1/p' | tr '\n' ' '
}
want=$(grep -o '"angle_histogram": \[[^]]*\]' "$T/h.json" | tr -dc '0-9 ' | tr -s ' ' | sed 's/^ //')
got=$(counts angles | sed 's/ $//')
[ -n "$want" ] && [ "$got" = "$want" ] || say "angle bars '$got', report '$want'"
ntri=$(triangles "$T/u.ele")
sum=$(counts aspect | awk '{ for (i = 1; i <= NF; i++) s += $i; print s + 0, NF }')
[ "$sum" = "$ntri 10" ] || say "aspect bars: sum and bins '$sum', expected $ntri triangles in 10 bins"
grep -q "max 4.9\|max [0-4]\." "$T/h.svg" || say "histogram title lacks the max aspect"
# a right isosceles pair: aspect exactly 2 falls in the 1.67-2 bin, angles 45 and 90
printf '4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n' >"$T/sq.node"
printf '2 3 0\n1 1 2 3\n2 1 3 4\n' >"$T/sq.ele"
"$Q" check "$T/sq.ele" --svg "$T/sq.svg" >/dev/null || say "check square --svg"
[ "$(counts aspect "$T/sq.svg")" = "0 0 0 2 0 0 0 0 0 0 " ] || say "square aspect bars '$(counts aspect "$T/sq.svg")'"
[ "$(counts angles "$T/sq.svg")" = "0 0 0 0 4 0 0 0 2 0 0 0 0 0 0 0 0 0 " ] || say "square angle bars '$(counts angles "$T/sq.svg")'"
# refused: not .svg (exit 2), and an unwritable place (exit 1, no report, no file)
"$Q" check "$T/sq.ele" --svg "$T/sq.png" >/dev/null 2>&1
[ $? -eq 2 ] || say "--svg X.png accepted"
"$Q" check "$T/sq.ele" --svg "$T/none/sq.svg" >"$T/out" 2>/dev/null
[ $? -eq 1 ] || say "--svg into a missing folder: not exit 1"
[ -s "$T/out" ] && say "report printed although the picture failed"
ls "$T" | grep -q '\.tmp' && say "temporary file left behind"

[ $fail -eq 0 ] && echo "test_cli_svg: all passed"
exit $fail
