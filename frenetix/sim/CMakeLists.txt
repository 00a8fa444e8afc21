# Interactive scenarios: the traffic-simulator interface, SUMO through libtracicpp, the
# co-simulation loop. At the top with the planner; nothing below depends on it.
find_package(SUMO CONFIG REQUIRED)
add_library(frenetix_sim
  src/cosimulation.cpp
  src/interactive_scenario.cpp
  src/sumo_simulator.cpp)
add_library(frenetix::sim ALIAS frenetix_sim)
target_include_directories(frenetix_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(frenetix_sim PUBLIC frenetix::planner frenetix::scenario
                                   PRIVATE SUMO::libtracicpp yaml-cpp)
frenetix_target_defaults(frenetix_sim)
