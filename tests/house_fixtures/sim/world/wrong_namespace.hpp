#pragma once
// A fixture for house.NamesFollowFoldersFindsAMismatch: code of sim/world in the layer's
// namespace (the checker must refuse it).
namespace icosa::sim {
struct Misplaced {};
}  // namespace icosa::sim
