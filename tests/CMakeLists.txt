# Every tests/test_*.c is one test program; every tests/test_*.sh is a CLI test that
# gets the qtmesh binary and the test data folder as arguments.
find_package(Threads REQUIRED)
file(GLOB QTM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
# public-API tests, built below without the private headers
list(FILTER QTM_TEST_SOURCES EXCLUDE REGEX "/test_check_api[.]c$")
if(QTM_SANITIZE)
  # replaces malloc itself, which ASan owns
  list(FILTER QTM_TEST_SOURCES EXCLUDE REGEX "test_alloc_fail[.]c$")
endif()
file(GLOB QTM_TEST_HELPERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.c)
foreach(src ${QTM_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${QTM_TEST_HELPERS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${name} PRIVATE qtmesh_static Threads::Threads m)
  add_test(NAME ${name} COMMAND ${name} ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set_tests_properties(${name} PROPERTIES TIMEOUT 900)
endforeach()
# The public checker as a user sees it: only include/ on the include path, linked to the
# shared library, so a private header or a function without QTM_API fails the build.
add_executable(test_check_api ${CMAKE_CURRENT_SOURCE_DIR}/test_check_api.c)
target_link_libraries(test_check_api PRIVATE qtmesh_shared m)
add_test(NAME test_check_api COMMAND test_check_api)
set_tests_properties(test_check_api PROPERTIES TIMEOUT 900)

file(GLOB QTM_TEST_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.sh)
list(FILTER QTM_TEST_SCRIPTS EXCLUDE REGEX "/test_install\\.sh$")
foreach(script ${QTM_TEST_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME ${name} COMMAND bash ${script} $<TARGET_FILE:qtmesh> ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set_tests_properties(${name} PROPERTIES TIMEOUT 900)
endforeach()

# Replays the fuzz corpus of the mesher (fuzz/corpus_generate) with the fuzz target
# built as a plain program: every input must mesh validly or fail with a message.
add_executable(fuzz_generate_replay ${PROJECT_SOURCE_DIR}/fuzz/fuzz_generate.c)
target_compile_definitions(fuzz_generate_replay PRIVATE QTM_FUZZ_MAIN)
target_include_directories(fuzz_generate_replay PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fuzz_generate_replay PRIVATE qtmesh_static m)
add_test(NAME fuzz_generate_replay COMMAND fuzz_generate_replay ${PROJECT_SOURCE_DIR}/fuzz/corpus_generate)
set_tests_properties(fuzz_generate_replay PROPERTIES TIMEOUT 900)

# The other fuzz targets (fuzz/fuzz_*.c: the readers and generation with segments),
# each built as a plain program over fuzz/fuzz_replay.c and run over its committed
# corpus fuzz/corpus_<name>/ (seeds, truncations, mutations and every input that once
# crashed). fuzz/run_ci.sh runs the same targets under libFuzzer when clang is here.
foreach(name generate_pslg read_node read_poly read_ele read_msh read_vtu)
  if(EXISTS ${PROJECT_SOURCE_DIR}/fuzz/fuzz_${name}.c)
    add_executable(fuzz_${name}_replay ${PROJECT_SOURCE_DIR}/fuzz/fuzz_${name}.c
                   ${PROJECT_SOURCE_DIR}/fuzz/fuzz_replay.c ${PROJECT_SOURCE_DIR}/fuzz/fuzz_util.c
                   ${PROJECT_SOURCE_DIR}/fuzz/fuzz_read_common.c)
    target_compile_definitions(fuzz_${name}_replay PRIVATE QTM_FUZZ_MAIN)
    target_include_directories(fuzz_${name}_replay PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/fuzz)
    target_link_libraries(fuzz_${name}_replay PRIVATE qtmesh_static m)
    add_test(NAME fuzz_${name}_replay COMMAND fuzz_${name}_replay ${PROJECT_SOURCE_DIR}/fuzz/corpus_${name})
    set_tests_properties(fuzz_${name}_replay PROPERTIES TIMEOUT 900)
  endif()
endforeach()

# Installs this build into a temporary prefix and builds small programs against it
# (pkg-config shared and static, find_package), and a parent project that uses
# add_subdirectory; renders the man page. It builds with the same tools as this build.
add_test(NAME test_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh
         ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_C_COMPILER})
# A sanitized library needs its users built with the same runtime.
set(QTM_INSTALL_TEST_FLAGS "")
if(QTM_SANITIZE)
  set(QTM_INSTALL_TEST_FLAGS "-fsanitize=address,undefined")
endif()
set_tests_properties(test_install PROPERTIES TIMEOUT 900
                     ENVIRONMENT "QTM_TEST_FLAGS=${QTM_INSTALL_TEST_FLAGS}")
