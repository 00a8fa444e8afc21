# Planning: the evaluator, selection, the cycle with its fallback ladder, KS tracking and the
# receding-horizon loop.
frenetix_add_library(planner
  src/cycle.cpp
  src/dash.cpp
  src/evaluator.cpp
  src/goal_aim.cpp
  src/judge.cpp
  src/loop_config.cpp
  src/plan_config.cpp
  src/receding_horizon.cpp
  src/retry.cpp
  src/run_cache.cpp
  src/rollout.cpp
  src/selection.cpp
  src/settings.cpp
  src/solve.cpp
  src/tracking.cpp
  src/work.cpp)
target_link_libraries(frenetix_planner
  PUBLIC frenetix::checks frenetix::costs frenetix::curvilinear frenetix::sampling frenetix::prediction
  PRIVATE TBB::tbb spdlog::spdlog)
