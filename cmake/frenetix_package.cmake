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
