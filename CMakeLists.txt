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

option(FRENETIX_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(FRENETIX_BUILD_TESTS "Build the test suite" ON)
option(FRENETIX_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Debian 12 packages only (see tools/setup_deps.sh); nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
# yaml-cpp 0.7 exports a target without namespace; 0.8 adds yaml-cpp::yaml-cpp.
if(TARGET yaml-cpp AND NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()

include(cmake/frenetix_warnings.cmake)

add_subdirectory(frenetix/common)
add_subdirectory(frenetix/scenario)
add_subdirectory(sampling)
add_subdirectory(curvilinear)
add_subdirectory(prediction)
add_subdirectory(checks)
add_subdirectory(costs)
add_subdirectory(frenetix/planner)
add_subdirectory(frenetix/sim)
add_subdirectory(tools)

if(FRENETIX_BUILD_TESTS)
  find_package(GTest REQUIRED)
  # verdicts.json of the public checker (tests only)
  find_package(nlohmann_json 3.10 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
