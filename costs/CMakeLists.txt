# Planner cost terms and the TR1 partial costs shared by planner and solution checker.
frenetix_add_library(costs
  src/planner_costs.cpp
  src/tr1.cpp
  src/tr1_cost.cpp
  src/tr1_frames.cpp
  src/clcs_frame.cpp
  src/lanelet_route_match.cpp)
target_link_libraries(frenetix_costs PUBLIC frenetix::curvilinear frenetix::prediction)
