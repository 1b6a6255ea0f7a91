# Controller tests, one .cmake per area.
include(${CMAKE_CURRENT_SOURCE_DIR}/dbscan_c2gap.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/herding.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/attacker.cmake)
