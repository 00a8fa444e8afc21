# Geometry primitives, angles and small math, the vehicle model, configuration files and starting
# child processes; knows nothing of the folders above it.
frenetix_add_library(common
  src/angle.cpp
  src/clock.cpp
  src/config.cpp
  src/config_dir.cpp
  src/ks_model.cpp
  src/oriented_box.cpp
  src/parse.cpp
  src/polygon.cpp
  src/vehicle.cpp
  src/polyline.cpp
  src/spawn.cpp)
target_link_libraries(frenetix_common PUBLIC Eigen3::Eigen PRIVATE yaml-cpp::yaml-cpp)
