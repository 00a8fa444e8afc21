# Sampling grid and levels, quartic/quintic polynomials. Uses nothing of ours but frenetix/common.
frenetix_add_library(sampling
  src/grid.cpp
  src/polynomial.cpp)
target_link_libraries(frenetix_sampling PUBLIC frenetix::common)
