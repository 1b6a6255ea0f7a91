# stringnet::physics: the only library that includes Box2D.
stringnet_library(physics)
target_link_libraries(stringnet_physics PUBLIC stringnet::model PRIVATE box2d::box2d)
target_compile_definitions(stringnet_physics PRIVATE STRINGNET_BOX2D_VERSION="${box2d_VERSION}")
