# Planner cost terms and the TR1 partial costs shared by planner and solution checker.
add_library(frenetix_costs
  src/planner_costs.cpp
  src/obstacles_ahead.cpp
  src/tr1.cpp
  src/tr1_cost.cpp
  src/tr1_frames.cpp
  src/clcs_frame.cpp
  src/lanelet_route_match.cpp)
add_library(frenetix::costs ALIAS frenetix_costs)
target_include_directories(frenetix_costs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(frenetix_costs PUBLIC frenetix::curvilinear frenetix::prediction)
frenetix_target_defaults(frenetix_costs)
