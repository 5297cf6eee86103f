cmake_minimum_required(VERSION 3.16)
project(cgspec_student CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# nlohmann-json: Debian/Ubuntu `apt install nlohmann-json3-dev`, Homebrew `brew install nlohmann-json`
find_package(nlohmann_json 3.2 REQUIRED)

add_executable(student-driver src/driver.cpp src/ops.cpp)
target_link_libraries(student-driver PRIVATE nlohmann_json::nlohmann_json)
# spec/numerics.md: no fused multiply-add contraction, so + - * / sqrt give the spec's bits
target_compile_options(student-driver PRIVATE -Wall -Wextra -Wno-unused-parameter -ffp-contract=off)

# The vectors as GoogleTest tests of ops.cpp (tests/vectors.cpp), when cgref is installed:
# cmake -S . -B build -DCMAKE_PREFIX_PATH=<cgref's prefix> && cmake --build build && ctest --test-dir build
find_package(cgref 0.1 QUIET)
if(cgref_FOUND AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/tests/vectors.cpp")
  enable_testing()
  add_executable(student-vectors tests/vectors.cpp src/ops.cpp)
  target_link_libraries(student-vectors PRIVATE cgref::vectors GTest::gtest_main)
  target_compile_options(student-vectors PRIVATE -Wno-unused-parameter -ffp-contract=off)
  add_test(NAME vectors COMMAND student-vectors)   # one ctest entry; the binary reports each vector
endif()
