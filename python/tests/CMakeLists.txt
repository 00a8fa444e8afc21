# The Python module's pytest tests (Debian's python3-pytest), one ctest entry per file so that
# ctest -j runs them side by side. The package is taken from this build tree (build/python).
set(frenetix_pytest_files test_plan.py test_check.py test_errors.py test_evaluator.py
    test_threads.py test_simulate.py test_readme.py test_corpus_plan.py)
foreach(f IN LISTS frenetix_pytest_files)
  get_filename_component(stem ${f} NAME_WE)
  add_test(NAME Python.${stem}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  set_tests_properties(Python.${stem} PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FRENETIX_BIN=$<TARGET_FILE:frenetix>;FRENETIX_BENCH=$<$<TARGET_EXISTS:frenetix-bench>:$<TARGET_FILE:frenetix-bench>>;FRENETIX_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()

# The package's types: mypy --strict over it, and stubtest comparing _core.pyi with the compiled
# module (what pybind11 makes differently by nature is in stubtest_allowlist.txt).
add_test(NAME Python.types
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
                 ${Python_EXECUTABLE} -m mypy --strict --no-incremental --cache-dir=/dev/null
                 ${PROJECT_BINARY_DIR}/python/crfrenet)
add_test(NAME Python.stubtest
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
                 ${Python_EXECUTABLE} -m mypy.stubtest crfrenet._core
                 --allowlist ${CMAKE_CURRENT_SOURCE_DIR}/stubtest_allowlist.txt)
