include(GoogleTest)
file(GLOB_RECURSE CT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(cartrailer_tests ${CT_TEST_SOURCES} common/spectral.cpp)
target_link_libraries(cartrailer_tests PRIVATE ct_report GTest::gtest_main)
# GCC 12 reports false -Warray-bounds / -Wstringop-overflow / -overread on inlined
# std::string concatenation at -O3 (GCC bugs 105651, 105329); the tests build
# many paths that way.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(cartrailer_tests PRIVATE -Wno-array-bounds -Wno-stringop-overflow -Wno-stringop-overread)
endif()
target_precompile_headers(cartrailer_tests PRIVATE <Eigen/Dense> <gtest/gtest.h> <vector> <string>
                          <nlohmann/json.hpp>)
target_compile_definitions(cartrailer_tests PRIVATE
  CT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CT_CLI="$<TARGET_FILE:cartrailer>")
add_dependencies(cartrailer_tests cartrailer)
# Unity batches: the test files share Eigen's and gtest's instantiations
# (compiling them one by one took 640 s of CPU under the sanitizers; in
# batches of 6, 215 s; two batches of 6 merged compile in 18-47 % less
# time than the two apart).
# Each file's helpers live in a namespace named after the file, so the files
# of one batch do not clash. GCC takes the files of a batch for headers and
# warns when a fixture derives from a type of an anonymous namespace there.
set_target_properties(cartrailer_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 12)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(cartrailer_tests PRIVATE -Wno-subobject-linkage)
endif()
# CARTRAILER_TEST_SHARDS = 0: one ctest test per test case (a process each).
# N > 0: N ctest tests, each running every N-th test case in one process
# (gtest's sharding). scripts/test uses 6: the test cases share their
# process's cached plans and simulations, and its start-up (measured under
# the sanitizers: 409 s of CPU in two shards against 652 s one process per
# test case).
set(CARTRAILER_TEST_SHARDS 0 CACHE STRING "Run cartrailer_tests as this many ctest shards (0: one test per case)")
if(CARTRAILER_TEST_SHARDS GREATER 0)
  math(EXPR last_shard "${CARTRAILER_TEST_SHARDS} - 1")
  foreach(shard RANGE ${last_shard})
    add_test(NAME cartrailer_tests_shard_${shard}_of_${CARTRAILER_TEST_SHARDS} COMMAND cartrailer_tests)
    set_tests_properties(cartrailer_tests_shard_${shard}_of_${CARTRAILER_TEST_SHARDS} PROPERTIES
      ENVIRONMENT "GTEST_TOTAL_SHARDS=${CARTRAILER_TEST_SHARDS};GTEST_SHARD_INDEX=${shard}" TIMEOUT 3000
      # The shards first (ctest -j starts the costliest tests first; a fresh
      # build has no timings of its own): the small tests fill the cores at
      # the end instead of delaying a shard of 1-3 minutes.
      COST 1000)
  endforeach()
else()
  gtest_discover_tests(cartrailer_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
# Under the sanitizers the libraries, the program and the Python module are
# instrumented by AddressSanitizer (all of it) and UndefinedBehaviorSanitizer;
# the test files themselves by AddressSanitizer without its use-after-scope
# checks. UBSan and those checks made the test batches 60 % slower to
# compile (measured on one batch: 60 s, 44 s without UBSan, 37 s without
# both) for checks of the tests' own code, not the product's.
function(ct_test_sanitizers target)
  if(CARTRAILER_SANITIZE)
    target_compile_options(${target} PRIVATE -fno-sanitize=undefined -fno-sanitize-address-use-after-scope)
  endif()
endfunction()
ct_test_sanitizers(cartrailer_tests)

# The real-time runtime's tests alone, for the ThreadSanitizer run of
# scripts/test (sim/runtime.h claims race freedom): one file on ct_sim, so a
# TSan build compiles only the libraries up to sim.
# It is compiled from the sources of the folders it runs (trajectory to sim)
# on ct_model, not linked against ct_sim: that would compile the planner
# too, whose code it never calls (the trajectory headers only name
# PlanResult), about 90 s of a TSan build's CPU.
file(GLOB CT_RUNTIME_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/trajectory/*.cpp
     ${PROJECT_SOURCE_DIR}/src/control/*.cpp ${PROJECT_SOURCE_DIR}/src/estimate/*.cpp ${PROJECT_SOURCE_DIR}/src/sim/*.cpp)
add_executable(cartrailer_runtime_tests EXCLUDE_FROM_ALL sim/runtime_test.cpp ${CT_RUNTIME_SOURCES})
target_link_libraries(cartrailer_runtime_tests PRIVATE ct_model GTest::gtest_main)
target_precompile_headers(cartrailer_runtime_tests REUSE_FROM ct_model)

# Heap-allocation counts of the functions documented as allocating nothing
# (alloc/alloc_tests.cpp): a separate executable because it replaces the
# global operator new and wraps malloc/calloc/realloc at link time (Eigen
# allocates with std::malloc), which the shared test binary must not see.
add_executable(cartrailer_alloc_tests alloc/alloc_tests.cpp)
target_link_libraries(cartrailer_alloc_tests PRIVATE ct_io GTest::gtest_main)
target_link_options(cartrailer_alloc_tests PRIVATE
  -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc)
target_compile_definitions(cartrailer_alloc_tests PRIVATE CT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# GCC sees the replaced operator new and delete as a malloc/free pair it did
# not write and warns (wrongly: they are a matching replacement).
target_compile_options(cartrailer_alloc_tests PRIVATE -Wno-mismatched-new-delete)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(cartrailer_alloc_tests PRIVATE -Wno-array-bounds -Wno-stringop-overflow)
endif()
# One process for the whole file: its tests share one fixture, the paper's
# dock planned once (Dock() in the file). Discovered as a ctest test each,
# it was planned in eight processes, about 3 s each under the sanitizers.
add_test(NAME cartrailer_alloc_tests COMMAND cartrailer_alloc_tests)
set_tests_properties(cartrailer_alloc_tests PROPERTIES TIMEOUT 300)
ct_test_sanitizers(cartrailer_alloc_tests)

# The installed package, consumed from outside the tree (cmake/install.cmake,
# examples/): cmake --install into a temporary prefix, then build and run the
# example against it.
add_test(NAME install_example
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_example -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_example.cmake)
set_tests_properties(install_example PROPERTIES TIMEOUT 600 COST 100)
add_subdirectory(fuzz)
