# Route search on the lanelet graph, reference path, curvilinear frame.
add_library(frenetix_curvilinear
  src/frame.cpp
  src/lanelet_geometry.cpp
  src/route.cpp
  src/route_report.cpp
  src/settings.cpp
  src/reference_path.cpp
  src/frenet_state.cpp)
add_library(frenetix::curvilinear ALIAS frenetix_curvilinear)
target_include_directories(frenetix_curvilinear PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(frenetix_curvilinear PUBLIC frenetix::scenario frenetix::common)
frenetix_target_defaults(frenetix_curvilinear)
