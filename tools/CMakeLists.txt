# What `plan`, `check` and `simulate` compute and report, shared by the command line and the
# Python module (python/): one implementation of each JSON report. Not installed.
add_library(frenetix_cli_core STATIC
  cli/json.cpp
  cli/report.cpp
  cli/svg_render.cpp
  cli/plan_report.cpp
  cli/check_report.cpp
  cli/config_lookup.cpp)
target_include_directories(frenetix_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(frenetix_cli_core PUBLIC frenetix::scenario frenetix::checks frenetix::costs
                                               frenetix::planner)
if(FRENETIX_WITH_SUMO)
  target_sources(frenetix_cli_core PRIVATE cli/simulate_report.cpp)
  target_link_libraries(frenetix_cli_core PUBLIC frenetix::sim)
endif()
# The last place the config lookup tries: this source tree's configs/, for a build-tree run (an
# installed binary finds <prefix>/share/frenetix/configs first).
target_compile_definitions(frenetix_cli_core PRIVATE
  FRENETIX_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
frenetix_target_defaults(frenetix_cli_core)

add_executable(frenetix
  cli/main.cpp
  cli/info_command.cpp
  cli/default_scenario_command.cpp
  cli/route_command.cpp
  cli/reach_command.cpp
  cli/check_command.cpp
  cli/render_command.cpp
  cli/plan_command.cpp
  cli/batch_util.cpp
  cli/batch_budget.cpp
  cli/batch_command.cpp
  cli/summary_table.cpp
  cli/summary_ladder.cpp
  cli/summary_sweep.cpp
  cli/summary_command.cpp
  cli/make_interactive_command.cpp)
target_link_libraries(frenetix PRIVATE frenetix_cli_core frenetix::scenario frenetix::curvilinear
                               frenetix::checks frenetix::costs frenetix::prediction
                               frenetix::planner frenetix::sim CLI11::CLI11 spdlog::spdlog)
if(FRENETIX_WITH_SUMO)
  target_sources(frenetix PRIVATE cli/simulate_command.cpp)
else()
  target_sources(frenetix PRIVATE cli/simulate_unavailable.cpp)
endif()
frenetix_target_defaults(frenetix)

if(FRENETIX_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(frenetix-bench
    bench/bench_main.cpp
    bench/bench_parse.cpp
    bench/bench_frame.cpp
    bench/bench_evaluate.cpp
    bench/bench_collision.cpp
    bench/bench_plan.cpp
    bench/bench_cycle.cpp)
  target_link_libraries(frenetix-bench PRIVATE frenetix::scenario frenetix::curvilinear frenetix::planner frenetix::checks
                                             frenetix::prediction frenetix::corpus TBB::tbb
                                             benchmark::benchmark spdlog::spdlog)
  target_compile_definitions(frenetix-bench PRIVATE
    FRENETIX_DEFAULT_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/../shared/scenarios"
    FRENETIX_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
  frenetix_target_defaults(frenetix-bench)
endif()
