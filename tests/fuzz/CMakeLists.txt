# Fuzz harnesses (docs/fuzzing.md): one LLVMFuzzerTestOneInput per input
# surface. Every build links each with replay_main.cpp into
# fuzz_replay_<harness> and registers the test fuzz_replay_<harness>, which
# runs it on the committed corpus/<harness>/ (the seeds and every input that
# once crashed: regression tests at no fuzzing cost). With
# -DCARTRAILER_FUZZ=ON (clang; scripts/fuzz) each is also linked with
# libFuzzer into fuzz_<harness>.
set(CT_FUZZ_HARNESSES scenario report coefficients key_script calibration)

add_custom_target(fuzz_replay_targets)
if(CARTRAILER_FUZZ)
  add_custom_target(fuzz_targets)
  # The libFuzzer harnesses link only the sources their input surfaces reach
  # (the archive members the linker pulls from ct_report and below for the
  # five harnesses): a fuzz build compiles 27 of the 41 library files, not the
  # planner's front end, improvement, pipeline, generator or modes, so that
  # scripts/test can afford it (docs/fuzzing.md). A harness that comes to
  # reach another file fails to link with an undefined symbol: add its file.
  set(CT_FUZZ_SOURCES
    model/geometry.cpp model/vehicle.cpp
    plan/constraints.cpp plan/fourier_basis.cpp plan/path_check.cpp plan/path_integrator.cpp plan/planner.cpp
    trajectory/time_optimal.cpp trajectory/trajectory.cpp
    control/linearization.cpp control/lqr.cpp control/tracking.cpp
    estimate/dead_reckoning.cpp estimate/steering_calibration.cpp
    sim/catmobile.cpp sim/fault_monitor.cpp sim/lower_level.cpp sim/runtime.cpp
    io/calibration_file.cpp io/limits.cpp io/plan_io.cpp io/scenario.cpp io/yaml_reader.cpp
    report/figures.cpp report/html_report.cpp report/run_data.cpp report/svg_plot.cpp)
  list(TRANSFORM CT_FUZZ_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/src/)
  add_library(ct_fuzz_inputs STATIC EXCLUDE_FROM_ALL ${CT_FUZZ_SOURCES})
  target_include_directories(ct_fuzz_inputs PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(ct_fuzz_inputs PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)
  target_precompile_headers(ct_fuzz_inputs PRIVATE <Eigen/Dense> <vector> <string> <algorithm>)
endif()
foreach(h IN LISTS CT_FUZZ_HARNESSES)
  add_executable(fuzz_replay_${h} ${h}_fuzz.cpp replay_main.cpp)
  target_link_libraries(fuzz_replay_${h} PRIVATE ct_report)
  target_compile_definitions(fuzz_replay_${h} PRIVATE CT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(fuzz_replay_targets fuzz_replay_${h})
  add_test(NAME fuzz_replay_${h} COMMAND fuzz_replay_${h} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h})
  set_tests_properties(fuzz_replay_${h} PROPERTIES TIMEOUT 300)
  if(CARTRAILER_FUZZ)
    add_executable(fuzz_${h} EXCLUDE_FROM_ALL ${h}_fuzz.cpp)
    target_link_libraries(fuzz_${h} PRIVATE ct_fuzz_inputs)
    target_compile_definitions(fuzz_${h} PRIVATE CT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_targets fuzz_${h})
  endif()
endforeach()
