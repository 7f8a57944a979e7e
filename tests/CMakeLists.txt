include(GoogleTest)
file(GLOB_RECURSE CT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(cartrailer_tests ${CT_TEST_SOURCES})
target_link_libraries(cartrailer_tests PRIVATE ct_report GTest::gtest_main)
target_compile_definitions(cartrailer_tests PRIVATE
  CT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CT_CLI="$<TARGET_FILE:cartrailer>")
add_dependencies(cartrailer_tests cartrailer)
gtest_discover_tests(cartrailer_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
