# Install and export (included at the end of impl-cpp/CMakeLists.txt):
#   cmake --install build/cpp --prefix PREFIX
# then, in another project, find_package(cgref 0.1 REQUIRED) gives
#   cgref::cgref    the reference algorithms (include/cgref/*.h, static library)
#   cgref::vectors  the vectors as GoogleTest tests (include/cgspec/gtest.h), with the
#                   catalogue and every vector file installed in PREFIX/share/cgspec
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The header harness's library; compare.cpp is the reference tests' comparator, shared.
add_library(cgref_vectors STATIC gtest/vectors.cpp tests/compare.cpp)
target_include_directories(cgref_vectors
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/gtest/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
target_link_libraries(cgref_vectors PUBLIC nlohmann_json::nlohmann_json GTest::gtest)
# In the build tree the data is the repository; cgrefConfig.cmake points installed users at share/cgspec.
target_compile_definitions(cgref_vectors INTERFACE $<BUILD_INTERFACE:CGSPEC_DATA_DIR="${CGSPEC_ROOT}">)
set_target_properties(cgref_vectors PROPERTIES EXPORT_NAME vectors POSITION_INDEPENDENT_CODE ON)
set_target_properties(cgref PROPERTIES POSITION_INDEPENDENT_CODE ON INTERFACE_INCLUDE_DIRECTORIES
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>;$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")

set(CGREF_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/cgref")
set(CGREF_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/cgspec")

install(TARGETS cgref cgref_vectors EXPORT cgrefTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/cgref gtest/include/cgspec DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT cgrefTargets NAMESPACE cgref:: DESTINATION ${CGREF_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/cgrefConfig.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/cgrefConfig.cmake"
  INSTALL_DESTINATION ${CGREF_INSTALL_CMAKEDIR} PATH_VARS CGREF_INSTALL_DATADIR)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/cgrefConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/cgrefConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/cgrefConfigVersion.cmake"
  DESTINATION ${CGREF_INSTALL_CMAKEDIR})
install(FILES "${CGSPEC_ROOT}/spec/ops.json" DESTINATION ${CGREF_INSTALL_DATADIR}/spec)
install(DIRECTORY "${CGSPEC_ROOT}/spec/ops" DESTINATION ${CGREF_INSTALL_DATADIR}/spec)
install(DIRECTORY "${CGSPEC_ROOT}/cases" DESTINATION ${CGREF_INSTALL_DATADIR})
install(FILES "${CGSPEC_ROOT}/LICENSE" "${CGSPEC_ROOT}/LICENSE-CC-BY-4.0" DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/cgref)
