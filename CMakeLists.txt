cmake_minimum_required(VERSION 3.25)
project(frenetix VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every executable lands in build/bin so the README's paths hold for every preset.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Tests, benchmarks and -Werror are for frenetix's own development: on when it is the top-level
# project, off when another project adds it with add_subdirectory or FetchContent.
option(FRENETIX_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(FRENETIX_FUZZ "Build the libFuzzer targets with ASan and UBSan (clang; preset fuzz)" OFF)
option(FRENETIX_TSAN "Build with ThreadSanitizer (clang; preset tsan)" OFF)
if(FRENETIX_TSAN AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # GCC has no ignore list: TBB's headers would be instrumented, and TBB's library is not.
  message(FATAL_ERROR "FRENETIX_TSAN needs clang (the tsan preset uses clang++-14)")
endif()
option(FRENETIX_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(FRENETIX_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(FRENETIX_WERROR "Treat warnings in frenetix's own targets as errors" ${PROJECT_IS_TOP_LEVEL})

# Debian 12 packages only (see tools/setup_deps.sh); nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(NLopt 2.7 REQUIRED)
# SUMO (interactive scenarios) is optional: on by default where its CMake package is found.
find_package(SUMO CONFIG QUIET)
option(FRENETIX_WITH_SUMO "Build the SUMO co-simulation (frenetix::sim, frenetix simulate)"
       ${SUMO_FOUND})
if(FRENETIX_WITH_SUMO)
  find_package(SUMO CONFIG REQUIRED)
endif()
# The Python module crfrenet (python/) is on by default where Python's headers (python3-dev) and
# pybind11 (pybind11-dev) are found; never in the sanitizer and fuzzer builds (an instrumented
# module inside an uninstrumented interpreter needs the sanitizer runtime preloaded). Debian's
# pybind11, NumPy and pytest belong to /usr/bin/python3, so that interpreter is the default even
# where another python3 comes first on PATH (pyenv); set Python_EXECUTABLE to choose another.
if(EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
endif()
set(frenetix_python_default OFF)
if(NOT FRENETIX_SANITIZE AND NOT FRENETIX_TSAN AND NOT FRENETIX_FUZZ)
  find_package(Python 3.9 QUIET COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 CONFIG QUIET)
  if(Python_FOUND AND pybind11_FOUND)
    set(frenetix_python_default ON)
  endif()
endif()
option(FRENETIX_WITH_PYTHON "Build the Python module crfrenet (python/)" ${frenetix_python_default})
if(FRENETIX_WITH_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 CONFIG REQUIRED)
  # The static libraries end up inside the module, a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
# yaml-cpp 0.7 exports a target without namespace; 0.8 adds yaml-cpp::yaml-cpp.
if(TARGET yaml-cpp AND NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()

# Install rules without a COMPONENT belong to the frenetix package (see frenetix_package.cmake).
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME main)
include(cmake/frenetix_warnings.cmake)
include(cmake/frenetix_library.cmake)

add_subdirectory(frenetix/common)
add_subdirectory(frenetix/scenario)
add_subdirectory(sampling)
add_subdirectory(curvilinear)
add_subdirectory(prediction)
add_subdirectory(checks)
add_subdirectory(costs)
add_subdirectory(frenetix/planner)
add_subdirectory(frenetix/sim)
if(FRENETIX_BUILD_TESTS OR FRENETIX_BUILD_BENCHMARKS)
  add_subdirectory(tools/corpus)
endif()
add_subdirectory(tools)
if(FRENETIX_WITH_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/frenetix_package.cmake)

if(FRENETIX_BUILD_TESTS)
  find_package(GTest REQUIRED)
  # FCL is the reference the fast 2-D predicates are tested against; a test-only dependency.
  find_package(fcl 0.7 REQUIRED)
  # verdicts.json of the public checker (tests only)
  find_package(nlohmann_json 3.10 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
elseif(FRENETIX_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
