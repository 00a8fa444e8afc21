# crfrenet: the Python module. _core (pybind11) holds frenetix's C++; crfrenet/__init__.py gives
# it a typed, Pythonic interface. The build tree's build/python is a working package folder
# (PYTHONPATH=build/python); `cmake --install` puts crfrenet, with a copy of configs/, into
# FRENETIX_PYTHON_INSTALL_DIR under the prefix.
pybind11_add_module(frenetix_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/logging_binding.cpp
  src/solution_binding.cpp
  src/plan_binding.cpp
  src/evaluator_binding.cpp)
set(frenetix_python_package ${CMAKE_BINARY_DIR}/python/crfrenet)
set_target_properties(frenetix_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${frenetix_python_package}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(frenetix_python PRIVATE frenetix_cli_core frenetix::scenario
                      frenetix::curvilinear frenetix::checks frenetix::costs frenetix::planner
                      spdlog::spdlog)
if(FRENETIX_WITH_SUMO)
  target_sources(frenetix_python PRIVATE src/simulate_binding.cpp)
  target_compile_definitions(frenetix_python PRIVATE FRENETIX_PYTHON_WITH_SUMO)
endif()
# The last place the package looks for its configuration: this source tree's configs/ (the
# installed package has its own copy).
target_compile_definitions(frenetix_python PRIVATE
  FRENETIX_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs" FRENETIX_VERSION="${PROJECT_VERSION}")
frenetix_target_defaults(frenetix_python)

set(frenetix_python_files __init__.py _core.pyi py.typed)
foreach(f IN LISTS frenetix_python_files)
  configure_file(crfrenet/${f} ${frenetix_python_package}/${f} COPYONLY)
endforeach()

# lib/python3.X/dist-packages is on Debian's sys.path under both /usr (the Debian package) and
# /usr/local (cmake --install's default prefix).
set(FRENETIX_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "where crfrenet is installed, relative to the prefix")
install(TARGETS frenetix_python LIBRARY DESTINATION ${FRENETIX_PYTHON_INSTALL_DIR}/crfrenet
        COMPONENT python)
list(TRANSFORM frenetix_python_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/crfrenet/)
install(FILES ${frenetix_python_files} DESTINATION ${FRENETIX_PYTHON_INSTALL_DIR}/crfrenet
        COMPONENT python)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/
        DESTINATION ${FRENETIX_PYTHON_INSTALL_DIR}/crfrenet/configs COMPONENT python)
