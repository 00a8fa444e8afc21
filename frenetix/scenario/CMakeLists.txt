# The immutable scenario model and CommonRoad scenario/solution XML; knows nothing of planning.
frenetix_add_library(scenario
  src/atomic_file.cpp
  src/default_scenario.cpp
  src/enums.cpp
  src/ks_solution_state.cpp
  src/model.cpp
  src/obstacle_builder.cpp
  src/scenario.cpp
  src/scenario_error.cpp
  src/shape.cpp
  src/solution.cpp
  src/summary.cpp
  src/validate.cpp
  src/xml_reader.cpp
  src/xml_util.cpp
  src/xml_writer.cpp)
target_link_libraries(frenetix_scenario PUBLIC frenetix::common PRIVATE tinyxml2::tinyxml2 spdlog::spdlog)
