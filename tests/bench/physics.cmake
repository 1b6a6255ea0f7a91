# physics_bench: World::step against a bare Box2D loop with the same discs (docs/benchmarks.md).
add_executable(physics_bench ${CMAKE_CURRENT_LIST_DIR}/physics_bench.cpp)
target_link_libraries(physics_bench PRIVATE stringnet::physics box2d::box2d)
stringnet_warnings(physics_bench)
