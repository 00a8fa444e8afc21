# KS feasibility, collision, road compliance, goal checks, solution-checker rules. May use the
# curvilinear frame and the prediction, never costs or the planner.
add_library(frenetix_checks INTERFACE)
add_library(frenetix::checks ALIAS frenetix_checks)
target_link_libraries(frenetix_checks INTERFACE frenetix::curvilinear frenetix::prediction)
