# Benchmarks: their own targets, never timed unit tests. Results go in docs/benchmarks.md.
# Each area keeps its benchmarks in <area>.cmake beside this file.
include(${CMAKE_CURRENT_SOURCE_DIR}/physics.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/controllers.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/render.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sandbox.cmake)
