# KS feasibility, collision, road compliance, goal checks, solution-checker rules. May use the
# curvilinear frame and the prediction, never costs or the planner.
add_library(frenetix_checks
  src/collision.cpp
  src/goal.cpp
  src/kinematic.cpp
  src/ks_feasibility.cpp
  src/road.cpp
  src/solution_checker.cpp)
add_library(frenetix::checks ALIAS frenetix_checks)
target_include_directories(frenetix_checks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(frenetix_checks PUBLIC frenetix::curvilinear frenetix::prediction)
frenetix_target_defaults(frenetix_checks)
