#include "stringnet/physics/world.hpp"

namespace stringnet::physics {

// The version of the Box2D package found by CMake (box2dConfigVersion.cmake). The library's own
// b2_version variable is not used: the 2.4.1 release still reports {2, 4, 0} there.
const char* box2d_version() { return STRINGNET_BOX2D_VERSION; }

}  // namespace stringnet::physics
