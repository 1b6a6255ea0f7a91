# Controller tests, one .cmake per area (each optional while its owner writes it).
include(${CMAKE_CURRENT_SOURCE_DIR}/dbscan_c2gap.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/herding.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/attacker.cmake OPTIONAL)
