#!/usr/bin/env bash
# Mesh size next to CGAL, measured in one run (issues 3 and 4; a benchmark, not a test).
#
#   bench/size_tables.sh QTMESH [--out DIR] [--only REGEX] [--cgal PATH] [--no-meshcheck]
#
# QTMESH is the qtmesh CLI to measure (e.g. build/qtmesh). The CGAL peer is
# DIR(QTMESH)/bench/cgal_mesh2 (built with -DQTM_BUILD_BENCH=ON and libcgal-dev) unless
# --cgal names one; without either the script compiles bench/cgal_mesh2.cpp itself.
# A missing tool (qtmesh, `qtmesh check`, the CGAL peer, a C compiler, timeout,
# /usr/bin/python3) stops the script with a message. meshcheck.py (MESHCHECK, default
# /work/shared/tools/meshcheck.py) is optional: when the file is absent the checks are
# shown as "no meshcheck.py"; when it is present its Python packages must be too.
#
# Inputs (all written to DIR/data):
#   PSLGs (issue 3): tests/data/{square_holes,naca0012_box}.poly and
#     tests/data/poly/{three_airfoils,koch4,comb,star15,sharp5,close_holes,
#     degree6_interface}.poly (written by tests/data/poly/make_polys.py);
#   point sets (issue 4): the seeded generators of tests/support/point_sets.c (the ones
#     hard_inputs.c uses), via bench/size_points.c.
# Each input is meshed by `qtmesh mesh IN -o OUT.ele` in every mode that applies and by
# cgal_mesh2 (refine_Delaunay_mesh_2, sin^2(min angle) >= 0.125, i.e. 20.7 degrees, no
# size bound; point sets inside their bounding box, the graded pairs inside their
# bounding square); with a qtmesh that has --domain, also `--domain box`; every output is
# checked by `qtmesh check OUT --input IN --json` and, up to MESHCHECK_MAX_TRI triangles
# (default 3e6: it needs ~600 bytes per triangle), by meshcheck.py. Times are CPU
# (user+system of the whole process, bench/rusage_run.c). Every program runs under a 4 GiB
# address-space limit (SIZE_VMEM_KIB) and a 600 s timeout (SIZE_TIMEOUT), since the machine
# is shared. Markdown tables go to stdout (and DIR/tables.md), progress to stderr, raw
# files to DIR/raw/CASE/.
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
die() { echo "size_tables.sh: $*" >&2; exit 1; }
log() { echo "[size $(date +%H:%M:%S)] $*" >&2; }

[ $# -ge 1 ] || die "usage: bench/size_tables.sh QTMESH [--out DIR] [--only REGEX] [--cgal PATH] [--no-meshcheck]"
case "$1" in -h|--help) sed -n '2,/^set -u/p' "$0" | grep '^#'; exit 0 ;; esac
QTMESH=$1; shift
OUT=
ONLY=
CGAL=
DO_MC=1
MESHCHECK=${MESHCHECK:-/work/shared/tools/meshcheck.py}
MC_MAX_TRI=${MESHCHECK_MAX_TRI:-3000000}
VMEM_KIB=${SIZE_VMEM_KIB:-4194304}
TIMEOUT=${SIZE_TIMEOUT:-600}
while [ $# -gt 0 ]; do
  case "$1" in
    --out) OUT=$2; shift ;;
    --only) ONLY=$2; shift ;;
    --cgal) CGAL=$2; shift ;;
    --no-meshcheck) DO_MC=0 ;;
    *) die "unknown option $1" ;;
  esac
  shift
done

# ---- tools: fail loudly -------------------------------------------------------------
case "$QTMESH" in /*) ;; *) QTMESH=$PWD/$QTMESH ;; esac
[ -x "$QTMESH" ] || die "no qtmesh binary at $QTMESH"
"$QTMESH" check --help >/dev/null 2>&1 || die "$QTMESH has no working 'check' command"
command -v timeout >/dev/null || die "timeout (coreutils) is missing"
PY=/usr/bin/python3
[ -x $PY ] || die "$PY is missing"
CC=$(command -v cc || command -v gcc) || die "no C compiler (cc) to build bench/size_points.c"
[ -n "$OUT" ] || OUT=$(dirname "$QTMESH")/size-out
case "$OUT" in /*) ;; *) OUT=$PWD/$OUT ;; esac
mkdir -p "$OUT/data" "$OUT/mesh" "$OUT/raw" "$OUT/bin" || die "cannot create $OUT"

if [ -z "$CGAL" ]; then
  CGAL=$(dirname "$QTMESH")/bench/cgal_mesh2
  if [ ! -x "$CGAL" ]; then
    CGAL=$OUT/bin/cgal_mesh2
    if [ ! -x "$CGAL" ] || [ "$ROOT/bench/cgal_mesh2.cpp" -nt "$CGAL" ]; then
      [ -d /usr/include/CGAL ] || die "no CGAL peer: build with -DQTM_BUILD_BENCH=ON, pass --cgal, or apt-get install libcgal-dev"
      CXX=$(command -v c++ || command -v g++) || die "no C++ compiler to build the CGAL peer"
      log "compiling bench/cgal_mesh2.cpp"
      "$CXX" -O2 -DNDEBUG -std=c++17 -o "$CGAL" "$ROOT/bench/cgal_mesh2.cpp" -lgmp -lmpfr ||
        die "cannot compile bench/cgal_mesh2.cpp"
    fi
  fi
fi
[ -x "$CGAL" ] || die "no CGAL peer at $CGAL"
SP=$OUT/bin/size_points
if [ ! -x "$SP" ] || [ "$ROOT/bench/size_points.c" -nt "$SP" ]; then
  "$CC" -O2 -std=c11 -I"$ROOT/tests/support" -o "$SP" "$ROOT/bench/size_points.c" \
    "$ROOT/tests/support/point_sets.c" -lm || die "cannot compile bench/size_points.c"
fi
RU=$OUT/bin/rusage_run
if [ ! -x "$RU" ] || [ "$ROOT/bench/rusage_run.c" -nt "$RU" ]; then
  "$CC" -O2 -std=c11 -o "$RU" "$ROOT/bench/rusage_run.c" || die "cannot compile bench/rusage_run.c"
fi
MC_NOTE=
if [ $DO_MC = 0 ]; then
  MC_NOTE="meshcheck.py not run (--no-meshcheck)"
elif [ ! -f "$MESHCHECK" ]; then
  DO_MC=0; MC_NOTE="no meshcheck.py at $MESHCHECK"
else
  $PY -c 'import numpy, scipy' 2>/dev/null ||
    die "meshcheck.py needs python3-numpy and python3-scipy (apt-get install python3-numpy python3-scipy python3-meshio)"
fi
# qtmesh --domain (bounding box instead of the root box), when this qtmesh has it
HAVE_DOMAIN=0
"$QTMESH" mesh --help 2>/dev/null | grep -q -- '--domain' && HAVE_DOMAIN=1

want() { [ -z "$ONLY" ] || [[ "$1" =~ $ONLY ]]; }
lim() { ( ulimit -v "$VMEM_KIB"; exec "$@" ); }
ntri_of() { awk '!/^[ \t]*(#|$)/ {print $1; exit}' "$1"; }

# run_tool DIR TAG CMD...: runs CMD under the limits and bench/rusage_run; writes
# TAG.out, TAG.err, TAG.rc and TAG.time ("user_s sys_s maxrss_kib").
run_tool() {
  local dir=$1 tag=$2; shift 2
  lim "$RU" "$dir/$tag.time" timeout "$TIMEOUT" "$@" \
    >"$dir/$tag.out" 2>"$dir/$tag.err"
  echo $? >"$dir/$tag.rc"
}

# check DIR TAG MESH INPUT: qtmesh check and meshcheck.py on one output, then deletes it.
check() {
  local dir=$1 tag=$2 mesh=$3 in=$4 n
  run_tool "$dir" "$tag.qcheck" "$QTMESH" check "$mesh" --input "$in" --json
  n=$(ntri_of "$mesh")
  if [ $DO_MC = 0 ]; then
    echo "$MC_NOTE" >"$dir/$tag.mc.skip"
  elif [ "$n" -gt "$MC_MAX_TRI" ]; then
    echo "skipped: $n triangles > $MC_MAX_TRI" >"$dir/$tag.mc.skip"
  else
    run_tool "$dir" "$tag.mc" $PY "$MESHCHECK" "$mesh" --input "$in" --json
  fi
  rm -f "${mesh%.ele}.ele" "${mesh%.ele}.node" "${mesh%.ele}.edge"
}

# qt CASE INPUT TAG [options]: one qtmesh run and its checks.
qt() {
  local name=$1 in=$2 tag=$3; shift 3
  local dir=$OUT/raw/$name mesh=$OUT/mesh/$name.$tag.ele
  log "$name: qtmesh $tag"
  run_tool "$dir" "$tag" "$QTMESH" mesh "$in" -o "$mesh" --json --quiet "$@"
  if [ "$(cat "$dir/$tag.rc")" = 0 ]; then check "$dir" "$tag" "$mesh" "$in"
  else log "$name: qtmesh $tag exited $(cat "$dir/$tag.rc"): $(head -c 200 "$dir/$tag.err")"; fi
}

cg() { # cg CASE INPUT [options]
  local name=$1 in=$2; shift 2
  local dir=$OUT/raw/$name mesh=$OUT/mesh/$name.cgal.ele
  log "$name: cgal_mesh2 $*"
  run_tool "$dir" cgal "$CGAL" "$in" --json -o "$mesh" "$@"
  if [ "$(cat "$dir/cgal.rc")" = 0 ]; then check "$dir" cgal "$mesh" "$in"
  else log "$name: cgal_mesh2 exited $(cat "$dir/cgal.rc")"; fi
}

# one_case KIND(pslg|points) NAME INPUT CGAL_DOMAIN(pslg|bbox|square) MODES...; MODES
# from aspect, aspect+coarsen, nonobtuse, nonobtuse+coarsen, acute, and box (the
# default mode with --domain box, run only when this qtmesh has --domain)
one_case() {
  local kind=$1 name=$2 in=$3 cdom=$4; shift 4
  want "$name" || return 0
  rm -rf "$OUT/raw/$name"; mkdir -p "$OUT/raw/$name"
  grep -qx "$name" "$OUT/order" 2>/dev/null || echo "$name" >>"$OUT/order"
  local m opts modes=()
  for m in "$@"; do
    [ "$m" = box ] && [ $HAVE_DOMAIN = 0 ] && continue
    modes+=("$m")
  done
  printf 'kind=%s\ninput=%s\nn=%s\nmodes=%s\ncgal_domain=%s\n' "$kind" "$in" \
    "$(ntri_of "$in")" "${modes[*]}" "$cdom" >"$OUT/raw/$name/meta"
  for m in "${modes[@]}"; do
    if [ "$m" = box ]; then opts=(--domain box)
    else
      opts=(--guarantee "${m%%+*}")
      case "$m" in *+coarsen) opts+=(--coarsen) ;; esac
    fi
    qt "$name" "$in" "${m//+/_}" "${opts[@]}"
  done
  case "$cdom" in
    pslg) cg "$name" "$in" ;;
    bbox) cg "$name" "$in" --bbox ;;
    square) cg "$name" "$in" --square 1 ;;
  esac
}

# ---- run ----------------------------------------------------------------------------
{
  echo "date=$(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "host=$(uname -srm)"
  echo "cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -n 1), $(nproc) cores"
  echo "commit=$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null)"
  echo "qtmesh=$QTMESH"
  echo "cgal=$CGAL"
  echo "have_domain=$HAVE_DOMAIN"
  echo "meshcheck_max_tri=$MC_MAX_TRI"
  echo "mc_note=$MC_NOTE"
  echo "load_start=$(cut -d' ' -f1-3 /proc/loadavg)"
} >"$OUT/env"
[ -z "$ONLY" ] && { rm -rf "$OUT/raw" "$OUT/order"; mkdir -p "$OUT/raw"; }

# Issue 3: PSLGs, default mode and --coarsen (Theorems 6-8 only have the aspect mode).
T=$ROOT/tests/data
for f in square_holes naca0012_box poly/three_airfoils poly/koch4 poly/comb poly/star15 \
         poly/sharp5 poly/close_holes poly/degree6_interface; do
  name=$(basename "$f")
  [ -s "$T/$f.poly" ] || die "missing input $T/$f.poly"
  cp "$T/$f.poly" "$OUT/data/$name.poly"
  one_case pslg "$name" "$OUT/data/$name.poly" pslg aspect aspect+coarsen
done

# Issue 4: point sets. The generators and seeds of tests/support/hard_inputs.c, every
# mode on each; 1000-point sets of the same generators (the uniform and cluster sets are
# prefixes of the larger ones) give the acute mode inputs of the size issue 4 names and
# acute meshes small enough for meshcheck.py. CGAL and
# `--domain box` mesh the bounding box; for the graded pairs, whose bounding box is a
# 1 x 500*alpha strip (it needs ~500*alpha triangles at any bounded angle), CGAL meshes
# the bounding square (`--square 1`) and `--domain box` is not run.
ALL=(aspect aspect+coarsen nonobtuse nonobtuse+coarsen acute)
gen() { # gen NAME ARGS... -> DIR/data/NAME.node
  local f=$OUT/data/$1.node; shift
  [ -s "$f" ] || "$SP" "$@" "$f" || die "size_points $* failed"
  echo "$f"
}
point_case() { # point_case NAME "GENERATOR ARGS" CGAL_DOMAIN MODES...
  local name=$1 args=$2; shift 2
  want "$name" || return 0
  # shellcheck disable=SC2086
  one_case points "$name" "$(gen "$name" $args)" "$@"
}
point_case uniform_5000 "uniform 5000 1" bbox "${ALL[@]}" box
point_case clusters_5000 "clusters 5000 20 2" bbox "${ALL[@]}" box
point_case circle_2000 "circle 2000" bbox "${ALL[@]}" box
point_case grid_60x60 "grid 60" bbox "${ALL[@]}" box
point_case neardup_2000 "neardup 2000 1e-9 3" bbox "${ALL[@]}" box
for a in 1e1 1e2 1e3 1e4 1e5 1e6; do
  point_case "graded_a$a" "graded 1000 $a" square "${ALL[@]}"
done
point_case uniform_1000 "uniform 1000 1" bbox aspect acute box
point_case clusters_1000 "clusters 1000 20 2" bbox aspect acute box
point_case circle_1000 "circle 1000" bbox aspect acute box
point_case grid_32x32 "grid 32" bbox aspect acute box
point_case neardup_1000 "neardup 1000 1e-9 3" bbox aspect acute box

echo "load_end=$(cut -d' ' -f1-3 /proc/loadavg)" >>"$OUT/env"
log "done; raw results in $OUT/raw"
$PY "$ROOT/bench/size_report.py" "$OUT" | tee "$OUT/tables.md"
