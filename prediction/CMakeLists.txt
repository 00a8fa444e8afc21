# Obstacle occupancy over time: ground truth, constant velocity/turn rate, uncertainty inflation.
frenetix_add_library(prediction
  src/occupancy.cpp
  src/lane_following.cpp)
target_link_libraries(frenetix_prediction PUBLIC frenetix::scenario frenetix::common)
