include(GoogleTest)

add_library(frenetix_test_support STATIC support/test_support.cpp)
target_include_directories(frenetix_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(frenetix_test_support PUBLIC frenetix::scenario frenetix::corpus)
target_compile_definitions(frenetix_test_support PRIVATE
  FRENETIX_TEST_CORPUS_DIR="${PROJECT_SOURCE_DIR}/../shared/scenarios")
frenetix_target_defaults(frenetix_test_support)

# A ctest case's time limit catches hangs, not slowness: the sanitizer builds run everything
# several times slower, and beside the other cases on two cores a batch of 50 plans under ASan
# (CliBatch.KilledAndResumedLosesNothingAndLeavesNoStrayChild: 121 s alone) passed 300 s.
if(FRENETIX_SANITIZE OR FRENETIX_TSAN OR FRENETIX_FUZZ)
  set(frenetix_test_timeout 900)
else()
  set(frenetix_test_timeout 300)
endif()

# One test program per folder under test; gtest_discover_tests makes each TEST a ctest case.
function(frenetix_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE frenetix_test_support GTest::gtest_main)
  frenetix_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${frenetix_test_timeout})
endfunction()

frenetix_add_test(common_tests common/geometry_test.cpp common/config_test.cpp common/config_dir_test.cpp
  common/polygon_test.cpp common/spawn_test.cpp common/cell_index_test.cpp
  common/vehicle_test.cpp)
target_link_libraries(common_tests PRIVATE frenetix::common)
target_compile_definitions(common_tests PRIVATE FRENETIX_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")

frenetix_add_test(scenario_tests
  scenario/corpus_test.cpp
  scenario/default_scenario_test.cpp
  scenario/malformed_test.cpp
  scenario/obstacle_builder_test.cpp
  scenario/reader_test.cpp
  scenario/solution_test.cpp
  scenario/writer_test.cpp
  scenario/atomic_file_test.cpp)
target_link_libraries(scenario_tests PRIVATE frenetix::scenario)

frenetix_add_test(cli_tests cli/cli_test.cpp)
target_link_libraries(cli_tests PRIVATE frenetix::scenario nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE FRENETIX_CLI_PATH="$<TARGET_FILE:frenetix>"
  FRENETIX_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
add_dependencies(cli_tests frenetix)

# The batch's budget arithmetic on a fake clock (the source is the command line's own).
frenetix_add_test(batch_budget_tests cli/batch_budget_test.cpp
  ${PROJECT_SOURCE_DIR}/tools/cli/batch_budget.cpp)
target_include_directories(batch_budget_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/cli)
target_link_libraries(batch_budget_tests PRIVATE frenetix::common)

frenetix_add_test(curvilinear_tests
  curvilinear/frame_test.cpp
  curvilinear/frenet_state_test.cpp
  curvilinear/route_test.cpp
  curvilinear/corpus_route_test.cpp
  curvilinear/line_optimiser_test.cpp)
target_link_libraries(curvilinear_tests PRIVATE frenetix::curvilinear)
target_compile_definitions(curvilinear_tests PRIVATE
  FRENETIX_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")

frenetix_add_test(checks_tests checks/box_reach_test.cpp checks/goal_test.cpp checks/goal_miss_test.cpp checks/kinematic_test.cpp checks/road_test.cpp
  checks/ks_feasibility_test.cpp
  checks/collision_test.cpp checks/collision_kind_test.cpp
  checks/solution_checker_test.cpp
  checks/checker_verdicts_test.cpp
  checks/unsolvable_test.cpp checks/non_finite_test.cpp)
target_link_libraries(checks_tests PRIVATE frenetix::checks frenetix::costs nlohmann_json::nlohmann_json)
target_compile_definitions(checks_tests PRIVATE FRENETIX_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs"
  FRENETIX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

frenetix_add_test(sampling_tests sampling/polynomial_test.cpp sampling/grid_test.cpp)
target_link_libraries(sampling_tests PRIVATE frenetix::sampling)
target_compile_definitions(sampling_tests PRIVATE FRENETIX_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")

frenetix_add_test(costs_tests costs/planner_costs_test.cpp
                  costs/lanelet_route_match_test.cpp
                  costs/tr1_test.cpp costs/clcs_frame_test.cpp)
target_link_libraries(costs_tests PRIVATE frenetix::costs)
# The checker-CLCS reproduction is internal to the costs library; its test reaches in.
target_include_directories(costs_tests PRIVATE ${PROJECT_SOURCE_DIR}/costs/src)

frenetix_add_test(planner_tests planner/evaluator_test.cpp planner/evaluator_fixture.cpp
  planner/selection_test.cpp planner/lazy_selection_test.cpp planner/settings_test.cpp
  planner/tracking_cache_test.cpp
  planner/loop_test.cpp planner/rollout_test.cpp planner/projection_memo_test.cpp
  planner/solve_test.cpp planner/ladder_test.cpp planner/run_cache_test.cpp
  planner/failure_classes_test.cpp planner/dash_test.cpp)
target_link_libraries(planner_tests PRIVATE frenetix::planner frenetix_test_support spdlog::spdlog)
target_compile_definitions(planner_tests PRIVATE FRENETIX_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")

# FCL is the reference the fast 2-D predicates are tested against (its headers stay in tests).
frenetix_add_test(collision_reference_tests common/oriented_box_test.cpp)
target_link_libraries(collision_reference_tests PRIVATE frenetix::common fcl)

frenetix_add_test(prediction_tests prediction/occupancy_test.cpp
                  prediction/lane_following_test.cpp)
target_link_libraries(prediction_tests PRIVATE frenetix::prediction)

if(FRENETIX_WITH_SUMO)
  frenetix_add_test(sim_tests sim/sim_test.cpp sim/sumo_fixture.cpp sim/cosimulation_test.cpp
                    sim/generator_test.cpp sim/net_lanelets_test.cpp sim/real_map_test.cpp
                    sim/map_fixtures.cpp sim/random_traffic_test.cpp
                    sim/map_lights_test.cpp)
  target_link_libraries(sim_tests PRIVATE frenetix::sim)
  # The map geometry's helpers (node outlines) are internal to the library; tested directly.
  target_include_directories(sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/frenetix/sim/src)
  target_compile_definitions(sim_tests PRIVATE FRENETIX_CLI_PATH="$<TARGET_FILE:frenetix>"
    FRENETIX_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
  add_dependencies(sim_tests frenetix)
endif()

# The whole-corpus regression (about 13 minutes on 2 cores: every scenario is planned once per
# approach-speed factor, the failures again per retry variant): its own program for a longer
# timeout.
add_executable(corpus_regression_tests corpus/corpus_regression_test.cpp
  corpus/reproducible_test.cpp)
target_link_libraries(corpus_regression_tests PRIVATE frenetix_test_support GTest::gtest_main
  nlohmann_json::nlohmann_json)
frenetix_target_defaults(corpus_regression_tests)
target_compile_definitions(corpus_regression_tests PRIVATE FRENETIX_CLI_PATH="$<TARGET_FILE:frenetix>"
  FRENETIX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(corpus_regression_tests frenetix)
# Not alone: the cycle budget counts work, so the corpus plans the same beside other tests (the
# Reproducible test runs budget-bound scenarios beside busy processes to show it).
gtest_discover_tests(corpus_regression_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 3600)

# The installed package as a library user sees it (tests/consumer, its own CMake project) and
# the relocated install tree.
add_test(NAME Consumer.InstallFindPackagePlanAndRelocate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} $<$<BOOL:${FRENETIX_WITH_PYTHON}>:${Python_EXECUTABLE}>)
set_tests_properties(Consumer.InstallFindPackagePlanAndRelocate PROPERTIES TIMEOUT 900)
add_test(NAME Package.DebUnpacksAndRuns
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_deb_test.sh ${PROJECT_BINARY_DIR}
                 $<$<BOOL:${FRENETIX_WITH_PYTHON}>:${Python_EXECUTABLE}>)
set_tests_properties(Package.DebUnpacksAndRuns PROPERTIES TIMEOUT 600)

# The Python module's pytest tests (python/tests).
if(FRENETIX_WITH_PYTHON)
  add_subdirectory(${PROJECT_SOURCE_DIR}/python/tests python_tests)
endif()

# The Slurm scripts against a real one-node Slurm cluster: opt-in (FRENETIX_SLURM_TEST=1; it
# installs slurm-wlm and munge as root), skipped otherwise.
add_test(NAME Slurm.ShardedArrayAndSweepMatchThePlainBatch
         COMMAND ${PROJECT_SOURCE_DIR}/tools/slurm/slurm_test.sh $<TARGET_FILE:frenetix>)
set_tests_properties(Slurm.ShardedArrayAndSweepMatchThePlainBatch PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 1800 RUN_SERIAL TRUE)

# What clang-format cannot check: the .clang-tidy rules (no function over 80 lines) over the
# libraries and tools of this build. tools/setup_deps.sh installs clang-tidy.
find_program(FRENETIX_CLANG_TIDY clang-tidy)
if(FRENETIX_CLANG_TIDY)
  add_test(NAME Lint.FunctionSize COMMAND ${PROJECT_SOURCE_DIR}/tools/lint.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(Lint.FunctionSize PROPERTIES TIMEOUT 900)
else()
  message(WARNING "clang-tidy not found: the Lint.FunctionSize test is not defined")
endif()
add_subdirectory(fuzz)
