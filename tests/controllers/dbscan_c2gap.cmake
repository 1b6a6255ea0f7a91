# Tests of the multi-swarm algorithms: DBSCAN [C20 §IV-A] and the C2GAP solvers [C20 §IV-B/C].
stringnet_add_test(test_dbscan
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_dbscan.cpp
  LIBS stringnet::controllers
  LABELS controllers)
stringnet_add_test(test_c2gap
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_c2gap.cpp
  LIBS stringnet::controllers
  LABELS controllers)
# The random instances are shared with the assignment benchmark.
target_include_directories(test_c2gap PRIVATE ${PROJECT_SOURCE_DIR}/tests/bench)
# The cell list of the neighbour terms (controllers/include/stringnet/controllers/spatial_grid.hpp).
stringnet_add_test(test_spatial_grid
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_spatial_grid.cpp
  LIBS stringnet::controllers
  LABELS controllers)
