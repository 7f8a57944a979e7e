# One library per pipeline folder; each uses only the folders before it
# (../STYLE.md): model -> plan -> trajectory -> control -> estimate -> sim -> io -> report -> cli.
add_library(ct_model model/vehicle.cpp model/geometry.cpp)
target_include_directories(ct_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ct_model PUBLIC Eigen3::Eigen)

add_library(ct_plan plan/fourier_basis.cpp plan/path_integrator.cpp plan/constraints.cpp
            plan/path_check.cpp plan/planner.cpp)
target_link_libraries(ct_plan PUBLIC ct_model)

add_library(ct_io io/yaml_reader.cpp io/scenario.cpp io/plan_io.cpp)
target_link_libraries(ct_io PUBLIC ct_plan yaml-cpp nlohmann_json::nlohmann_json)

add_executable(cartrailer cli/main.cpp)
target_link_libraries(cartrailer PRIVATE ct_io CLI11::CLI11)
