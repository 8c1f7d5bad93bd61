#!/usr/bin/env bash
# Speed of the guarantee modes (issue 4): nonobtuse (Theorem 2) and acute (Theorem 4) on
# uniform points of growing size, with time per output triangle and its ratio between
# sizes, and qdelaunay (Debian qhull-bin) on the same points as the same-run peer.
# A benchmark, not a test: it never fails on slow numbers.
#
#   bench/guarantee_speed.sh [--build DIR] [--out DIR] [--repeat R] [--no-build]
#       [--nonobtuse "1e4 1e5 1e6"] [--acute "1e4 1e5 1e6"] [--mem-gib G] [--no-qhull]
#       [--no-probe]
#
# For every (mode, N): bench/bench_lib on uniform_N (bench/gen_points, fixed seeds: those
# of bench/run.sh, 3e3 uses seed 6) times qtm_generate alone in memory and reports
# triangles, generate CPU time (median of R; R = 1 above 2e7 predicted triangles) and its
# user and system parts, peak RSS (getrusage) and bytes of peak RSS per triangle. The
# system part is mostly the kernel handing out fresh pages; bench/touch_probe (run at
# the end, unless --no-probe, on as many GiB as the largest peak) shows what that costs
# per GiB on this machine. Before each case the script
# predicts its peak from the previous size of the same mode (bytes per point, times 1.1)
# and skips it when that exceeds --mem-gib (default 14) or the MemAvailable of
# /proc/meminfo; each run is also limited to --mem-gib of address space (ulimit -v).
# qdelaunay (`qdelaunay Qt i`, CPU = user + sys and max RSS from /usr/bin/time) runs on
# every distinct N. Raw JSON and time outputs go to OUT (default BUILD/guarantee-speed),
# the markdown table to stdout (CPU times under 0.2 s get no per-triangle figure),
# progress to stderr. Needs: cmake, a C compiler, python3;
# qhull-bin for the peer (apt-get install qhull-bin).
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$ROOT/build
OUT=
REPEAT=3
DO_BUILD=1
DO_QHULL=1
NONOBTUSE="1e4 1e5 1e6"
ACUTE="1e4 1e5 1e6"
MEM_GIB=14
DO_PROBE=1
while [ $# -gt 0 ]; do
  case "$1" in
    --build) BUILD=$2; shift ;;
    --out) OUT=$2; shift ;;
    --repeat) REPEAT=$2; shift ;;
    --no-build) DO_BUILD=0 ;;
    --no-qhull) DO_QHULL=0 ;;
    --no-probe) DO_PROBE=0 ;;
    --nonobtuse) NONOBTUSE=$2; shift ;;
    --acute) ACUTE=$2; shift ;;
    --mem-gib) MEM_GIB=$2; shift ;;
    -h|--help) sed -n '2,/^set -u/p' "$0" | grep '^#'; exit 0 ;;
    *) echo "guarantee_speed.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
case "$BUILD" in /*) ;; *) BUILD=$PWD/$BUILD ;; esac
[ -n "$OUT" ] || OUT=$BUILD/guarantee-speed
mkdir -p "$OUT/data" "$OUT/raw"
log() { echo "[guarantee_speed $(date +%H:%M:%S)] $*" >&2; }

if [ $DO_BUILD = 1 ]; then
  log "building in $BUILD"
  { cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DQTM_BUILD_BENCH=ON &&
    cmake --build "$BUILD" -j2 --target qtm_bench_lib qtm_gen_points qtm_touch_probe; } >"$OUT/build.log" 2>&1 ||
    { log "build failed (see $OUT/build.log)"; exit 1; }
fi
BLIB=$BUILD/bench/bench_lib
GEN=$BUILD/bench/gen_points
[ -x "$BLIB" ] && [ -x "$GEN" ] || { log "no $BLIB or $GEN (configure with -DQTM_BUILD_BENCH=ON)"; exit 1; }
command -v qdelaunay >/dev/null || { [ $DO_QHULL = 1 ] && log "no qdelaunay (apt-get install qhull-bin): no peer"; DO_QHULL=0; }

seed_of() { case "$1" in 1e3) echo 5 ;; 1e4) echo 1 ;; 1e5) echo 2 ;; 1e6) echo 3 ;; 3e3) echo 6 ;; *) echo 7 ;; esac; }
num_of() { python3 -c "print(int(float('$1')))"; }
input_of() { # N -> path of uniform_N.node (generated once)
  local f=$OUT/data/uniform_$1.node
  [ -s "$f" ] || "$GEN" uniform "$1" "$(seed_of "$1")" "$f" >/dev/null || { log "gen_points failed for $1"; return 1; }
  echo "$f"
}
avail_kib() { awk '/^MemAvailable:/ {print $2}' /proc/meminfo; }
LIMIT_KIB=$((MEM_GIB * 1024 * 1024))

RESULTS=$OUT/results.tsv # mode N triangles cpu_s rss_kib status [user_s sys_s]
: >"$RESULTS"
for mode in nonobtuse acute; do
  sizes=$NONOBTUSE; [ $mode = acute ] && sizes=$ACUTE
  prev_n=0 prev_rss=0 prev_tri=0
  for N in $sizes; do
    n=$(num_of "$N")
    in=$(input_of "$N") || continue
    pred_kib=0 pred_tri=0
    if [ "$prev_n" -gt 0 ]; then
      pred_kib=$((prev_rss * n / prev_n * 11 / 10))
      pred_tri=$((prev_tri * n / prev_n))
    fi
    av=$(avail_kib)
    if [ "$pred_kib" -gt "$LIMIT_KIB" ] || [ "$pred_kib" -gt "$av" ]; then
      log "$mode $N: skipped, predicted peak $((pred_kib / 1024)) MiB > limit $((LIMIT_KIB / 1024)) MiB or available $((av / 1024)) MiB"
      printf '%s\t%s\t-\t-\t%s\tskipped: predicted %d MiB\n' $mode "$N" "$pred_kib" $((pred_kib / 1024)) >>"$RESULTS"
      continue
    fi
    r=$REPEAT; [ "$pred_tri" -gt 20000000 ] && r=1
    log "$mode $N: bench_lib --repeat $r (available $((av / 1024)) MiB, predicted peak $((pred_kib / 1024)) MiB)"
    raw=$OUT/raw/${mode}_$N.json
    if (ulimit -v "$LIMIT_KIB"; "$BLIB" "$in" --guarantee $mode --repeat $r --json) >"$raw" 2>"$OUT/raw/${mode}_$N.err"; then
      read -r tri cpu rss usr sys < <(python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d['triangles'], d['gen_cpu_s_median'], d['maxrss_kib'], d['gen_user_s_median'], d['gen_sys_s_median'])" "$raw")
      printf '%s\t%s\t%s\t%s\t%s\tok\t%s\t%s\n' $mode "$N" "$tri" "$cpu" "$rss" "$usr" "$sys" >>"$RESULTS"
      prev_n=$n prev_rss=$rss prev_tri=$tri
    else
      log "$mode $N: failed (see $OUT/raw/${mode}_$N.err)"
      printf '%s\t%s\t-\t-\t-\tfailed: %s\n' $mode "$N" "$(tail -n 1 "$OUT/raw/${mode}_$N.err" | tr '\t' ' ')" >>"$RESULTS"
    fi
  done
done

if [ $DO_QHULL = 1 ]; then
  for N in $(printf '%s\n' $NONOBTUSE $ACUTE | sort -u -g); do
    in=$(input_of "$N") || continue
    qh=$OUT/data/uniform_$N.qhull
    [ -s "$qh" ] || "$GEN" toqhull "$in" "$qh" >/dev/null
    log "qdelaunay $N"
    best=
    for ((k = 0; k < REPEAT; k++)); do
      /usr/bin/time -f '%U %S %M' -o "$OUT/raw/qdelaunay_$N.time" qdelaunay Qt i <"$qh" >"$OUT/raw/qdelaunay_$N.out" ||
        { log "qdelaunay $N failed"; break; }
      head -n 1 "$OUT/raw/qdelaunay_$N.out" >"$OUT/raw/qdelaunay_$N.facets"
      rm -f "$OUT/raw/qdelaunay_$N.out"
      best="$best $(awk '{printf "%.3f:%d", $1 + $2, $3}' "$OUT/raw/qdelaunay_$N.time")"
    done
    [ -n "$best" ] || continue
    # median CPU of the repeats, with its RSS
    med=$(printf '%s\n' $best | sort -t: -k1,1 -g | awk '{a[NR] = $0} END {print a[int((NR + 1) / 2)]}')
    printf '%s\t%s\t%s\t%s\t%s\tok\n' qdelaunay "$N" "$(cat "$OUT/raw/qdelaunay_$N.facets")" "${med%%:*}" "${med##*:}" >>"$RESULTS"
  done
fi

PROBE=$OUT/raw/touch_probe.json
rm -f "$PROBE"
if [ $DO_PROBE = 1 ] && [ -x "$BUILD/bench/touch_probe" ]; then
  gib=$(awk -F'\t' '$6 == "ok" && $1 != "qdelaunay" {k = $5 / 1048576; if (k > m) m = k} END {g = int(m + 0.999); print g < 1 ? 1 : g}' "$RESULTS")
  av=$(( $(avail_kib) / 1048576 ))
  [ "$gib" -ge "$av" ] && gib=$((av - 1))
  log "touch_probe $gib GiB"
  "$BUILD/bench/touch_probe" "$gib" >"$PROBE" 2>"$OUT/raw/touch_probe.err" || log "touch_probe failed"
fi

python3 - "$RESULTS" "$PROBE" <<'EOF'
import json, os, sys
rows = [l.rstrip('\n').split('\t') for l in open(sys.argv[1]) if l.strip()]
print('| mode | points | triangles | tri/point | generate CPU s | ns/triangle (CPU) | ratio to smallest | user ns/tri | ratio | system ns/tri | peak RSS MiB | bytes/triangle (peak RSS) |')
print('|---|---|---|---|---|---|---|---|---|---|---|---|')
first, spread, ufirst, uspread = {}, {}, {}, {}
for row in rows:
    mode, N, tri, cpu, rss, status = row[:6]
    usr, sysc = (row[6], row[7]) if len(row) >= 8 else ('', '')
    n = int(float(N))
    if status != 'ok':
        print(f'| {mode} | {n:,} | {status} | | | | | | | | | |'.replace(',', ' '))
        continue
    tri, cpu, rss = int(tri), float(cpu), int(rss)
    if not (tri > 0 and cpu >= 0.2):  # within 5% of the clock's resolution (0.01 s)
        print(f'| {mode} | {n:,} | {tri:,} | {tri / n:.1f} | {cpu:.3f} | - | - | - | - | - | {rss / 1024:.1f} | {rss * 1024 / max(tri, 1):.1f} |'.replace(',', ' '))
        continue
    ns = 1e9 * cpu / tri
    first.setdefault(mode, ns)
    spread.setdefault(mode, []).append(ns)
    ucol = scol = uratio = '-'
    if usr:
        uns = 1e9 * float(usr) / tri
        ufirst.setdefault(mode, uns)
        uspread.setdefault(mode, []).append(uns)
        ucol, uratio, scol = f'{uns:.1f}', f'{uns / ufirst[mode]:.2f}', f'{1e9 * float(sysc) / tri:.1f}'
    print(f'| {mode} | {n:,} | {tri:,} | {tri / n:.1f} | {cpu:.3f} | {ns:.1f} | {ns / first[mode]:.2f} | {ucol} | {uratio} | {scol} | {rss / 1024:.1f} | {rss * 1024 / tri:.1f} |'.replace(',', ' '))
print()
for mode, v in spread.items():
    line = f'{mode}: time per triangle max/min over {len(v)} sizes = {max(v) / min(v):.2f} (CPU)'
    if mode in uspread:
        u = uspread[mode]
        line += f', {max(u) / min(u):.2f} (user CPU only)'
    print(line)
if len(sys.argv) > 2 and os.path.exists(sys.argv[2]) and os.path.getsize(sys.argv[2]):
    b = json.load(open(sys.argv[2]))['blocks']
    if b:
        print()
        print('touch_probe (fresh memory, 1 GiB blocks written one after the other): system CPU s per GiB: ' +
              ', '.join(f"{x['gib']}: {x['sys_s']:.2f}" for x in b))
EOF
