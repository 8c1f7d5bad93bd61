# Benchmark programs (not tests). Everything here is optional: a missing C++ compiler or
# a missing CGAL only skips the CGAL peer, never fails the build.
add_executable(qtm_gen_points gen_points.c)
target_link_libraries(qtm_gen_points PRIVATE m)
set_target_properties(qtm_gen_points PROPERTIES OUTPUT_NAME gen_points)

add_executable(qtm_bench_lib bench_lib.c)
target_link_libraries(qtm_bench_lib PRIVATE qtmesh_static)
set_target_properties(qtm_bench_lib PROPERTIES OUTPUT_NAME bench_lib)

add_executable(qtm_touch_probe touch_probe.c)
set_target_properties(qtm_touch_probe PROPERTIES OUTPUT_NAME touch_probe)

option(QTM_BENCH_CGAL "Build the CGAL peer bench/cgal_mesh2 if CGAL is found" ON)
if(QTM_BENCH_CGAL)
  include(CheckLanguage)
  check_language(CXX)
  if(CMAKE_CXX_COMPILER)
    enable_language(CXX)
    # CGAL's config prints a warning about the build type; keep it quiet.
    set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
    find_package(CGAL QUIET)
  endif()
  if(CGAL_FOUND)
    add_executable(qtm_cgal_mesh2 cgal_mesh2.cpp)
    target_link_libraries(qtm_cgal_mesh2 PRIVATE CGAL::CGAL)
    set_target_properties(qtm_cgal_mesh2 PROPERTIES OUTPUT_NAME cgal_mesh2
                          CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    target_compile_options(qtm_cgal_mesh2 PRIVATE -O2 -DNDEBUG)
    message(STATUS "bench: CGAL ${CGAL_VERSION} found, building cgal_mesh2")
  else()
    message(STATUS "bench: CGAL not found, skipping cgal_mesh2 (apt-get install libcgal-dev)")
  endif()
endif()

# The polygon mesher's early size estimate next to the raw mesh (docs/size-estimate.md).
add_executable(qtm_size_estimate size_estimate.c)
target_link_libraries(qtm_size_estimate PRIVATE qtmesh_static)
set_target_properties(qtm_size_estimate PROPERTIES OUTPUT_NAME size_estimate)
