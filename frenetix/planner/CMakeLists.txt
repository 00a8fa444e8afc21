# Planning: the evaluator, selection, the cycle with its fallback ladder, KS tracking and the
# receding-horizon loop.
add_library(frenetix_planner
  src/cycle.cpp
  src/evaluator.cpp
  src/goal_aim.cpp
  src/loop_config.cpp
  src/receding_horizon.cpp
  src/retry.cpp
  src/rollout.cpp
  src/selection.cpp
  src/settings.cpp
  src/tracking.cpp)
add_library(frenetix::planner ALIAS frenetix_planner)
target_include_directories(frenetix_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(frenetix_planner
  PUBLIC frenetix::checks frenetix::costs frenetix::curvilinear frenetix::sampling frenetix::prediction
  PRIVATE TBB::tbb spdlog::spdlog)
frenetix_target_defaults(frenetix_planner)
