# Obstacle occupancy over time: ground truth, constant velocity/turn rate, uncertainty inflation.
add_library(frenetix_prediction
  src/occupancy.cpp)
add_library(frenetix::prediction ALIAS frenetix_prediction)
target_include_directories(frenetix_prediction PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(frenetix_prediction PUBLIC frenetix::scenario frenetix::common)
frenetix_target_defaults(frenetix_prediction)
