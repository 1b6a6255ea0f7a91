# Sweeps, families and their statistics (sandbox/src/sweep.cpp, family.cpp, feasibility.cpp,
# cmd_sweep.cpp). Included from tests/sandbox/CMakeLists.txt.
stringnet_add_test(test_sweep
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.cpp
  LIBS stringnet::sandbox
  LABELS sandbox)

# The command contract through the executable (tests/sandbox/sweep_test.py lists the cases).
foreach(case rows resume abort generate shard bad)
  add_test(NAME sweep.${case}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.py
            --stringnet $<TARGET_FILE:stringnet>
            --family ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/tiny_family.json
            --work ${RUNS}/sweep_${case} ${case})
  set_tests_properties(sweep.${case} PROPERTIES LABELS "sandbox;sweep" TIMEOUT 600
                       SKIP_RETURN_CODE ${STRINGNET_SKIP_RETURN_CODE})
endforeach()
