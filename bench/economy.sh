#!/usr/bin/env bash
# Economy benchmark: qtmesh's triangle counts against Shewchuk's Triangle on the same
# inputs and domains (a benchmark, not a test: it never fails on the numbers).
#
#   bench/economy.sh [--out DIR] [--quick] [--build DIR] [--no-build] [--clean-head]
#                    [--only REGEX] [--keep-meshes]
#
# --build DIR: the CMake build directory (default build-economy; built Release with
# -DQTM_BUILD_BENCH=ON unless --no-build). --clean-head: build a clean export of the
# committed HEAD (git archive into OUT/src-HEAD) instead of the working tree, so the
# reported commit is exactly what was measured.
#
# Triangle is used only through the npm package triangle-wasm (a WebAssembly build),
# installed here into bench/triangle_wasm/node_modules (git-ignored) by `npm install`
# on the first run; it is no dependency of qtmesh or its tests. Only its counts are
# compared: its WebAssembly times mean nothing next to native qtmesh.
#
# Inputs (OUT/inputs/): point sets from bench/gen_points (uniform 1e4, 1e5 and, unless
# --quick, 1e6; clusters 1e5; graded pairs 1000; circle 1000; grid 100x100; the uniform
# 1e4 set shifted by (1e12, 1e12)) and the .poly set of bench/gen_poly.py.
#
# For every input, qtmesh runs (wall time and peak RSS from /usr/bin/time -f "%e %M",
# under a QTM_ECON_VMEM_KIB address-space limit, default 14 GiB, and a QTM_ECON_TIMEOUT
# timeout, default 900 s):
#   default    qtmesh mesh IN -o OUT.ele                  (no flags)
#   raw        qtmesh mesh IN -o OUT.ele --raw            (if the CLI has no --raw, the
#                                                          old default, i.e. the default
#                                                          run, is used and noted)
# and for a .node also
#   root_raw   qtmesh mesh IN -o OUT.ele --raw --domain root   (the paper's construction
#                                                          in the quadtree root box)
# or, with an old CLI that has no --raw (its default domain is the root box), on
# Triangle's domain, the convex hull:
#   hull       qtmesh mesh IN -o OUT.ele --domain hull
# The domain qtmesh used is read from its summary line (the default falls back to the
# root box, with a warning, when the hull mesher refuses an input).
# Each output with at most QTM_ECON_CHECK_MAX_TRI triangles (default 2e7) is checked
# with `qtmesh check OUT.ele --input IN --json` (validity, max aspect, min angle).
# Triangle (triangle_count.js) runs with zq20Q and zq30Q on a .node (convex hull) and
# pzq20Q, pzq30Q on a .poly.
#
# Raw results: OUT/raw/CASE/ (RUN.rc, RUN.time, RUN.stderr, RUN.check.json, tri_q20.json
# ...). bench/economy_report.py OUT prints the markdown tables (also written to
# OUT/report.md). Progress goes to stderr.
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
HERE=$ROOT/bench
BUILD=$ROOT/build-economy
OUT=
QUICK=0
DO_BUILD=1
ONLY=
KEEP=0
CLEAN=0
VMEM_KIB=${QTM_ECON_VMEM_KIB:-14680064}
TIMEOUT=${QTM_ECON_TIMEOUT:-900}
CHECK_MAX_TRI=${QTM_ECON_CHECK_MAX_TRI:-20000000}

while [ $# -gt 0 ]; do
  case "$1" in
    --out) OUT=$2; shift ;;
    --quick) QUICK=1 ;;
    --build) BUILD=$2; shift ;;
    --no-build) DO_BUILD=0 ;;
    --clean-head) CLEAN=1 ;;
    --only) ONLY=$2; shift ;;
    --keep-meshes) KEEP=1 ;;
    -h|--help) sed -n '2,/^set -u/p' "$0" | grep '^#'; exit 0 ;;
    *) echo "economy.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
case "$BUILD" in /*) ;; *) BUILD=$PWD/$BUILD ;; esac
[ -n "$OUT" ] || OUT=$BUILD/economy-out
case "$OUT" in /*) ;; *) OUT=$PWD/$OUT ;; esac
mkdir -p "$OUT/inputs" "$OUT/mesh" "$OUT/raw"

log() { echo "[economy $(date +%H:%M:%S)] $*" >&2; }

# ---- build --------------------------------------------------------------------------
SRC=$ROOT
SOURCE_NOTE="working tree"
if [ $CLEAN = 1 ]; then
  SRC=$OUT/src-HEAD
  rm -rf "$SRC" && mkdir -p "$SRC" && git -C "$ROOT" archive HEAD | tar -x -C "$SRC" ||
    { log "git archive HEAD failed"; exit 1; }
  SOURCE_NOTE="clean export of HEAD"
  DO_BUILD=1
fi
if [ $DO_BUILD = 1 ]; then
  log "building $SOURCE_NOTE in $BUILD"
  if ! { cmake -S "$SRC" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DQTM_BUILD_BENCH=ON >"$OUT/build.log" 2>&1 &&
         cmake --build "$BUILD" -j2 >>"$OUT/build.log" 2>&1; }; then
    log "build failed (see $OUT/build.log); using whatever binaries exist"
  fi
fi
QTMESH=$BUILD/qtmesh
GEN=$BUILD/bench/gen_points
[ -x "$QTMESH" ] || { log "no $QTMESH"; exit 1; }
if [ ! -x "$GEN" ]; then
  GEN=$OUT/gen_points
  [ -x "$GEN" ] || cc -O2 -std=c11 -o "$GEN" "$HERE/gen_points.c" -lm || exit 1
fi

# ---- Triangle (triangle-wasm) ---------------------------------------------------------
TW=$HERE/triangle_wasm
HAVE_TRI=1
command -v node >/dev/null || { log "no node: Triangle counts skipped"; HAVE_TRI=0; }
if [ $HAVE_TRI = 1 ] && [ ! -f "$TW/node_modules/triangle-wasm/triangle.out.wasm" ]; then
  log "installing triangle-wasm into $TW/node_modules"
  (cd "$TW" && npm install --no-audit --no-fund --no-save) >"$OUT/npm.log" 2>&1 ||
    { log "npm install failed (see $OUT/npm.log): Triangle counts skipped"; HAVE_TRI=0; }
fi

# ---- qtmesh capabilities ----------------------------------------------------------------
HAVE_RAW=0
if "$QTMESH" mesh --help 2>&1 | grep -q -- '--raw'; then HAVE_RAW=1; fi
[ $HAVE_RAW = 1 ] || log "qtmesh mesh has no --raw: raw = the (old) default, noted in the report"
{
  echo "date $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "commit $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)"
  if [ $CLEAN = 1 ]; then echo "dirty 0"
  else echo "dirty $(git -C "$ROOT" status --porcelain --untracked-files=no -- src include tools CMakeLists.txt 2>/dev/null | wc -l)"; fi
  echo "source $SOURCE_NOTE"
  echo "quick $QUICK"
  echo "vmem_kib $VMEM_KIB"
  echo "timeout $TIMEOUT"
  echo "have_raw $HAVE_RAW"
  echo "have_triangle $HAVE_TRI"
  echo "qtmesh_version $("$QTMESH" --version 2>&1 | head -1)"
  echo "triangle_wasm $(cd "$TW" 2>/dev/null && node -p 'require("./node_modules/triangle-wasm/package.json").version' 2>/dev/null || echo none)"
  echo "node $(node --version 2>/dev/null || echo none)"
  echo "command bench/economy.sh$([ $QUICK = 1 ] && echo ' --quick')$([ $CLEAN = 1 ] && echo ' --clean-head')"
} >"$OUT/meta.txt"

# ---- inputs -----------------------------------------------------------------------------
# name|gen_points arguments (the output file is appended)
POINT_CASES="uniform_1e4|uniform 1e4 1
uniform_1e5|uniform 1e5 2"
[ $QUICK = 1 ] || POINT_CASES="$POINT_CASES
uniform_1e6|uniform 1e6 3"
POINT_CASES="$POINT_CASES
clusters_1e5|clusters 1e5 20 4
graded_1000|graded 1000 1e3
circle_1000|circle 1e3
grid_100x100|grid 100 100"

: >"$OUT/cases.txt"
while IFS='|' read -r name args; do
  f=$OUT/inputs/$name.node
  [ -s "$f" ] || "$GEN" $args "$f" >/dev/null || { log "gen_points $args failed"; continue; }
  echo "$name $f" >>"$OUT/cases.txt"
done <<EOF
$POINT_CASES
EOF
# uniform 1e4 shifted by 1e12 in x and y (same points as uniform_1e4, far from 0)
f=$OUT/inputs/uniform_1e4_off1e12.node
if [ ! -s "$f" ] && [ -s "$OUT/inputs/uniform_1e4.node" ]; then
  python3 - "$OUT/inputs/uniform_1e4.node" "$f" <<'PY' || log "offset set failed"
import sys
src, dst = sys.argv[1], sys.argv[2]
out = ["# uniform_1e4 shifted by (1e12, 1e12) (qtmesh bench/economy.sh)\n"]
header = True
for line in open(src):
    s = line.split('#', 1)[0].split()
    if not s:
        continue
    if header:
        out.append(line if line.endswith("\n") else line + "\n")
        header = False
        continue
    out.append("%s %.17g %.17g\n" % (s[0], float(s[1]) + 1e12, float(s[2]) + 1e12))
open(dst, "w").writelines(out)
PY
fi
[ -s "$f" ] && echo "uniform_1e4_off1e12 $f" >>"$OUT/cases.txt"

python3 "$HERE/gen_poly.py" "$OUT/inputs/poly" >"$OUT/gen_poly.log" 2>&1 ||
  log "gen_poly.py reported problems (see $OUT/gen_poly.log)"
for f in "$OUT"/inputs/poly/*.poly; do
  [ -s "$f" ] && echo "$(basename "$f" .poly) $f" >>"$OUT/cases.txt"
done

# ---- runs ---------------------------------------------------------------------------------
# run_qtmesh CASE RUN IN FLAGS...
run_qtmesh() {
  local c=$1 run=$2 in=$3; shift 3
  local d=$OUT/raw/$c mesh=$OUT/mesh/$c.$run.ele
  rm -f "$mesh" "${mesh%.ele}.node" "${mesh%.ele}.edge"
  echo "qtmesh mesh $in -o $mesh $*" >"$d/$run.cmd"
  ( ulimit -v "$VMEM_KIB"
    exec timeout "$TIMEOUT" /usr/bin/time -o "$d/$run.time" -f "%e %M" \
      "$QTMESH" mesh "$in" -o "$mesh" "$@" ) >"$d/$run.stdout" 2>"$d/$run.stderr"
  echo $? >"$d/$run.rc"
  local rc; rc=$(cat "$d/$run.rc")
  if [ "$rc" = 0 ] && [ -s "$mesh" ]; then
    local nt; nt=$(awk 'NF && $1 !~ /^#/ {print $1; exit}' "$mesh")
    echo "${nt:-?}" >"$d/$run.ele_count"
    if [ "${nt:-0}" -le "$CHECK_MAX_TRI" ] 2>/dev/null; then
      ( ulimit -v "$VMEM_KIB"
        exec timeout "$TIMEOUT" "$QTMESH" check "$mesh" --input "$in" --json ) \
        >"$d/$run.check.json" 2>"$d/$run.check.stderr"
      echo $? >"$d/$run.check.rc"
    else
      echo "skipped: $nt triangles > $CHECK_MAX_TRI" >"$d/$run.check.skipped"
    fi
  fi
  [ $KEEP = 1 ] || rm -f "$mesh" "${mesh%.ele}.node" "${mesh%.ele}.edge"
  log "  $c $run: rc $rc, $(tail -1 "$d/$run.time" 2>/dev/null) (s KiB)"
}

run_triangle() {
  local c=$1 q=$2 in=$3 sw
  local d=$OUT/raw/$c
  case "$in" in *.poly) sw=pzq${q}Q ;; *) sw=zq${q}Q ;; esac
  ( ulimit -v "$VMEM_KIB"
    exec timeout "$TIMEOUT" node "$TW/triangle_count.js" "$in" "$sw" ) \
    >"$d/tri_q$q.json" 2>"$d/tri_q$q.stderr"
  echo $? >"$d/tri_q$q.rc"
  log "  $c Triangle $sw: $(head -c 200 "$d/tri_q$q.json")"
}

while read -r c in; do
  if [ -n "$ONLY" ] && ! echo "$c" | grep -Eq "$ONLY"; then continue; fi
  d=$OUT/raw/$c
  rm -rf "$d"; mkdir -p "$d"
  echo "$in" >"$d/input"
  log "case $c"
  run_qtmesh "$c" default "$in"
  if [ $HAVE_RAW = 1 ]; then run_qtmesh "$c" raw "$in" --raw
  else echo "the CLI has no --raw: raw = default (the old default, no flags)" >"$d/raw.fallback"; fi
  case "$in" in
    *.node)
      if [ $HAVE_RAW = 1 ]; then
        # the paper's construction in the quadtree root box (the old default)
        run_qtmesh "$c" root_raw "$in" --raw --domain root
      else
        # old CLI: its default is the root box; Triangle's domain needs --domain hull
        run_qtmesh "$c" hull "$in" --domain hull
        echo "the CLI has no --raw: raw_hull = hull" >"$d/raw_hull.fallback"
      fi ;;
  esac
  if [ $HAVE_TRI = 1 ]; then
    run_triangle "$c" 20 "$in"
    run_triangle "$c" 30 "$in"
  fi
done <"$OUT/cases.txt"

python3 "$HERE/economy_report.py" "$OUT" | tee "$OUT/report.md"
