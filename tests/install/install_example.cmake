# CTest's install_example (tests/CMakeLists.txt): installs the build tree into
# a fresh prefix, builds examples/ against it with only find_package(cartrailer)
# and runs it on the paper's dock scenario. Only the example is compiled.
# -D BUILD_DIR, SOURCE_DIR, WORK_DIR.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run("cmake --install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
# Only the prefixed headers are installed: an unprefixed include would clash
# with a consumer's own "model/vehicle.h".
file(GLOB_RECURSE installed RELATIVE "${prefix}/include" "${prefix}/include/*")
foreach(h IN LISTS installed)
  if(NOT h MATCHES "^cartrailer/")
    message(FATAL_ERROR "installed header outside include/cartrailer/: ${h}")
  endif()
  file(STRINGS "${prefix}/include/${h}" bad REGEX "#include \"(model|plan|trajectory|control|estimate|sim|io|report)/")
  if(bad)
    message(FATAL_ERROR "${h} still includes an unprefixed header: ${bad}")
  endif()
endforeach()
if(NOT EXISTS "${prefix}/include/cartrailer/io/pipeline.h")
  message(FATAL_ERROR "include/cartrailer/io/pipeline.h was not installed")
endif()
# The example sees the prefix only (no build tree, no source tree's src/).
run("configure the example" ${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples" -B "${WORK_DIR}/example"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}")
run("build the example" ${CMAKE_COMMAND} --build "${WORK_DIR}/example" -j2)
run("run the example" "${WORK_DIR}/example/plan_and_simulate" "${SOURCE_DIR}/scenarios/dock_trailer.yaml")
message(STATUS "${last_output}")
if(NOT last_output MATCHES "plan: converged after [0-9]+ iterations" OR
   NOT last_output MATCHES "simulate \\(nominal\\): no collision")
  message(FATAL_ERROR "unexpected output of the example:\n${last_output}")
endif()
