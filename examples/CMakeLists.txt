# A consumer of the installed package: it knows nothing of cartrailer's tree.
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build-example && build-example/plan_and_simulate scenarios/dock_trailer.yaml
cmake_minimum_required(VERSION 3.25)
project(cartrailer_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(cartrailer REQUIRED)

add_executable(plan_and_simulate plan_and_simulate.cpp)
target_link_libraries(plan_and_simulate PRIVATE cartrailer::cartrailer)
