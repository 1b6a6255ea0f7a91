# Small programs on the public API; each also runs as a CTest smoke test. The four "how to add"
# examples of docs/architecture.md: custom_controller (a controller registered by name),
# custom_solver (an assignment solver registered by name), custom_barrier (a barrier model
# registered by name), custom_output (an output sink).
function(stringnet_add_example name)
  cmake_parse_arguments(E "" "" "LIBS;ARGS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${E_LIBS})
  target_compile_definitions(${name} PRIVATE STRINGNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE -UNDEBUG)  # the smoke tests keep their assertions
  stringnet_warnings(${name})
  add_test(NAME example.${name} COMMAND ${name} ${E_ARGS})
  set_tests_properties(example.${name} PROPERTIES LABELS "example;smoke")
endfunction()

stringnet_add_example(barrier_lab LIBS stringnet::sandbox)
stringnet_add_example(single_swarm LIBS stringnet::sandbox)
stringnet_add_example(custom_controller LIBS stringnet::sandbox)
stringnet_add_example(custom_solver LIBS stringnet::sandbox)
stringnet_add_example(custom_barrier LIBS stringnet::sandbox)
stringnet_add_example(custom_output LIBS stringnet::sandbox
  ARGS ${PROJECT_SOURCE_DIR}/assets/scenarios/reference_8v6.json 30
       ${PROJECT_BINARY_DIR}/test-runs/custom_output)

# The Python examples (docs/python.md), short runs, under the interpreter the module is built for.
if(STRINGNET_PYTHON)
  add_test(NAME example.python_paper_plot
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/paper_plot.py 20
                   ${PROJECT_BINARY_DIR}/test-runs/python_paper_plot)
  add_test(NAME example.python_random_attackers
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/random_attackers.py 1 20)
  set_tests_properties(example.python_paper_plot example.python_random_attackers PROPERTIES
    LABELS "example;smoke;python" ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()
