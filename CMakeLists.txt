cmake_minimum_required(VERSION 3.25)
project(cartrailer VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# A static library's objects compile without waiting for the libraries it
# links (only links wait), so the layers' files build side by side.
set(CMAKE_OPTIMIZE_DEPENDENCIES ON)

option(CARTRAILER_WERROR "Treat warnings as errors" OFF)
option(CARTRAILER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CARTRAILER_TSAN "Build with ThreadSanitizer (for cartrailer_runtime_tests, see scripts/test)" OFF)
option(CARTRAILER_BENCH "Build the benchmark programs" ON)
option(CARTRAILER_FUZZ "Build the libFuzzer harnesses fuzz_<harness> of tests/fuzz (clang; scripts/fuzz)" OFF)

add_compile_options(-Wall -Wextra)
if(CARTRAILER_WERROR)
  add_compile_options(-Werror)
endif()
if(CARTRAILER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # GCC's flow warnings give false positives under the sanitizers' code
  # (documented for -Wmaybe-uninitialized; seen in libstdc++'s <regex>).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()
if(CARTRAILER_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  # GCC warns that TSan does not model std::atomic_thread_fence (the
  # seqlock's fences in sim/runtime.h); its payload words are atomics, so
  # TSan still sees no unsynchronized access.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-tsan)
  endif()
  add_link_options(-fsanitize=thread)
endif()

if(CARTRAILER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CARTRAILER_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14, see scripts/fuzz")
  endif()
  # Every library gets libFuzzer's coverage instrumentation and the
  # sanitizers; the harnesses link libFuzzer itself (tests/fuzz/). A
  # sanitizer report aborts, so libFuzzer keeps the input.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)

# The Python module (python/) when pybind11 is installed. It is a shared
# object that links the static ct_* libraries, so they are compiled
# position-independent; -fno-semantic-interposition keeps GCC inlining and
# calling our functions directly as in a non-PIC build (nothing interposes
# them), so the planner is as fast as without the module (bench/plan_bench).
# On by default (scripts/setup installs pybind11); the sanitized test run
# builds it and runs its python_unittest under ASan + UBSan.
# -DCARTRAILER_PYTHON=OFF leaves it out.
option(CARTRAILER_PYTHON "Build the Python module when pybind11 is found" ON)
if(CARTRAILER_PYTHON AND NOT CARTRAILER_TSAN)
  # Debian's interpreter, the one scripts/setup gives numpy and pybind11
  # (a pyenv or venv python3 first on PATH may have neither); override with
  # -DPython3_EXECUTABLE=...
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(NOT pybind11_FOUND OR NOT Python3_FOUND)
    message(STATUS "pybind11 not found: no Python module (scripts/setup installs pybind11-dev)")
    set(CARTRAILER_PYTHON OFF)
  endif()
else()
  set(CARTRAILER_PYTHON OFF)
endif()
if(CARTRAILER_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

add_subdirectory(src)
include(cmake/install.cmake)

enable_testing()
add_subdirectory(tests)
if(CARTRAILER_PYTHON)
  add_subdirectory(python)
endif()
# Everything ./scripts/test runs, as one goal: make builds the targets of one
# goal in parallel, but several goals (`--target a b c`) one after another,
# each ending on one core (the CLI's single unity file, a link).
add_custom_target(test_targets)
add_dependencies(test_targets cartrailer cartrailer_tests cartrailer_alloc_tests fuzz_replay_targets)
if(CARTRAILER_PYTHON)
  add_dependencies(test_targets cartrailer_python)
endif()
if(CARTRAILER_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
