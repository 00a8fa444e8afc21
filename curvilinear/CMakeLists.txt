# Route search on the lanelet graph, reference path, curvilinear frame (the route issue).
add_library(frenetix_curvilinear INTERFACE)
add_library(frenetix::curvilinear ALIAS frenetix_curvilinear)
target_link_libraries(frenetix_curvilinear INTERFACE frenetix::scenario)
