# render_bench: frames per second at 1280×720 with 4× MSAA, PNG writing included, and the PNG
# encoder against libpng's defaults on the same frames. Figures: docs/benchmarks.md "Rendering".
add_executable(render_bench ${CMAKE_CURRENT_LIST_DIR}/render_bench.cpp)
target_link_libraries(render_bench PRIVATE stringnet::render)
target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
target_compile_definitions(render_bench PRIVATE STRINGNET_BINARY_DIR="${PROJECT_BINARY_DIR}")
stringnet_warnings(render_bench)

# compare_bench: `stringnet compare` on a run's frames (byte-identical and fully decoded).
# Figures: docs/benchmarks.md "Comparing frames".
add_executable(compare_bench ${CMAKE_CURRENT_LIST_DIR}/compare_bench.cpp)
target_link_libraries(compare_bench PRIVATE stringnet::render)
target_compile_definitions(compare_bench PRIVATE STRINGNET_BINARY_DIR="${PROJECT_BINARY_DIR}")
stringnet_warnings(compare_bench)
