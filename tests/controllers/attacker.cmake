# The attacker swarm model (controllers/attacker_swarm.hpp): included from
# tests/controllers/CMakeLists.txt.
stringnet_add_test(test_attacker_swarm
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_attacker_swarm.cpp
  LIBS stringnet::controllers
  LABELS controllers)
# The adaptive attackers (controllers/attacker_adaptive.hpp).
stringnet_add_test(test_attacker_adaptive
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_attacker_adaptive.cpp
  LIBS stringnet::controllers
  LABELS controllers)
# The thread pool of the attacker control's loops (controllers/parallel_for.hpp).
stringnet_add_test(test_parallel_for
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_parallel_for.cpp
  LIBS stringnet::controllers
  LABELS controllers)
