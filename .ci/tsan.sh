#!/usr/bin/env bash
# ThreadSanitizer run: tests/test_threads.c (three threads meshing different inputs at
# once, one context each) built with -fsanitize=thread (CMake option QTM_TSAN) in
# build-tsan/. Any report fails the run (TSan exits 66), as does the test itself.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DQTM_TSAN=ON -DQTM_BUILD_BENCH=OFF >/dev/null
cmake --build build-tsan -j"$(nproc)" --target test_threads >/dev/null
export TSAN_OPTIONS="halt_on_error=1 exitcode=66 second_deadlock_stack=1"
start=$(date +%s)
build-tsan/tests/test_threads tests/data
echo "tsan: test_threads passed with no ThreadSanitizer report ($(( $(date +%s) - start )) s)"
