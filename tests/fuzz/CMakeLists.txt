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
    target_link_libraries(fuzz_${h} PRIVATE ct_report)
    target_compile_definitions(fuzz_${h} PRIVATE CT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_targets fuzz_${h})
  endif()
endforeach()
