# The Python module's pytest tests (Debian's python3-pytest), one ctest entry per file so that
# ctest -j runs them side by side. The package is taken from this build tree (build/python).
set(frenetix_pytest_files test_plan.py test_check.py test_errors.py test_evaluator.py
    test_threads.py test_simulate.py test_readme.py)
foreach(f IN LISTS frenetix_pytest_files)
  get_filename_component(stem ${f} NAME_WE)
  add_test(NAME Python.${stem}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  set_tests_properties(Python.${stem} PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FRENETIX_BIN=$<TARGET_FILE:frenetix>;FRENETIX_BENCH=$<$<TARGET_EXISTS:frenetix-bench>:$<TARGET_FILE:frenetix-bench>>;FRENETIX_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
