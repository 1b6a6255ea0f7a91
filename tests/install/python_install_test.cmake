# ctest install.python: installs the build into a fresh prefix, then imports the installed
# package (not the build tree's) with the module's interpreter and steps a scenario.
#   cmake -DBUILD=... -DWORK=... -DPYTHON=... -DSITE=lib/python3.X/dist-packages -DSCENARIO=... -P ...
set(prefix ${WORK}/prefix)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix} RESULT_VARIABLE rc
                OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
set(code "import stringnet; assert stringnet.__file__.startswith('${prefix}/${SITE}/stringnet/'), stringnet.__file__; sim = stringnet.Simulation(stringnet.load_scenario('${SCENARIO}')); sim.step(10); print(stringnet.__file__, sim.time)")
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${SITE} ${PYTHON} -c "${code}"
                WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed package does not import (${rc})")
endif()
