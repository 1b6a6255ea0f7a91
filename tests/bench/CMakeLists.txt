# Benchmarks: their own targets, never timed unit tests. Results go in docs/benchmarks.md.
# Each area keeps its benchmarks in <area>.cmake beside this file.
foreach(area physics controllers render sandbox)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake OPTIONAL)
endforeach()
