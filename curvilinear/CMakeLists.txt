# Route search on the lanelet graph, reference path, curvilinear frame.
frenetix_add_library(curvilinear
  src/frame.cpp
  src/lanelet_geometry.cpp
  src/route.cpp
  src/route_report.cpp
  src/settings.cpp
  src/reference_path.cpp
  src/line_optimiser.cpp
  src/frenet_state.cpp)
target_link_libraries(frenetix_curvilinear PUBLIC frenetix::scenario frenetix::common
  PRIVATE NLopt::nlopt)
