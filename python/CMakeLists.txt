# The Python module `cartrailer` (python/cartrailer_module.cpp), built when
# pybind11 is found. The ct_* libraries are static; a shared module needs them
# position-independent (set in the top-level CMakeLists.txt).
# NO_EXTRAS: no link-time optimization (pybind11's default), which gains
# nothing here -- the libraries are not LTO objects -- and made the link of
# the sanitized module a serial LTO pass of minutes in the test run.
pybind11_add_module(cartrailer_python NO_EXTRAS cartrailer_module.cpp)
set_target_properties(cartrailer_python PROPERTIES OUTPUT_NAME cartrailer
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cartrailer_python PRIVATE ct_io)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(cartrailer_python PRIVATE -Wno-array-bounds -Wno-stringop-overflow)
endif()

# python3 -m unittest against the built module and the program (the path
# must equal `cartrailer plan`'s).
set(ct_python_env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} CT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    CT_CLI=$<TARGET_FILE:cartrailer>)
if(CARTRAILER_SANITIZE)
  # The interpreter is not instrumented: the ASan runtime must be loaded
  # first, and CPython's own allocations at exit are not ours to report.
  # libstdc++ is preloaded with it: python3 does not link it, and ASan's
  # __cxa_throw interceptor finds the real one only if it is loaded when
  # ASan starts ("CHECK failed: real___cxa_throw != 0" on the first C++
  # exception otherwise).
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE ct_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                  OUTPUT_VARIABLE ct_libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND ct_python_env LD_PRELOAD=${ct_libasan}:${ct_libstdcxx} ASAN_OPTIONS=detect_leaks=0)
endif()
add_test(NAME python_unittest
  COMMAND ${CMAKE_COMMAND} -E env ${ct_python_env} ${Python3_EXECUTABLE} -m unittest -v test_cartrailer
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_unittest PROPERTIES TIMEOUT 600 COST 100)
