# Whole-scenario speed: simulated seconds per wall second, headless.
add_executable(scenario_bench ${CMAKE_CURRENT_LIST_DIR}/scenario_bench.cpp)
target_link_libraries(scenario_bench PRIVATE stringnet::sandbox)
target_compile_definitions(scenario_bench PRIVATE STRINGNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
stringnet_warnings(scenario_bench)
