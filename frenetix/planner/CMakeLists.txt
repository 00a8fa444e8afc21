# One planning cycle: the evaluator (and, later, selection, fallback and the receding horizon).
add_library(frenetix_planner
  src/evaluator.cpp
  src/selection.cpp
  src/settings.cpp)
add_library(frenetix::planner ALIAS frenetix_planner)
target_include_directories(frenetix_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(frenetix_planner
  PUBLIC frenetix::checks frenetix::costs frenetix::curvilinear frenetix::sampling frenetix::prediction
  PRIVATE TBB::tbb)
frenetix_target_defaults(frenetix_planner)
