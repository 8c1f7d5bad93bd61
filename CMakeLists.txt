cmake_minimum_required(VERSION 3.18)
project(qtmesh VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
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

# The library: every .c under src/ (one job per file).
file(GLOB_RECURSE QTM_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.c)
add_library(qtmesh_obj OBJECT ${QTM_SOURCES})
target_include_directories(qtmesh_obj PUBLIC ${CMAKE_SOURCE_DIR}/include PRIVATE ${CMAKE_SOURCE_DIR}/src)
set_target_properties(qtmesh_obj PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)

add_library(qtmesh_static STATIC $<TARGET_OBJECTS:qtmesh_obj>)
set_target_properties(qtmesh_static PROPERTIES OUTPUT_NAME qtmesh)
target_include_directories(qtmesh_static PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(qtmesh_static PUBLIC m)

add_library(qtmesh_shared SHARED $<TARGET_OBJECTS:qtmesh_obj>)
set_target_properties(qtmesh_shared PROPERTIES OUTPUT_NAME qtmesh VERSION ${PROJECT_VERSION} SOVERSION 0)
target_include_directories(qtmesh_shared PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(qtmesh_shared PUBLIC m)

# The command-line tool links the static library (it also uses internal modules:
# readers, writers, checker, which are not part of the public API).
file(GLOB QTM_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/*.c)
add_executable(qtmesh ${QTM_TOOL_SOURCES})
target_include_directories(qtmesh PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(qtmesh PRIVATE qtmesh_static)

install(TARGETS qtmesh qtmesh_static qtmesh_shared)
install(FILES include/qtmesh.h DESTINATION include)

enable_testing()
add_subdirectory(tests)
option(QTM_BUILD_BENCH "Build the benchmark programs in bench/" ON)
if(QTM_BUILD_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
