include(GoogleTest)
file(GLOB_RECURSE CT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(cartrailer_tests ${CT_TEST_SOURCES})
target_link_libraries(cartrailer_tests PRIVATE ct_report GTest::gtest_main)
# GCC 12 reports false -Warray-bounds / -Wstringop-overflow on inlined
# std::string concatenation at -O3 (GCC bugs 105651, 105329); the tests build
# many paths that way.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(cartrailer_tests PRIVATE -Wno-array-bounds -Wno-stringop-overflow)
endif()
target_precompile_headers(cartrailer_tests PRIVATE <Eigen/Dense> <gtest/gtest.h> <vector> <string>
                          <nlohmann/json.hpp>)
target_compile_definitions(cartrailer_tests PRIVATE
  CT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CT_CLI="$<TARGET_FILE:cartrailer>")
add_dependencies(cartrailer_tests cartrailer)
gtest_discover_tests(cartrailer_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The real-time runtime's tests alone, for the ThreadSanitizer run of
# scripts/test (sim/runtime.h claims race freedom): one file on ct_sim, so a
# TSan build compiles only the libraries up to sim.
add_executable(cartrailer_runtime_tests EXCLUDE_FROM_ALL sim/runtime_test.cpp)
target_link_libraries(cartrailer_runtime_tests PRIVATE ct_sim GTest::gtest_main)
