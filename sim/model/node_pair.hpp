#pragma once

#include <algorithm>
#include <utility>

namespace icosa::sim::model {

// The two nodes a rod or a muscle joins, smaller index first: the same pair whichever end
// the model names first (for sets and maps of members).
inline std::pair<int, int> node_pair(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

}  // namespace icosa::sim::model
