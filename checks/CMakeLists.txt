# KS feasibility, collision, road compliance, goal checks, solution-checker rules. May use the
# curvilinear frame and the prediction, never costs or the planner.
frenetix_add_library(checks
  src/box_reach.cpp
  src/collision.cpp
  src/collision_kind.cpp
  src/goal.cpp
  src/goal_miss.cpp
  src/kinematic.cpp
  src/ks_feasibility.cpp
  src/road.cpp
  src/solution_checker.cpp)
target_link_libraries(frenetix_checks PUBLIC frenetix::curvilinear frenetix::prediction)
