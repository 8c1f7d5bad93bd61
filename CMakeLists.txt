cmake_minimum_required(VERSION 3.18)
include(${CMAKE_CURRENT_LIST_DIR}/cmake/qtmesh_version.cmake)
project(qtmesh VERSION ${QTM_HEADER_VERSION} LANGUAGES C)

# Built on its own or as a part of another project (add_subdirectory): only the top
# level decides the build type, the tests and the benchmarks by default.
# (PROJECT_IS_TOP_LEVEL needs CMake 3.21.)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(QTM_TOP_LEVEL ON)
else()
  set(QTM_TOP_LEVEL OFF)
endif()

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(QTM_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG")

option(QTM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
add_compile_options(-Wall -Wextra -Wshadow)
add_compile_definitions(_POSIX_C_SOURCE=200809L)
if(QTM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# ThreadSanitizer (.ci/tsan.sh builds tests/test_threads.c with it); not with QTM_SANITIZE
option(QTM_TSAN "Build with ThreadSanitizer" OFF)
if(QTM_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

include(GNUInstallDirs)

# The library: every .c under src/ (one job per file).
file(GLOB_RECURSE QTM_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.c)
add_library(qtmesh_obj OBJECT ${QTM_SOURCES})
target_include_directories(qtmesh_obj PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${PROJECT_SOURCE_DIR}/src)
set_target_properties(qtmesh_obj PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)

# Both libraries are installed as libqtmesh; the exported names are qtmesh::qtmesh
# (shared) and qtmesh::qtmesh_static, with the same aliases for add_subdirectory users.
# The static one needs libm, pthreads and libqhull_r from its user (Libs.private in qtmesh.pc).
# The reduction windows run in a second thread (coarsen_window.c): link pthreads.
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)
# Theorem 10's Delaunay tetrahedralization: libqhull_r (Debian libqhull-dev).
find_path(QHULL_R_INCLUDE_DIR libqhull_r/qhull_ra.h)
find_library(QHULL_R_LIBRARY qhull_r)
if(NOT QHULL_R_INCLUDE_DIR OR NOT QHULL_R_LIBRARY)
  message(FATAL_ERROR "libqhull_r not found: apt-get install libqhull-dev (scripts/setup-debian.sh does)")
endif()
target_include_directories(qtmesh_obj SYSTEM PRIVATE ${QHULL_R_INCLUDE_DIR})
add_library(qtmesh_static STATIC $<TARGET_OBJECTS:qtmesh_obj>)
set_target_properties(qtmesh_static PROPERTIES OUTPUT_NAME qtmesh EXPORT_NAME qtmesh_static)
target_include_directories(qtmesh_static PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(qtmesh_static PUBLIC m Threads::Threads ${QHULL_R_LIBRARY})
add_library(qtmesh::qtmesh_static ALIAS qtmesh_static)

add_library(qtmesh_shared SHARED $<TARGET_OBJECTS:qtmesh_obj>)
set_target_properties(qtmesh_shared PROPERTIES OUTPUT_NAME qtmesh EXPORT_NAME qtmesh
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(qtmesh_shared PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(qtmesh_shared PRIVATE m Threads::Threads ${QHULL_R_LIBRARY})
add_library(qtmesh::qtmesh ALIAS qtmesh_shared)

# The command-line tool links the static library and uses only the public API (the
# headers in include/): no private include directory, so an internal header fails.
file(GLOB QTM_TOOL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/*.c)
add_executable(qtmesh ${QTM_TOOL_SOURCES})
target_link_libraries(qtmesh PRIVATE qtmesh_static)

option(QTM_INSTALL "Add the install rules (library, header, qtmesh.pc, CMake package, man page)"
       ${QTM_TOP_LEVEL})
if(QTM_INSTALL)
  include(${PROJECT_SOURCE_DIR}/cmake/qtmesh_install.cmake)
endif()

# Tests: BUILD_TESTING (from CTest, default ON) at the top level; off in a parent
# project unless it sets QTM_BUILD_TESTING (and has BUILD_TESTING on).
if(QTM_TOP_LEVEL)
  include(CTest)
endif()
option(QTM_BUILD_TESTING "Build qtmesh's tests (when BUILD_TESTING is on)" ${QTM_TOP_LEVEL})
if(QTM_BUILD_TESTING AND BUILD_TESTING)
  add_subdirectory(tests)
endif()
option(QTM_BUILD_BENCH "Build the benchmark programs in bench/" ${QTM_TOP_LEVEL})
if(QTM_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
