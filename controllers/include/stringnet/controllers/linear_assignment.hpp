#pragma once
// The linear assignment problem: one Hungarian method for the gathering's defender-to-slot
// assignment and the C2GAP's every-swarm-of-one case.
#include <vector>

namespace stringnet {

/// Minimum-cost perfect assignment of an n×n cost matrix (Hungarian method with potentials,
/// O(n³)). Returns col_of_row. Entries may be +∞ for forbidden pairs as long as a finite perfect
/// assignment exists.
std::vector<int> hungarian(const std::vector<std::vector<double>>& cost);

}  // namespace stringnet
