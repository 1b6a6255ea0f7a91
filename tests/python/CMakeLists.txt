# The Python tests (pytest under Debian's python3, docs/python.md). Each file is one CTest test;
# it is reported as skipped (exit 77) when the module is not built, pytest is missing, or a test in
# it was skipped (no OSMesa, no matplotlib) and none failed (run_pytest.sh, conftest.py).
set(python_tests test_simulation test_controls test_render test_errors test_env)
foreach(t ${python_tests})
  add_test(NAME python.${t}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.sh
                   "${Python3_EXECUTABLE}" ${PROJECT_BINARY_DIR}/python
                   ${CMAKE_CURRENT_SOURCE_DIR}/${t}.py)
  set_tests_properties(python.${t} PROPERTIES
    LABELS python SKIP_RETURN_CODE ${STRINGNET_SKIP_RETURN_CODE}
    ENVIRONMENT "STRINGNET_BIN=${PROJECT_BINARY_DIR}/stringnet;STRINGNET_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
