#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (Debian: clang-14, libclang-rt-14-dev).
# Usage: fuzz/build.sh && build-fuzz/fuzz_generate -max_total_time=60 fuzz/corpus_generate
#        (and build-fuzz/fuzz_vtu -max_len=8192 -max_total_time=60 fuzz/corpus_vtu)
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p build-fuzz
clang -g -O1 -fsanitize=fuzzer,address,undefined -std=c11 -D_POSIX_C_SOURCE=200809L \
  -Iinclude -Isrc fuzz/fuzz_generate.c $(find src -name '*.c' | sort) -lm -o build-fuzz/fuzz_generate
clang -g -O1 -fsanitize=fuzzer,address,undefined -std=c11 -D_POSIX_C_SOURCE=200809L \
  -Iinclude -Isrc fuzz/fuzz_vtu.c $(find src -name '*.c' | sort) -lm -o build-fuzz/fuzz_vtu
echo "built build-fuzz/fuzz_generate build-fuzz/fuzz_vtu"
