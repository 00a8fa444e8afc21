# Sampling grid and levels, quartic/quintic polynomials. Uses nothing of ours but frenetix/common.
add_library(frenetix_sampling
  src/grid.cpp
  src/polynomial.cpp)
add_library(frenetix::sampling ALIAS frenetix_sampling)
target_include_directories(frenetix_sampling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(frenetix_sampling PUBLIC frenetix::common)
frenetix_target_defaults(frenetix_sampling)
