#pragma once
// Versions of the libraries the controllers link (for run manifests).
namespace stringnet {
/// GLPK's version string, e.g. "5.0".
const char* glpk_version();
}  // namespace stringnet
