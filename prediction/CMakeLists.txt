# Obstacle occupancy over time: ground truth, constant velocity/turn rate (the prediction issue).
add_library(frenetix_prediction INTERFACE)
add_library(frenetix::prediction ALIAS frenetix_prediction)
target_link_libraries(frenetix_prediction INTERFACE frenetix::scenario)
