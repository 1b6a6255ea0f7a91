#include <box2d/b2_common.h>

#include <cstdio>

#include "stringnet/physics/world.hpp"

namespace stringnet::physics {

const char* box2d_version() {
  static char text[32] = {};
  if (text[0] == 0)
    std::snprintf(text, sizeof text, "%d.%d.%d", b2_version.major, b2_version.minor,
                  b2_version.revision);
  return text;
}

}  // namespace stringnet::physics
