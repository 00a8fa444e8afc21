# Fuzzing: the bodies (one per untrusted input) are a library that both the libFuzzer executables
# (preset `fuzz`, clang only) and the normal test run's replay of the kept regression inputs use.
add_library(frenetix_fuzz_bodies STATIC fuzz_bodies.cpp)
target_include_directories(frenetix_fuzz_bodies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(frenetix_fuzz_bodies PUBLIC frenetix::planner frenetix::scenario
                                                  frenetix::checks frenetix::costs
                                                  frenetix::curvilinear frenetix::prediction)
if(TARGET frenetix::sim)
  target_link_libraries(frenetix_fuzz_bodies PUBLIC frenetix::sim)
  target_compile_definitions(frenetix_fuzz_bodies PRIVATE FRENETIX_FUZZ_WITH_SIM)
endif()
frenetix_target_defaults(frenetix_fuzz_bodies)

if(FRENETIX_FUZZ)
  foreach(name scenario_reader solution_reader planner_config route_config checker_config
               vehicle_config simulation_config traci_vehicles)
    add_executable(fuzz_${name} fuzz_main.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE FRENETIX_FUZZ_TARGET=${name})
    target_link_libraries(fuzz_${name} PRIVATE frenetix_fuzz_bodies)
    frenetix_target_defaults(fuzz_${name})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  endforeach()
endif()

if(FRENETIX_BUILD_TESTS)
  frenetix_add_test(fuzz_replay_tests fuzz_replay_test.cpp)
  target_link_libraries(fuzz_replay_tests PRIVATE frenetix_fuzz_bodies)
  target_compile_definitions(fuzz_replay_tests PRIVATE
    FRENETIX_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/tests/data/fuzz")
endif()
