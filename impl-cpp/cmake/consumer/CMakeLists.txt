# A tiny project that uses an installed cgref (find_package), as a student's would:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build && ctest --test-dir build
# Tested by runner/tests/test_cpp_package.py (make test-cpp-package).
cmake_minimum_required(VERSION 3.22)
project(cgref_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(cgref 0.1 REQUIRED)

enable_testing()
include(GoogleTest)
foreach(name outcode_right outcode_wrong)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE cgref::cgref cgref::vectors GTest::gtest_main)
  gtest_discover_tests(${name})     # one ctest test per vector
endforeach()
