# Interactive scenarios: the traffic-simulator interface, SUMO through libtracicpp, the
# co-simulation loop. At the top with the planner; nothing below depends on it.
frenetix_add_library(sim
  src/cosimulation.cpp
  src/interactive_scenario.cpp
  src/sumo_simulator.cpp)
target_link_libraries(frenetix_sim PUBLIC frenetix::planner frenetix::scenario
                                   PRIVATE SUMO::libtracicpp yaml-cpp::yaml-cpp)
