# The repository is self-contained: no reference to files outside it, every named file exists.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs.self_contained
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/self_contained.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.self_contained PROPERTIES LABELS "docs")
