#include "stringnet/controllers/versions.hpp"

#include <glpk.h>

namespace stringnet {
const char* glpk_version() { return glp_version(); }
}  // namespace stringnet
