# Install tree and CMake package: `cmake --install build --prefix P` gives P/bin/frenetix,
# P/share/frenetix/configs, P/include/frenetix/..., P/lib/libfrenetix_*.a and
# P/lib/cmake/frenetix (find_package(frenetix CONFIG): frenetix::<library>, frenetix::frenetix).
include(CMakePackageConfigHelpers)

# The umbrella target: every library.
get_property(frenetix_libraries GLOBAL PROPERTY FRENETIX_LIBRARIES)
add_library(frenetix_all INTERFACE)
add_library(frenetix::frenetix ALIAS frenetix_all)
set_target_properties(frenetix_all PROPERTIES EXPORT_NAME frenetix)
target_link_libraries(frenetix_all INTERFACE ${frenetix_libraries})
install(TARGETS frenetix_all EXPORT frenetixTargets)

install(TARGETS frenetix RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/frenetix/configs)

set(FRENETIX_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/frenetix)
install(EXPORT frenetixTargets NAMESPACE frenetix:: DESTINATION ${FRENETIX_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/frenetixConfig.cmake.in
  ${PROJECT_BINARY_DIR}/frenetixConfig.cmake INSTALL_DESTINATION ${FRENETIX_CMAKE_DIR})
# 0.x: a minor version may break the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/frenetixConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/frenetixConfig.cmake
              ${PROJECT_BINARY_DIR}/frenetixConfigVersion.cmake
        DESTINATION ${FRENETIX_CMAKE_DIR})

# Debian package from the same install rules: `cpack -G DEB` in the build folder makes
# frenetix_<version>_amd64.deb installed under /usr. Its dependencies are the Debian runtime
# packages of the shared libraries the binary links (checked against ldd); SUMO's libtracicpp.so
# ships in the sumo package itself, and SUMO reads route files only with its XML schemas, which
# ship in sumo-tools (without them an offline sumo quits on "invalid document structure"), so a
# build with SUMO depends on both.
set(CPACK_PACKAGE_NAME frenetix)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Sampling-based Frenet motion planner and CommonRoad solution checker")
set(CPACK_PACKAGE_CONTACT "frenetix developers <frenetix@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(frenetix_runtime_depends
    "libc6, libgcc-s1, libstdc++6, libtbb12, libyaml-cpp0.7, libtinyxml2-9, libspdlog1.10, libfmt9, libnlopt0")
if(FRENETIX_WITH_SUMO)
  string(APPEND frenetix_runtime_depends ", sumo, sumo-tools")
endif()
# Two packages from one build: frenetix (component main: the command line, configs, libraries
# and headers; what the competition image installs, no Python in it) and, with the Python module,
# python3-crfrenet (component python), which holds everything it needs itself (the libraries
# are linked into it, its configs are its own), so it does not depend on frenetix.
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL main)
set(CPACK_DEBIAN_MAIN_PACKAGE_NAME frenetix)
set(CPACK_DEBIAN_MAIN_PACKAGE_DEPENDS "${frenetix_runtime_depends}")
set(CPACK_COMPONENT_MAIN_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION_SUMMARY}")
if(FRENETIX_WITH_PYTHON)
  list(APPEND CPACK_COMPONENTS_ALL python)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-crfrenet)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
  # The module is built for one interpreter version (its file name says cpython-3XX).
  math(EXPR frenetix_python_next "${Python_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "${frenetix_runtime_depends}, \
python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}), \
python3 (<< ${Python_VERSION_MAJOR}.${frenetix_python_next}), python3-numpy")
  set(CPACK_COMPONENT_PYTHON_DESCRIPTION
      "frenetix's planner, checker and evaluator as the Python module crfrenet")
endif()
set(CPACK_GENERATOR DEB)
# Packaging is the top-level project's business: an embedding project keeps its own CPack setup.
if(PROJECT_IS_TOP_LEVEL)
  include(CPack)
endif()
