# The installed package: `cmake --install` into a temporary prefix, then a consumer project
# outside the tree built against it (find_package and pkg-config) and run. Not in a sanitizer
# build (its instrumented libraries need the consumer built with the same runtime): the Release
# suite of scripts/test runs it.
if(NOT STRINGNET_SANITIZE)
add_test(NAME install.consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
          -DSCENARIO=${PROJECT_SOURCE_DIR}/assets/scenarios/reference_8v6.json
          -DCXX=${CMAKE_CXX_COMPILER} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS "install;slow" TIMEOUT 600)
endif()

# The Python package: `cmake --install` puts it in PREFIX/STRINGNET_PYTHON_INSTALL_DIR.
if(STRINGNET_PYTHON)
  add_test(NAME install.python
    COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work-py
            -DPYTHON=${Python3_EXECUTABLE} -DSITE=${STRINGNET_PYTHON_INSTALL_DIR}
            -DSCENARIO=${PROJECT_SOURCE_DIR}/assets/scenarios/reference_8v6.json
            -P ${CMAKE_CURRENT_SOURCE_DIR}/python_install_test.cmake)
  set_tests_properties(install.python PROPERTIES LABELS "install;python" TIMEOUT 300)
endif()
