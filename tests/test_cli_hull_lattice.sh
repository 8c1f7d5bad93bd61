#!/bin/bash
# qtmesh mesh --domain hull on lattice-like point sets, whose hull sides carry long runs
# of short collinear (or, after rounding, nearly collinear) boundary segments:
#  - integer grids 100x100 and 40x40: a box outside the hull beside such a run has its
#    box, expanded by its side, meet more than 64 of them (it used to fail with "more
#    than 64 segments meet the neighbourhood of one box" and fall back to the root box);
#  - a 50x50 lattice rotated by 30 and by 17 degrees: its rows are collinear only
#    before rounding, so some points are 1e-17 inside the exact hull (they used to be
#    refused as too close for double precision): they are put on the boundary;
#  - the graded pairs (0, k), (1, k), k = 1..500 (two hull sides of 499 segments each);
#  - two concentric circles (400 and 200 points).
# Each must mesh in its hull (no fallback warning), pass `qtmesh check --input`, keep
# every input point on the boundary that lies on the hull, meet the bounds the summary
# claims (aspect <= 5, angles >= 18.43 here: every hull angle is >= 90 degrees), and
# the lattices must have the hull's area.
# Usage: bash test_cli_hull_lattice.sh QTMESH DATA_DIR
Q=$1
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
say() { echo "FAIL: $*"; fail=1; }

grid() { # NX NY
    awk -v nx="$1" -v ny="$2" 'BEGIN { print nx * ny, 2, 0, 0; k = 1
        for (j = 0; j < ny; j++) for (i = 0; i < nx; i++) print k++, i, j }'
}
rotated() { # N DEGREES
    awk -v n="$1" -v a="$2" 'BEGIN { pi = atan2(0, -1); c = cos(a * pi / 180); s = sin(a * pi / 180)
        print n * n, 2, 0, 0; k = 1
        for (j = 0; j < n; j++) for (i = 0; i < n; i++)
            printf "%d %.17g %.17g\n", k++, 3 + i * c - j * s, 7 + i * s + j * c }'
}
graded() { # N
    awk -v n="$1" 'BEGIN { print n, 2, 0, 0; k = 1
        for (i = 1; i <= n / 2; i++) { print k++, 0, i; print k++, 1, i } }'
}
circles() { # N1 N2
    awk -v n1="$1" -v n2="$2" 'BEGIN { pi = atan2(0, -1); print n1 + n2, 2, 0, 0; k = 1
        for (i = 0; i < n1; i++) printf "%d %.17g %.17g\n", k++, cos(2 * pi * i / n1), sin(2 * pi * i / n1)
        for (i = 0; i < n2; i++) printf "%d %.17g %.17g\n", k++, 0.5 * cos(2 * pi * i / n2), 0.5 * sin(2 * pi * i / n2) }'
}
area() {
    awk 'FNR == NR { if (FNR > 1 && $1 !~ /^#/) { x[$1] = $2; y[$1] = $3 } next }
         FNR > 1 && $1 !~ /^#/ { a += (x[$3] - x[$2]) * (y[$4] - y[$2]) - (y[$3] - y[$2]) * (x[$4] - x[$2]) }
         END { printf "%.9g\n", a / 2 }' "$1.node" "$1.ele"
}

grid 100 100 >"$T/grid100.node"
grid 40 40 >"$T/grid40.node"
rotated 50 30 >"$T/rot30.node"
rotated 50 17 >"$T/rot17.node"
graded 1000 >"$T/graded.node"
circles 400 200 >"$T/circles.node"

# NAME, expected hull area ("-": not checked), points on the hull boundary ("-": not checked)
while read -r name want onb; do
    IN=$T/$name.node
    OUT=$T/out_$name
    for mode in default raw; do
        opt=""; [ $mode = raw ] && opt=--raw
        [ $mode = raw ] && [ "$name" != grid40 ] && [ "$name" != rot30 ] && continue
        "$Q" mesh "$IN" -o "$OUT.ele" --domain hull $opt 2>"$T/err" >/dev/null || { say "$name $mode: exit $?"; cat "$T/err"; continue; }
        grep -qi warning "$T/err" && { say "$name $mode: warning"; cat "$T/err"; }
        grep -q "convex hull, .*bounds: aspect <= 5, angles >= 18.43" "$T/err" || { say "$name $mode: summary"; cat "$T/err"; }
        "$Q" check "$OUT.ele" --input "$IN" --json >"$T/rep" || { say "$name $mode: check exit"; cat "$T/rep"; }
        grep -q '"valid": true' "$T/rep" || { say "$name $mode: not valid"; cat "$T/rep"; }
        awk -F'[:,]' '/"min_angle_deg"/ { if (!($2 >= 18.43 - 1e-9)) bad = 1 }
                      /"max_aspect"/ { if (!($2 <= 5 * (1 + 1e-9))) bad = 1 }
                      /"missing_input_points"/ { if ($2 + 0 != 0) bad = 1 }
                      END { exit bad }' "$T/rep" || { say "$name $mode: bounds"; grep -E 'min_angle|max_aspect|missing' "$T/rep"; }
        if [ "$want" != - ]; then
            A=$(area "$OUT")
            awk -v a="$A" -v w="$want" 'BEGIN { d = a - w; if (d < 0) d = -d; exit !(d <= 1e-9 * w) }' ||
                say "$name $mode: area $A, expected $want"
        fi
        if [ "$onb" != - ]; then
            # input points (numbered 1..N first) at the ends of the boundary edges
            N=$(awk 'NR == 1 { print $1 }' "$IN")
            nb=$(awk -v N="$N" 'NR > 1 && $1 !~ /^#/ { if ($2 <= N) v[$2] = 1; if ($3 <= N) v[$3] = 1 }
                 END { n = 0; for (k in v) n++; print n }' "$OUT.edge")
            [ "$nb" = "$onb" ] || say "$name $mode: $nb input points on the boundary edges, expected $onb"
        fi
        n=$(awk 'NR == 1 { print $1 }' "$OUT.ele")
        echo "$name $mode: $n triangles, $(grep -E '"min_angle_deg"|"max_aspect"' "$T/rep" | tr -d ' \n')"
    done
done <<'LIST'
grid100 9801 396
grid40 1521 156
rot30 2401 196
rot17 2401 196
graded 499 -
circles - -
LIST
exit $fail
