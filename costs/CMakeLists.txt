# Planner cost terms and the TR1 partial costs shared by planner and solution checker.
add_library(frenetix_costs INTERFACE)
add_library(frenetix::costs ALIAS frenetix_costs)
target_link_libraries(frenetix_costs INTERFACE frenetix::curvilinear frenetix::prediction)
