# Geometry primitives, angles and small math; knows nothing of the folders above it.
add_library(frenetix_common
  src/angle.cpp
  src/config.cpp
  src/ks_model.cpp
  src/oriented_box.cpp
  src/polygon.cpp
  src/vehicle.cpp
  src/polyline.cpp)
add_library(frenetix::common ALIAS frenetix_common)
target_include_directories(frenetix_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(frenetix_common PUBLIC Eigen3::Eigen PRIVATE yaml-cpp::yaml-cpp)
frenetix_target_defaults(frenetix_common)
