#!/usr/bin/env bash
# qtmesh benchmark harness (a benchmark, not a test: it never fails on slow numbers).
#
#   bench/run.sh [--quick] [--repeat R] [--build DIR] [--out DIR] [--only REGEX]
#                [--no-build] [--no-cgal] [--no-qhull] [--no-check] [--check-max N]
#                [--setup]
#
# --setup: first apt-get install the peers and the checker's dependencies (root).
# --quick: a subset of small cases (1e4/1e5 points), checks only up to 2e4 points.
#
# Builds the project (Release) unless --no-build, generates the inputs with
# bench/gen_points (fixed seeds), and for every case measures
#   - the whole process `qtmesh mesh IN -o OUT.ele [--guarantee G]` (wall time, median of
#     R runs, peak RSS from /usr/bin/time),
#   - qtm_generate alone in memory (bench/bench_lib: median of R runs, getrusage peak),
#   - `qdelaunay Qt i` (Debian qhull-bin) on the same points (median of R runs),
#   - the CGAL peer bench/cgal_mesh2 (convex hull and the 2x root square), if built,
#   - meshcheck.py and `qtmesh check` on outputs with <= --check-max input points and
#     <= 1e7 triangles (QTM_BENCH_CHECK_MAX_TRI), each under a 10 GiB address-space
#     limit (QTM_BENCH_CHECK_VMEM_KIB). Every other program runs under a 14 GiB limit
#     (QTM_BENCH_VMEM_KIB) and a 900 s timeout (QTM_BENCH_TIMEOUT).
# Raw results go to OUT/raw/CASE/; bench/report.py turns them into the markdown tables
# printed on stdout (progress goes to stderr). A case whose option the CLI rejects is
# reported as "rejected" and skipped; crashes and failed checks are reported as such.
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$ROOT/build
OUT=
QUICK=0
REPEAT=3
DO_BUILD=1
DO_CGAL=1
DO_QHULL=1
DO_CHECK=1
CHECK_MAX=
CHECK_MAX_TRI=${QTM_BENCH_CHECK_MAX_TRI:-10000000}
CHECK_VMEM_KIB=${QTM_BENCH_CHECK_VMEM_KIB:-10485760}
RUN_VMEM_KIB=${QTM_BENCH_VMEM_KIB:-14680064}
ONLY=
SETUP=0
TIMEOUT=${QTM_BENCH_TIMEOUT:-900}
MESHCHECK=${MESHCHECK:-/work/shared/tools/meshcheck.py}

while [ $# -gt 0 ]; do
  case "$1" in
    --quick) QUICK=1 ;;
    --repeat) REPEAT=$2; shift ;;
    --build) BUILD=$2; shift ;;
    --out) OUT=$2; shift ;;
    --only) ONLY=$2; shift ;;
    --no-build) DO_BUILD=0 ;;
    --no-cgal) DO_CGAL=0 ;;
    --no-qhull) DO_QHULL=0 ;;
    --no-check) DO_CHECK=0 ;;
    --check-max) CHECK_MAX=$2; shift ;;
    --setup) SETUP=1 ;;
    -h|--help) sed -n '2,/^set -u/p' "$0" | grep '^#'; exit 0 ;;
    *) echo "run.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
case "$BUILD" in /*) ;; *) BUILD=$PWD/$BUILD ;; esac
[ -n "$OUT" ] || OUT=$BUILD/bench-out
case "$OUT" in /*) ;; *) OUT=$PWD/$OUT ;; esac
mkdir -p "$OUT/data" "$OUT/mesh" "$OUT/raw" "$OUT/bin"

log() { echo "[bench $(date +%H:%M:%S)] $*" >&2; }

if [ $SETUP = 1 ]; then
  log "installing qhull-bin libcgal-dev and meshcheck.py's python3 packages"
  apt-get install -y qhull-bin libcgal-dev python3-numpy python3-scipy python3-meshio \
    python3-matplotlib >"$OUT/setup.log" 2>&1 || log "apt-get failed (see $OUT/setup.log)"
fi

# ---- build ------------------------------------------------------------------------
if [ $DO_BUILD = 1 ]; then
  log "building in $BUILD"
  if ! { cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >"$OUT/build.log" 2>&1 &&
         cmake --build "$BUILD" -j2 >>"$OUT/build.log" 2>&1; }; then
    log "build failed (see $OUT/build.log); using whatever binaries exist"
  fi
fi
QTMESH=$BUILD/qtmesh
GEN=$BUILD/bench/gen_points
BLIB=$BUILD/bench/bench_lib
CGAL=$BUILD/bench/cgal_mesh2
# Fallbacks so the peers can be measured before the mesher builds.
if [ ! -x "$GEN" ]; then
  GEN=$OUT/bin/gen_points
  [ -x "$GEN" ] || cc -O2 -std=c11 -o "$GEN" "$ROOT/bench/gen_points.c" -lm || exit 1
fi
if [ $DO_CGAL = 1 ] && [ ! -x "$CGAL" ]; then
  CGAL=$OUT/bin/cgal_mesh2
  if [ ! -x "$CGAL" ] && [ -d /usr/include/CGAL ]; then
    log "compiling the CGAL peer outside CMake"
    g++ -O2 -DNDEBUG -std=c++17 -o "$CGAL" "$ROOT/bench/cgal_mesh2.cpp" -lgmp -lmpfr || true
  fi
  [ -x "$CGAL" ] || { log "no CGAL peer (install libcgal-dev)"; DO_CGAL=0; }
fi
[ -x "$QTMESH" ] || log "no $QTMESH: measuring peers only"
[ -x "$BLIB" ] || log "no $BLIB: no in-memory timings"
command -v qdelaunay >/dev/null || { log "no qdelaunay (apt-get install qhull-bin)"; DO_QHULL=0; }
HAVE_QCHECK=0
if [ -x "$QTMESH" ] && "$QTMESH" check --help >/dev/null 2>&1; then HAVE_QCHECK=1; fi

# ---- inputs -----------------------------------------------------------------------
# name|generator arguments (the output file is appended)
if [ $QUICK = 1 ]; then
  POINT_CASES="uniform_1e4|uniform 1e4 1
uniform_1e5|uniform 1e5 2
clusters_1e4|clusters 1e4 20 4
graded_a1e3|graded 1000 1e3
circle_1e3|circle 1e3
grid_100x100|grid 100 100"
  GUAR_CASES="uniform_1e4 aspect+coarsen
uniform_1e5 aspect+coarsen
graded_a1e3 aspect+coarsen
uniform_1e4 nonobtuse
uniform_1e4 nonobtuse+coarsen
circle_1e3 acute"
  POLY_CASES="holes_64|holes 64"
else
  POINT_CASES="uniform_1e3|uniform 1e3 5
uniform_1e4|uniform 1e4 1
uniform_1e5|uniform 1e5 2
uniform_1e6|uniform 1e6 3
clusters_1e5|clusters 1e5 20 4
graded_a1e1|graded 1000 10
graded_a1e2|graded 1000 100
graded_a1e3|graded 1000 1e3
graded_a1e4|graded 1000 1e4
graded_a1e5|graded 1000 1e5
graded_a1e6|graded 1000 1e6
circle_1e3|circle 1e3
circle_1e4|circle 1e4
grid_100x100|grid 100 100
grid_316x316|grid 316 316"
  # No 1e6-point runs of nonobtuse: at ~400 triangles per point (measured at 1e4)
  # they would need ~16 GB on a shared 24 GB machine. Acute only on 1e3 points: it
  # made 13 212 triangles per point on uniform_1e4 (132 M triangles, 4.4 GiB).
  GUAR_CASES="uniform_1e4 aspect+coarsen
uniform_1e5 aspect+coarsen
uniform_1e6 aspect+coarsen
clusters_1e5 aspect+coarsen
graded_a1e1 aspect+coarsen
graded_a1e2 aspect+coarsen
graded_a1e3 aspect+coarsen
graded_a1e4 aspect+coarsen
graded_a1e5 aspect+coarsen
graded_a1e6 aspect+coarsen
circle_1e4 aspect+coarsen
grid_316x316 aspect+coarsen
uniform_1e4 nonobtuse
uniform_1e4 nonobtuse+coarsen
uniform_1e5 nonobtuse+coarsen
uniform_1e5 nonobtuse
clusters_1e5 nonobtuse
graded_a1e3 nonobtuse
circle_1e4 nonobtuse
uniform_1e3 acute
circle_1e3 acute
graded_a1e3 acute"
  POLY_CASES="holes_64|holes 64
holes_1024|holes 1024"
fi
[ -n "$CHECK_MAX" ] || { [ $QUICK = 1 ] && CHECK_MAX=20000 || CHECK_MAX=100000; }
# PSLGs from the repository's test data (copied, so every input sits in OUT/data).
POLY_FILES="square_holes naca0012_box"

want() { [ -z "$ONLY" ] || [[ "$1" =~ $ONLY ]]; }

gen() { # name args... -> OUT/data/name.{node,poly}
  local name=$1 ext=node; shift
  [ "$1" = holes ] && ext=poly
  local f=$OUT/data/$name.$ext
  if [ ! -s "$f" ]; then
    # shellcheck disable=SC2086
    "$GEN" "$@" "$f.tmp" && mv "$f.tmp" "$f" || { log "generator failed for $name"; return 1; }
  fi
  echo "$f"
}

# lim KIB CMD...: runs CMD with its address space limited to KIB KiB, so a runaway
# mesher fails alone (the machine is shared) instead of waking the OOM killer.
lim() { ( ulimit -v "$1"; shift; exec "$@" ); }

median() { sort -g | awk '{a[NR]=$1} END {if (NR) print a[int((NR+1)/2)]}'; }
now_ns() { date +%s%N; }

# run_timed DIR TAG CMD... : runs CMD once under /usr/bin/time, appends the wall time
# (s) to DIR/TAG_times, user+system CPU time (s, 10 ms resolution) to DIR/TAG_cpu and
# peak RSS (KiB) to DIR/TAG_rss, writes rc to DIR/TAG_rc.
run_timed() {
  local dir=$1 tag=$2; shift 2
  local t0 t1 rc
  t0=$(now_ns)
  lim "$RUN_VMEM_KIB" /usr/bin/time -f "%M %U %S" -o "$dir/${tag}_time.tmp" timeout "$TIMEOUT" "$@" \
    >"$dir/${tag}_stdout" 2>"$dir/${tag}_stderr"
  rc=$?
  t1=$(now_ns)
  echo "$rc" >"$dir/${tag}_rc"
  if [ $rc = 0 ]; then
    awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.6f\n", (b - a) / 1e9}' >>"$dir/${tag}_times"
    tail -n 1 "$dir/${tag}_time.tmp" | awk '{print $1}' >>"$dir/${tag}_rss"
    tail -n 1 "$dir/${tag}_time.tmp" | awk '{printf "%.2f\n", $2 + $3}' >>"$dir/${tag}_cpu"
  fi
  rm -f "$dir/${tag}_time.tmp"
  return $rc
}

npoints() { awk '!/^[ \t]*(#|$)/ {print $1; exit}' "$1"; }

# ---- one case ---------------------------------------------------------------------
# run_case NAME INPUT VARIANT KIND(node|poly); VARIANT = GUARANTEE[+coarsen]
run_case() {
  local name=$1 in=$2 guar=$3 kind=$4
  local row=$name
  [ "$guar" = aspect ] || row=${name}__${guar//+/_}
  want "$row" || return 0
  local dir=$OUT/raw/$row
  rm -rf "$dir"; mkdir -p "$dir"
  local n; n=$(npoints "$in")
  printf 'name=%s\ninput=%s\nguarantee=%s\nkind=%s\nn=%s\nrepeat=%s\n' \
    "$name" "$in" "$guar" "$kind" "$n" "$REPEAT" >"$dir/meta"
  local gopt=() lopt=(--guarantee "${guar%%+*}")
  [ "${guar%%+*}" = aspect ] || gopt=(--guarantee "${guar%%+*}")
  case "$guar" in *+coarsen) gopt+=(--coarsen); lopt+=(--coarsen) ;; esac
  local mesh=$OUT/mesh/$row.ele

  # whole process
  if [ -x "$QTMESH" ]; then
    log "$row: qtmesh mesh ($n points, ${REPEAT}x)"
    local r ok=1
    for ((r = 0; r < REPEAT; r++)); do
      if ! run_timed "$dir" cli "$QTMESH" mesh "$in" -o "$mesh" "${gopt[@]}"; then
        ok=0; log "$row: qtmesh exited with $(cat "$dir/cli_rc"): $(head -c 300 "$dir/cli_stderr")"
        break
      fi
    done
    if [ $ok = 1 ]; then
      npoints "$mesh" >"$dir/cli_triangles"
    fi
  fi

  # in memory
  if [ -x "$BLIB" ]; then
    log "$row: bench_lib"
    lim "$RUN_VMEM_KIB" timeout "$TIMEOUT" "$BLIB" "$in" --repeat "$REPEAT" --json "${lopt[@]}" \
      >"$dir/lib.json" 2>"$dir/lib_stderr"
    echo $? >"$dir/lib_rc"
  fi

  # peers (once per input, on the aspect row)
  if [ "$guar" = aspect ]; then
    if [ $DO_QHULL = 1 ] && [ "$kind" = node ]; then
      log "$row: qdelaunay Qt i"
      local qh=$OUT/data/$name.qhull
      [ -s "$qh" ] || "$GEN" toqhull "$in" "$qh"
      for ((r = 0; r < REPEAT; r++)); do
        run_timed "$dir" qd sh -c 'qdelaunay Qt i < "$1" > "$2"' sh "$qh" "$OUT/mesh/$row.qdelaunay" ||
          { log "$row: qdelaunay failed"; break; }
      done
      head -n 1 "$OUT/mesh/$row.qdelaunay" >"$dir/qd_facets" 2>/dev/null
      rm -f "$OUT/mesh/$row.qdelaunay"
    fi
    if [ $DO_CGAL = 1 ]; then
      if [ "$kind" = poly ]; then
        log "$row: cgal_mesh2 (PSLG)"
        lim "$RUN_VMEM_KIB" timeout "$TIMEOUT" "$CGAL" "$in" --json -o "$OUT/mesh/$row.cgal.ele" \
          >"$dir/cgal_pslg.json" 2>"$dir/cgal_stderr"
      else
        log "$row: cgal_mesh2 (root square)"
        lim "$RUN_VMEM_KIB" timeout "$TIMEOUT" "$CGAL" "$in" --square 2 --json >"$dir/cgal_square.json" 2>"$dir/cgal_stderr"
        case "$name" in
          graded_a1e[4-9]) echo "skipped: a hull of width 1 and height 500*alpha needs ~500*alpha triangles" \
                             >"$dir/cgal_hull.skip" ;;
          *) log "$row: cgal_mesh2 (convex hull)"
             lim "$RUN_VMEM_KIB" timeout "$TIMEOUT" "$CGAL" "$in" --json >"$dir/cgal_hull.json" 2>>"$dir/cgal_stderr" ;;
        esac
      fi
    fi
  fi

  # checks: meshcheck.py needs ~600 bytes per triangle (it was OOM-killed at 24 GB on
  # 41 M triangles), so it runs only up to CHECK_MAX_TRI triangles; both checkers run
  # under an address-space limit, so they fail alone instead of starving the machine.
  local ntri=0
  [ -s "$dir/cli_triangles" ] && ntri=$(cat "$dir/cli_triangles")
  if [ $DO_CHECK = 1 ] && [ "$ntri" -gt 0 ] && [ "$n" -le "$CHECK_MAX" ]; then
    if [ "$ntri" -gt "$CHECK_MAX_TRI" ]; then
      echo "skipped: $ntri triangles > $CHECK_MAX_TRI" >"$dir/check.skip"
      log "$row: meshcheck.py skipped ($ntri triangles)"
    elif [ -f "$MESHCHECK" ]; then
      log "$row: meshcheck.py"
      lim "$CHECK_VMEM_KIB" timeout "$TIMEOUT" /usr/bin/python3 "$MESHCHECK" "$mesh" --input "$in" --json \
        >"$dir/meshcheck.json" 2>"$dir/meshcheck_stderr"
      echo $? >"$dir/meshcheck_rc"
    fi
    if [ $HAVE_QCHECK = 1 ]; then
      log "$row: qtmesh check"
      lim "$CHECK_VMEM_KIB" timeout "$TIMEOUT" "$QTMESH" check "$mesh" --input "$in" --json \
        >"$dir/qcheck.json" 2>"$dir/qcheck_stderr"
      echo $? >"$dir/qcheck_rc"
    fi
  fi
  # large outputs are not kept
  if [ "$n" -gt "$CHECK_MAX" ]; then rm -f "$OUT/mesh/$row.ele" "$OUT/mesh/$row.node"; fi
}

# ---- main -------------------------------------------------------------------------
{
  echo "date=$(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "host=$(uname -srm)"
  echo "cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -n 1)"
  echo "cores=$(nproc)"
  echo "commit=$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null)"
  echo "quick=$QUICK"
  echo "repeat=$REPEAT"
  echo "load_start=$(cut -d' ' -f1-3 /proc/loadavg)"
} >"$OUT/env"
[ -z "$ONLY" ] && rm -rf "$OUT/raw" && mkdir -p "$OUT/raw"

while IFS='|' read -r name args; do
  [ -n "$name" ] || continue
  want "$name" || continue
  # shellcheck disable=SC2086
  f=$(gen "$name" $args) || continue
  run_case "$name" "$f" aspect node
done <<<"$POINT_CASES"

while read -r name guar; do
  [ -n "$name" ] || continue
  want "${name}__${guar//+/_}" || continue
  f=$OUT/data/$name.node
  [ -s "$f" ] || continue
  run_case "$name" "$f" "$guar" node
done <<<"$GUAR_CASES"

while IFS='|' read -r name args; do
  [ -n "$name" ] || continue
  want "$name" || continue
  # shellcheck disable=SC2086
  f=$(gen "$name" $args) || continue
  run_case "$name" "$f" aspect poly
done <<<"$POLY_CASES"
for name in $POLY_FILES; do
  want "$name" || continue
  src=$ROOT/tests/data/$name.poly
  [ -s "$src" ] || continue
  cp "$src" "$OUT/data/$name.poly"
  run_case "$name" "$OUT/data/$name.poly" aspect poly
done

echo "load_end=$(cut -d' ' -f1-3 /proc/loadavg)" >>"$OUT/env"
log "done; raw results in $OUT/raw"
python3 "$ROOT/bench/report.py" "$OUT"
