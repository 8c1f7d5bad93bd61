#!/bin/bash
# Theorem 8 on the generated families of tests/data/thm8/ (make_families.py: wedges of
# 0.1-18 degrees with points, dangling segments and chords at 1e-1..1e-6 of the leg
# from the apex, fans of acute wedges at one vertex, interface legs, notches, touching
# components, a lake with a 0.25-degree shore corner, an open spiral polyline). Each
# input is meshed with the vertex limit of its manifest line (--max-vertices: a run
# cannot grow without bound), then measured by `qtmesh check --input`: valid, every
# input point a vertex bit-exact, every segment a chain, the domain's area, and every
# triangle within Theorem 8's bound for the manifest's beta (computed by the
# generator from the written doubles): smallest angle >= min(arctan(1/3), beta),
# aspect <= max(5, 1/sin beta); the mesher must claim that beta. A manifest line
# "refuse 4" is a valid input still refused: exit 4 with "not supported yet" and no
# output file; "refuse 1" an input too coarse for doubles ("too coarse", exit 1). QTM_THM8_FILTER=REGEX runs only the matching names.
# Usage: bash test_cli_thm8_families.sh QTMESH DATA_DIR
Q=$1
D=$2/thm8
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
n=0
while read -r name beta lim expect code; do
    case "$name" in '#'* | '') continue ;; esac
    if [ -n "${QTM_THM8_FILTER:-}" ] && ! [[ $name =~ $QTM_THM8_FILTER ]]; then continue; fi
    n=$((n + 1))
    in=$D/$name.poly
    out=$T/$name.ele
    "$Q" mesh "$in" -o "$out" --max-vertices "$lim" --json >"$T/mesh.json" 2>"$T/err"
    rc=$?
    if [ "$expect" = refuse ]; then
        want="not supported yet"
        [ "$code" = 1 ] && want="too coarse for the input's size"
        if [ "$rc" != "$code" ] || ! grep -q "$want" "$T/err" || [ -e "$out" ]; then
            echo "FAIL $name: want exit $code '$want', got $rc: $(head -c 300 "$T/err")"
            fail=1
        else
            echo "$name: refused (exit $rc) as listed"
        fi
        continue
    fi
    if [ "$rc" != 0 ]; then
        echo "FAIL $name: exit $rc: $(head -c 400 "$T/err")"
        fail=1
        continue
    fi
    "$Q" check "$out" --input "$in" --json >"$T/check.json" 2>"$T/cerr"
    crc=$?
    num() { sed -n "s/.*\"$1\": *\([-0-9.eE+]*\).*/\1/p" "$2" | head -1; }
    claim=$(num input_angle_deg "$T/mesh.json")
    ma=$(num min_angle_deg "$T/check.json")
    asp=$(num max_aspect "$T/check.json")
    nt=$(num triangles "$T/check.json")
    verdict=$(awk -v b="$beta" -v c="$claim" -v ma="$ma" -v a="$asp" 'BEGIN {
        pi = atan2(0, -1); amin = atan2(1, 3) * 180 / pi; if (b < amin) amin = b
        amax = 1 / sin(b * pi / 180); if (amax < 5) amax = 5
        if (c == "" || (c - b > 1e-6 * b || b - c > 1e-6 * b)) { print "claims beta " c; exit }
        if (ma == "" || ma < amin - 1e-9) { print "min angle " ma " < " amin; exit }
        if (a == "" || a > amax * (1 + 1e-9)) { print "aspect " a " > " amax; exit }
        print "ok" }')
    if [ "$crc" != 0 ] || ! grep -q '"valid": true' "$T/check.json"; then
        echo "FAIL $name: qtmesh check exit $crc: $(grep -E '"(missing|area_mismatch|inverted|overlap|boundary_crossings)[a-z_]*": *[1-9]' "$T/check.json" | tr -d ' \n')"
        fail=1
    elif [ "$verdict" != ok ]; then
        echo "FAIL $name: $verdict (beta $beta)"
        fail=1
    else
        echo "$name: $nt triangles, min angle $ma, max aspect $asp (beta $beta)"
    fi
done <"$D/families.txt"
[ "$n" -gt 0 ] || { echo "FAIL: no family ran"; exit 1; }
exit $fail
