#!/usr/bin/env bash
# Builds qtmesh and runs the whole test suite. With --sanitize, builds and runs it under
# AddressSanitizer + UBSan (in build-asan/).
set -euo pipefail
cd "$(dirname "$0")"
scripts/setup-debian.sh
dir=build; flags=(-DCMAKE_BUILD_TYPE=Release -DQTM_BUILD_BENCH=OFF)
if [ "${1:-}" = "--sanitize" ]; then
  dir=build-asan; flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DQTM_SANITIZE=ON -DQTM_BUILD_BENCH=OFF)
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fi
cmake -S . -B "$dir" "${flags[@]}" >/dev/null
cmake --build "$dir" -j"$(nproc)" >/dev/null
cd "$dir" && ctest --output-on-failure -j"$(nproc)"
