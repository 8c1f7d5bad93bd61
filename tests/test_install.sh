#!/usr/bin/env bash
# The packaging as a user meets it: installs the build into a temporary prefix, builds a
# small program that meshes 4 points against the *installed* tree with pkg-config
# (shared, and --static from a prefix holding only the archive) and with
# find_package(qtmesh), builds a parent project that uses add_subdirectory(qtmesh), and
# renders the man page. Every program must print the CLI's triangle count for the same
# points, a qtm_version() equal to QTM_VERSION_STRING, and the public checker's verdict
# on its mesh (valid, every input point a vertex), as `qtmesh check` gives it.
# Usage: test_install.sh CMAKE BUILD_DIR SOURCE_DIR CC   (QTM_TEST_FLAGS: extra C flags,
# e.g. the sanitizers a sanitized library needs in its users too)
set -euo pipefail
cmake=$1 build=$2 src=$3 cc=$4
flags=${QTM_TEST_FLAGS:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v pkg-config >/dev/null || fail "pkg-config is missing (scripts/setup-debian.sh installs it)"

prefix=$tmp/prefix
"$cmake" --install "$build" --prefix "$prefix" >"$tmp/install.log"
pc=$(find "$prefix" -name qtmesh.pc)
[ -n "$pc" ] || fail "no qtmesh.pc installed"
for f in bin/qtmesh include/qtmesh.h include/qtmesh_io.h include/qtmesh_check.h share/man/man1/qtmesh.1; do
  [ -f "$prefix/$f" ] || fail "$f not installed"
done
libdir=$(dirname "$(dirname "$pc")")
[ -f "$libdir/libqtmesh.a" ] || fail "libqtmesh.a not installed in $libdir"
ls "$libdir"/libqtmesh.so.* >/dev/null 2>&1 || fail "libqtmesh.so.N not installed in $libdir"
[ -f "$libdir/cmake/qtmesh/qtmeshConfig.cmake" ] || fail "no CMake package in $libdir/cmake/qtmesh"
[ -f "$libdir/cmake/qtmesh/qtmeshConfigVersion.cmake" ] || fail "no CMake version file"

# The expected answers: the installed CLI's version and its mesh of the same 4 points.
version=$("$prefix/bin/qtmesh" --version)
[[ "$version" =~ ^qtmesh\ ([0-9]+\.[0-9]+\.[0-9]+)$ ]] || fail "qtmesh --version printed '$version'"
version=${BASH_REMATCH[1]}
printf '4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n' >"$tmp/square.node"
"$prefix/bin/qtmesh" mesh "$tmp/square.node" -o "$tmp/out.ele" --quiet
ntri=$(awk 'NR == 1 { print $1 }' "$tmp/out.ele")
[ "$ntri" -gt 0 ] || fail "the CLI made $ntri triangles of the square"
"$prefix/bin/qtmesh" check "$tmp/out.ele" --input "$tmp/square.node" --require polygon >/dev/null ||
  fail "qtmesh check: the CLI's mesh of the square is not valid"

mkdir "$tmp/app"
cat >"$tmp/app/main.c" <<'EOF'
/* Meshes the unit square's corners and checks the mesh through the public API only
 * (the three headers). */
#include <qtmesh.h>
#include <qtmesh_check.h>
#include <qtmesh_io.h>
#include <stdio.h>
#include <string.h>

int main(void)
{
    const double xy[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    char numeric[64];
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_mesh *m = NULL;
    qtm_options opt;
    if (!ctx || qtm_input_new(ctx, 2, &in) != QTM_OK ||
        qtm_input_add_points(ctx, in, 4, xy) != QTM_OK)
        return 1;
    qtm_options_init(&opt);
    if (!qtm_path_has_extension("out.MSH", ".msh"))
        return 1;
    if (qtm_generate(ctx, in, &opt, &m) != QTM_OK) {
        fprintf(stderr, "generate: %s\n", qtm_context_message(ctx));
        return 1;
    }
    snprintf(numeric, sizeof numeric, "%d.%d.%d", QTM_VERSION_MAJOR, QTM_VERSION_MINOR,
             QTM_VERSION_PATCH);
    printf("triangles %zu\n", qtm_mesh_num_elements(m));
    printf("version %s header %s numeric %s\n", qtm_version(), QTM_VERSION_STRING, numeric);
    qtm_check_report rep;
    qtm_check_report_init(&rep);
    if (qtm_check_mesh(ctx, m, in, &rep) != QTM_OK) {
        fprintf(stderr, "check: %s\n", qtm_context_message(ctx));
        return 1;
    }
    printf("check valid %d input %zu missing %zu polygon %d\n", rep.valid, rep.num_input,
           rep.num_missing_input, qtm_check_meets(&rep, QTM_REQUIRE_POLYGON));
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
    return 0;
}
EOF
# run NAME PROGRAM: the program must agree with the CLI on the count, the version and
# the check.
run() {
  local out
  out=$("$2") || fail "$1: the program failed"
  [ "$(sed -n 1p <<<"$out")" = "triangles $ntri" ] || fail "$1: printed '$out', want $ntri triangles"
  [ "$(sed -n 2p <<<"$out")" = "version $version header $version numeric $version" ] ||
    fail "$1: printed '$(sed -n 2p <<<"$out")', want version $version everywhere"
  [ "$(sed -n 3p <<<"$out")" = "check valid 1 input 4 missing 0 polygon 1" ] ||
    fail "$1: the checker printed '$(sed -n 3p <<<"$out")', want a valid mesh with its 4 input points"
  echo "ok: $1"
}
# needs NAME PROGRAM LIB: whether the program loads LIB (a shared library) at run time.
needs() { readelf -d "$2" | grep -q "NEEDED.*\[$3"; }

# pkg-config, shared library.
export PKG_CONFIG_PATH=$(dirname "$pc")
[ "$(pkg-config --modversion qtmesh)" = "$version" ] || fail "pkg-config --modversion: $(pkg-config --modversion qtmesh)"
[ "$(pkg-config --variable=prefix qtmesh)" = "$prefix" ] || fail "qtmesh.pc: prefix is not $prefix"
static_libs=$(pkg-config --static --libs qtmesh)
[[ " $static_libs " == *" -lm "* ]] || fail "pkg-config --static --libs lacks -lm: $static_libs"
[[ " $(pkg-config --libs qtmesh) " != *" -lm "* ]] || fail "pkg-config --libs has -lm (only static use needs it)"
# shellcheck disable=SC2046,SC2086
"$cc" $flags -std=c11 -Wall -Werror -o "$tmp/app/pc_shared" "$tmp/app/main.c" \
  $(pkg-config --cflags --libs qtmesh) -Wl,-rpath,"$(pkg-config --variable=libdir qtmesh)"
needs pc_shared "$tmp/app/pc_shared" libqtmesh.so || fail "pc_shared does not load libqtmesh.so"
run "pkg-config shared" "$tmp/app/pc_shared"

# pkg-config --static: a second install (its qtmesh.pc names its own prefix) with the
# shared library removed, so -lqtmesh can only be the archive and -lm must come along.
sprefix=$tmp/static-prefix
"$cmake" --install "$build" --prefix "$sprefix" >/dev/null
spc=$(find "$sprefix" -name qtmesh.pc)
rm -f "$(dirname "$(dirname "$spc")")"/libqtmesh.so*
export PKG_CONFIG_PATH=$(dirname "$spc")
[ "$(pkg-config --variable=prefix qtmesh)" = "$sprefix" ] || fail "second install: qtmesh.pc prefix is not $sprefix"
# shellcheck disable=SC2046,SC2086
"$cc" $flags -std=c11 -Wall -Werror -o "$tmp/app/pc_static" "$tmp/app/main.c" \
  $(pkg-config --cflags --static --libs qtmesh)
needs pc_static "$tmp/app/pc_static" libqtmesh && fail "pc_static loads libqtmesh.so"
run "pkg-config --static" "$tmp/app/pc_static"
unset PKG_CONFIG_PATH

# find_package(qtmesh CONFIG REQUIRED): qtmesh::qtmesh (shared), qtmesh::qtmesh_static.
mkdir "$tmp/cm"
cat >"$tmp/cm/CMakeLists.txt" <<EOF
cmake_minimum_required(VERSION 3.18)
project(use_qtmesh C)
find_package(qtmesh \${WANT_VERSION} CONFIG REQUIRED)
if(NOT qtmesh_VERSION STREQUAL "$version")
  message(FATAL_ERROR "find_package(qtmesh) gives version \${qtmesh_VERSION}, want $version")
endif()
add_executable(cm_shared $tmp/app/main.c)
target_link_libraries(cm_shared PRIVATE qtmesh::qtmesh)
add_executable(cm_static $tmp/app/main.c)
target_link_libraries(cm_static PRIVATE qtmesh::qtmesh_static)
EOF
cmake_flags=(-DCMAKE_C_COMPILER="$cc" -DCMAKE_C_FLAGS="$flags" -DCMAKE_BUILD_TYPE=Release)
"$cmake" -S "$tmp/cm" -B "$tmp/cm/build" -DCMAKE_PREFIX_PATH="$prefix" -DWANT_VERSION="$version" \
  "${cmake_flags[@]}" >"$tmp/cm.log" 2>&1 || { cat "$tmp/cm.log" >&2; fail "find_package project: configure"; }
"$cmake" --build "$tmp/cm/build" >>"$tmp/cm.log" 2>&1 || { cat "$tmp/cm.log" >&2; fail "find_package project: build"; }
needs cm_shared "$tmp/cm/build/cm_shared" libqtmesh.so || fail "cm_shared does not load libqtmesh.so"
needs cm_static "$tmp/cm/build/cm_static" libqtmesh && fail "cm_static loads libqtmesh.so"
run "find_package qtmesh::qtmesh" "$tmp/cm/build/cm_shared"
run "find_package qtmesh::qtmesh_static" "$tmp/cm/build/cm_static"
# The version file refuses another major version.
major=${version%%.*}
if "$cmake" -S "$tmp/cm" -B "$tmp/cm/build-v" -DCMAKE_PREFIX_PATH="$prefix" \
     -DWANT_VERSION="$((major + 1)).0" "${cmake_flags[@]}" >"$tmp/cmv.log" 2>&1; then
  fail "find_package(qtmesh $((major + 1)).0) accepted version $version"
fi
grep -q "version: $version" "$tmp/cmv.log" || { cat "$tmp/cmv.log" >&2; fail "the refusal does not name the installed version"; }
echo "ok: find_package refuses version $((major + 1)).0"

# add_subdirectory from a parent project (the source tree, not the install): qtmesh's
# tests and install rules stay out of the parent's build.
mkdir "$tmp/parent"
cat >"$tmp/parent/CMakeLists.txt" <<EOF
cmake_minimum_required(VERSION 3.18)
project(parent C)
add_subdirectory($src qtmesh)
add_executable(sub_static $tmp/app/main.c)
target_link_libraries(sub_static PRIVATE qtmesh::qtmesh_static)
add_executable(sub_shared $tmp/app/main.c)
target_link_libraries(sub_shared PRIVATE qtmesh::qtmesh)
EOF
"$cmake" -S "$tmp/parent" -B "$tmp/parent/build" "${cmake_flags[@]}" >"$tmp/parent.log" 2>&1 ||
  { cat "$tmp/parent.log" >&2; fail "add_subdirectory project: configure"; }
"$cmake" --build "$tmp/parent/build" --target sub_static sub_shared -j2 >>"$tmp/parent.log" 2>&1 ||
  { cat "$tmp/parent.log" >&2; fail "add_subdirectory project: build"; }
run "add_subdirectory qtmesh::qtmesh_static" "$tmp/parent/build/sub_static"
run "add_subdirectory qtmesh::qtmesh" "$tmp/parent/build/sub_shared"
[ ! -e "$tmp/parent/build/qtmesh/tests" ] || fail "add_subdirectory configured qtmesh's tests"
grep -q qtmesh.pc "$tmp/parent/build/qtmesh/cmake_install.cmake" &&
  fail "add_subdirectory added qtmesh's install rules"
echo "ok: add_subdirectory leaves out tests and install rules"

# The man page: renders without warnings and has every command and long option that
# the --help texts list.
man1=$prefix/share/man/man1/qtmesh.1
if command -v groff >/dev/null; then
  warn=$(groff -man -Tutf8 -ww -z "$man1" 2>&1)
  [ -z "$warn" ] || fail "groff warns on qtmesh.1: $warn"
  groff -man -Tutf8 "$man1" 2>/dev/null | grep -q "qtmesh $version" || fail "qtmesh.1 does not show version $version"
  echo "ok: groff renders qtmesh.1"
else
  echo "note: groff missing, qtmesh.1 not rendered (scripts/setup-debian.sh installs groff-base)"
fi
help=$("$prefix/bin/qtmesh" --help)
cmds=$(sed -n '/^Commands:/,/^$/p' <<<"$help" | awk 'NR > 1 && NF { print $1 }')
[ -n "$cmds" ] || fail "no commands found in qtmesh --help"
for c in $cmds; do
  grep -qx "\.B $c" "$man1" || fail "qtmesh.1 has no entry for the command $c: add it to man/qtmesh.1.in"
  "$prefix/bin/qtmesh" "$c" --help >>"$tmp/help.txt" || fail "qtmesh $c --help failed"
done
for o in $(grep -oE -- '--[a-z][a-z-]*' <<<"$help"$'\n'"$(cat "$tmp/help.txt")" | sort -u); do
  # roff writes a - as \-; the option must not be a prefix of a longer word
  grep -qE -- "${o//-/\\\\-}([^a-z\\]|\$)" "$man1" || fail "qtmesh.1 does not document $o, which --help lists: add it to man/qtmesh.1.in"
done
echo "ok: qtmesh.1 lists the commands and options of --help"
echo "test_install: all ok"
