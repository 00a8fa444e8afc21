# One library per folder, installed and exported under the frenetix:: namespace.
include(GNUInstallDirs)

# frenetix_add_library(NAME src...): target frenetix_NAME (file libfrenetix_NAME.a), alias and
# export name frenetix::NAME, headers from include/ (one root: include/frenetix/NAME/...).
function(frenetix_add_library name)
  set(target frenetix_${name})
  add_library(${target} ${ARGN})
  add_library(frenetix::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  frenetix_target_defaults(${target})
  install(TARGETS ${target} EXPORT frenetixTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY FRENETIX_LIBRARIES ${target})
endfunction()
