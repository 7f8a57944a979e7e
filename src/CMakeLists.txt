# One library per pipeline folder; each uses only the folders before it
# (STYLE.md): model -> plan -> trajectory -> control -> estimate -> sim -> io -> report -> cli.
# Every .cpp of src/<folder>/ belongs to its library; its public headers are
# include/cartrailer/<folder>/*.h, included as "cartrailer/<folder>/x.h".
function(ct_library name folder)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(srcs)
    add_library(${name} ${srcs})
    target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
    target_link_libraries(${name} PUBLIC ${ARGN})
    # Eigen dominates compile time: one precompiled header for every library.
    if(name STREQUAL "ct_model")
      target_precompile_headers(${name} PRIVATE <Eigen/Dense> <vector> <string> <algorithm>)
    else()
      target_precompile_headers(${name} REUSE_FROM ct_model)
    endif()
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

ct_library(ct_model model Eigen3::Eigen)
ct_library(ct_plan plan ct_model)
ct_library(ct_trajectory trajectory ct_plan)
ct_library(ct_control control ct_trajectory)
ct_library(ct_estimate estimate ct_control)
ct_library(ct_sim sim ct_estimate)
ct_library(ct_io io ct_sim yaml-cpp nlohmann_json::nlohmann_json)
ct_library(ct_report report ct_io)

file(GLOB CT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(cartrailer ${CT_CLI_SOURCES})
target_link_libraries(cartrailer PRIVATE ct_report CLI11::CLI11)
target_include_directories(cartrailer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# One translation unit: every command file instantiates CLI11 (header-only).
set_target_properties(cartrailer PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
# No precompiled header: with one translation unit it only added its own
# compilation (measured under the sanitizers: 39 s with it plus 22 s to
# build it, 38 s without).

# The report inlines the vendored uPlot from the source tree (a per-file
# definition, so that ct_report can reuse ct_model's precompiled header).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/report/report.cpp PROPERTIES
  COMPILE_DEFINITIONS CT_REPORT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/third_party/uplot")
