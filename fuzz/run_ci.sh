#!/usr/bin/env bash
# Bounded-time fuzzing for CI: builds every fuzz target with libFuzzer + ASan + UBSan
# (fuzz/build.sh) and runs each for QTM_FUZZ_SECONDS (default 20) from a copy of its
# committed corpus. Without clang or its libFuzzer runtime it says so and exits 0;
# a crash, leak, sanitizer report or hang (an input over 60 s) fails it, and the input
# is kept in build-fuzz/crashes/ (add it to the target's corpus once fixed).
# A generated mesh that fails the checker (the targets print "qtm-fuzz: mesh check
# failed") is reported and kept but fails the run only with QTM_FUZZ_CHECK_FATAL=1:
# the mesher and checker still disagree on known inputs (fuzz/known/README.md,
# issue 11 items 1-3); memory errors, leaks, UB and hangs always fail.
set -uo pipefail
cd "$(dirname "$0")/.."
secs=${QTM_FUZZ_SECONDS:-20}
cc=${CLANG:-clang}
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
printf '#include <stdint.h>\n#include <stddef.h>\nint LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }\n' >"$probe/p.c"
have_fuzzer() {
  command -v "$cc" >/dev/null 2>&1 &&
    "$cc" -fsanitize=fuzzer,address,undefined "$probe/p.c" -o "$probe/p" >/dev/null 2>&1
}
# in CI on Debian as root, install clang and its runtimes (libFuzzer is in
# libclang-rt-14-dev) rather than skip; a failed install only means a skip
if ! have_fuzzer && [ "${CI:-}" = true ] && [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null &&
   [ -z "${CLANG:-}" ]; then
  echo "fuzz: installing clang and libclang-rt-14-dev" >&2
  apt-get update -q >/dev/null 2>&1 || true
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends clang libclang-rt-14-dev \
    >/dev/null 2>&1 || true
fi
if ! have_fuzzer; then
  echo "fuzz: skipped (no clang with libFuzzer: apt-get install clang)"
  exit 0
fi
bash fuzz/build.sh "$cc" >/dev/null || { echo "fuzz: building the targets failed"; exit 1; }
mkdir -p build-fuzz/crashes
# the readers write their inputs to files: a memory file system when there is one
[ -d /dev/shm ] && [ -w /dev/shm ] && export TMPDIR=/dev/shm
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fail=0 n=0 found=0
for bin in build-fuzz/fuzz_*; do
  [ -x "$bin" ] || continue
  name=${bin#build-fuzz/fuzz_}
  [ -d "fuzz/corpus_$name" ] || continue
  work="$probe/$name"
  mkdir -p "$work"
  cp "fuzz/corpus_$name"/* "$work"/
  dict=()
  case $name in
    read_msh) dict=(-dict=fuzz/msh.dict) ;;
    read_node | read_poly | read_ele) dict=(-dict=fuzz/triangle.dict) ;;
  esac
  start=$(date +%s)
  "$bin" -max_total_time="$secs" -timeout=60 -rss_limit_mb=4096 -max_len=4096 -print_final_stats=1 "${dict[@]}" \
    -artifact_prefix=build-fuzz/crashes/"$name"- "$work" >"$probe/$name.log" 2>&1
  rc=$?
  n=$((n + 1))
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$probe/$name.log" | grep -o '[0-9]*$')
  if [ $rc -ne 0 ] && [ "${QTM_FUZZ_CHECK_FATAL:-0}" != 1 ] &&
     grep -q 'qtm-fuzz: mesh check failed' "$probe/$name.log" &&
     ! grep -qE 'ERROR: [A-Za-z]*Sanitizer|runtime error|ERROR: libFuzzer: (timeout|out-of-memory)' "$probe/$name.log"; then
    found=$((found + 1))
    echo "fuzz: $name: a mesh failed the check (not fatal, see fuzz/known/README.md), input kept:"
    grep -E 'qtm-fuzz|invalid:|Test unit written' "$probe/$name.log" | head -5
  elif [ $rc -ne 0 ]; then
    fail=$((fail + 1))
    echo "fuzz: FAIL $name (exit $rc), input kept in build-fuzz/crashes/:"
    grep -E 'ERROR|SUMMARY|runtime error|Test unit written|abort|broken|invalid|not clean' "$probe/$name.log" | head -20
  else
    echo "fuzz: $name: ${runs:-?} inputs in $(( $(date +%s) - start )) s, no crash"
  fi
done
[ $found -eq 0 ] || echo "fuzz: $found targets found meshes that fail the check"
echo "fuzz: $((n - fail)) passed, $fail failed"
[ $fail -eq 0 ]
