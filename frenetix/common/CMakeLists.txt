# Geometry primitives, angles and small math; knows nothing of the folders above it.
frenetix_add_library(common
  src/angle.cpp
  src/config.cpp
  src/config_dir.cpp
  src/ks_model.cpp
  src/oriented_box.cpp
  src/parse.cpp
  src/polygon.cpp
  src/vehicle.cpp
  src/polyline.cpp)
target_link_libraries(frenetix_common PUBLIC Eigen3::Eigen PRIVATE yaml-cpp::yaml-cpp)
