#pragma once
// Minimum-cost assignment (the Hungarian method with potentials, O(n²·m)): given an n×m cost
// matrix, pair rows with columns one-to-one to minimise the summed cost. Entries above `gate`
// (or +inf) are forbidden: such pairs are never made, and a row or column without an allowed
// partner stays unassigned. Rows and columns may differ in number.
#include <vector>

#include "rhap/core/types.h"

namespace rhap::perception {

// result[i] = the column assigned to row i, or −1. Throws rhap::Error for a NaN cost.
std::vector<int> assign_min_cost(const MatX& cost, double gate);

}  // namespace rhap::perception
