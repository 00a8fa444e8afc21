# Sampling grid and levels, quartic/quintic polynomials. Depends on nothing else of ours but
# frenetix/common. Sources arrive with the sampling issue; the target exists now so that the
# dependency graph of DESIGN.md is fixed in the build from the start.
add_library(frenetix_sampling INTERFACE)
add_library(frenetix::sampling ALIAS frenetix_sampling)
target_link_libraries(frenetix_sampling INTERFACE frenetix::common)
