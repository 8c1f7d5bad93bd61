#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (Debian: clang-14, libclang-rt-14-dev) and
# ASan + UBSan into build-fuzz/: the library once (with fuzzer coverage), then each
# target fuzz/fuzz_*.c linked against it.
# Usage: fuzz/build.sh [CLANG] && build-fuzz/fuzz_read_msh -max_total_time=60 fuzz/corpus_read_msh
set -euo pipefail
cd "$(dirname "$0")/.."
cc=${1:-${CLANG:-clang}}
out=build-fuzz
mkdir -p "$out/obj"
flags=(-g -O1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all
  -std=c11 -D_POSIX_C_SOURCE=200809L -Iinclude -Isrc)
objs=()
for src in $(find src -name '*.c' | sort); do
  obj="$out/obj/$(echo "${src%.c}" | tr / _).o"
  if [ ! -f "$obj" ] || [ "$src" -nt "$obj" ] || [ -n "$(find src/*.h src/*/*.h include -newer "$obj" 2>/dev/null | head -1)" ]; then
    "$cc" "${flags[@]}" -fsanitize=fuzzer-no-link -c "$src" -o "$obj" &
    # at most two compilers at once (the machine is shared)
    while [ "$(jobs -rp | wc -l)" -ge 2 ]; do wait -n; done
  fi
  objs+=("$obj")
done
wait
for t in generate generate_pslg read_node read_poly read_ele read_msh vtu; do
  [ -f "fuzz/fuzz_$t.c" ] || continue
  extra=()
  [ "$t" = generate ] || [ "$t" = vtu ] || extra=(fuzz/fuzz_util.c fuzz/fuzz_read_common.c)
  "$cc" "${flags[@]}" -fsanitize=fuzzer "fuzz/fuzz_$t.c" "${extra[@]}" "${objs[@]}" -lqhull_r -lm -o "$out/fuzz_$t"
  echo "built $out/fuzz_$t"
done
