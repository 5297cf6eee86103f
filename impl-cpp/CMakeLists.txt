# cgref-cpp: the C++17 reference implementation of cgspec.
#   cmake -S impl-cpp -B build/cpp -G Ninja -DCMAKE_BUILD_TYPE=Release
#   cmake --build build/cpp -j2 && ctest --test-dir build/cpp --output-on-failure
cmake_minimum_required(VERSION 3.22)
project(cgref VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# -O2 only: no -ffast-math, no -march=native (spec/numerics.md#bit-exactness).
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
# No fused multiply-add contraction: a * b + c is two roundings.
# CGREF_FMA=ON builds the other way on purpose (`make test-fma`): a stand-in for an honest port
# that rounds differently, which must pass every vector at the tolerant level (spec/numerics.md#levels).
option(CGREF_FMA "Contract a * b + c into fused multiply-adds (-mfma -mavx2)" OFF)
set(CGREF_FMA_MARCH "" CACHE STRING "With CGREF_FMA: a -march level as well, e.g. x86-64-v3")
if(CGREF_FMA)
  add_compile_options(-Wall -Wextra -Wpedantic -Werror -ffp-contract=fast -mfma -mavx2)
  if(CGREF_FMA_MARCH)
    add_compile_options(-march=${CGREF_FMA_MARCH})
  endif()
else()
  add_compile_options(-Wall -Wextra -Wpedantic -Werror -ffp-contract=off)
endif()

get_filename_component(_cgspec_root "${CMAKE_SOURCE_DIR}/.." ABSOLUTE)
set(CGSPEC_ROOT "${_cgspec_root}" CACHE PATH "The cgspec repository (spec/, cases/)")

find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)

# The pure algorithms: no I/O, no JSON.
add_library(cgref STATIC
  src/numerics.cpp
  src/clip.cpp
  src/texture.cpp
  src/uv.cpp
  src/bump.cpp
  src/ppm.cpp
  src/render.cpp)
target_include_directories(cgref PUBLIC include)

# JSON <-> library types, the op table and the protocol loop.
add_library(cgref_wire STATIC
  driver/wire.cpp
  driver/wire_clip.cpp
  driver/wire_texture.cpp
  driver/wire_uv.cpp
  driver/wire_bump.cpp
  driver/wire_ppm.cpp
  driver/wire_render.cpp
  driver/protocol.cpp)
target_include_directories(cgref_wire PUBLIC driver)
target_link_libraries(cgref_wire PUBLIC cgref nlohmann_json::nlohmann_json)
target_compile_definitions(cgref_wire PRIVATE CGREF_VERSION="${PROJECT_VERSION}")

add_executable(cgref-driver driver/main.cpp)
target_link_libraries(cgref-driver PRIVATE cgref_wire)
set_target_properties(cgref-driver PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")

enable_testing()
include(GoogleTest)
add_executable(cgref-tests
  tests/compare.cpp
  tests/test_compare.cpp
  tests/test_numerics.cpp
  tests/test_clip.cpp
  tests/test_texture.cpp
  tests/test_bump.cpp
  tests/test_ppm.cpp
  tests/test_render.cpp
  tests/test_wire.cpp
  tests/test_vectors.cpp)
target_link_libraries(cgref-tests PRIVATE cgref_wire GTest::gtest GTest::gtest_main)
target_compile_definitions(cgref-tests PRIVATE CGSPEC_ROOT="${CGSPEC_ROOT}")
set_target_properties(cgref-tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
# Unit tests: one ctest test each.
gtest_discover_tests(cgref-tests TEST_FILTER "-Cases/*:Vectors.*")
# The shared vectors: one ctest test, since the files (and so the gtest names) are
# listed when the binary runs; gtest reports each file, and each failing case by id.
add_test(NAME vectors COMMAND cgref-tests "--gtest_filter=Cases/*:Vectors.*")

# CMake install and export, and the GoogleTest vector harness (cgspec/gtest.h): cmake/install.cmake
include(cmake/install.cmake)
