# stringnet::physics: the only library that includes Box2D.
stringnet_library(physics)
# Box2D is public for the barrier-model plug-in header (stringnet/physics/barrier_model.hpp); the
# World's own header (world.hpp) does not include it.
target_link_libraries(stringnet_physics PUBLIC stringnet::model box2d::box2d)
target_compile_definitions(stringnet_physics PRIVATE STRINGNET_BOX2D_VERSION="${box2d_VERSION}")
