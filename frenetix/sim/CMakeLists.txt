# Interactive scenarios: the traffic-simulator interface, the interactive folder, the
# co-simulation loop, and SUMO through libtracicpp (only with FRENETIX_WITH_SUMO). At the top with
# the planner; nothing below depends on it.
frenetix_add_library(sim
  src/cosimulation.cpp
  src/interactive_scenario.cpp
  src/traffic_record.cpp
  src/scenario_generator.cpp
  src/carriageway_templates.cpp
  src/junction_templates.cpp
  src/net_lanelets.cpp
  src/map_geometry.cpp
  src/map_network.cpp
  src/map_network_xml.cpp
  src/map_lights.cpp
  src/recorded_traffic.cpp
  src/random_traffic.cpp
  src/real_map_folder.cpp
  src/real_map_check.cpp
  src/insertion_poses.cpp
  src/replay_faults.cpp
  src/tool_run.cpp)
target_link_libraries(frenetix_sim PUBLIC frenetix::planner frenetix::scenario
                                   PRIVATE tinyxml2::tinyxml2)
if(FRENETIX_WITH_SUMO)
  target_sources(frenetix_sim PRIVATE src/sumo_simulator.cpp)
  target_link_libraries(frenetix_sim PRIVATE SUMO::libtracicpp)
endif()
