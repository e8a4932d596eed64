#pragma once

#include <array>
#include <vector>

#include "sim/geometry/icosahedron.hpp"

namespace icosa::components::sensing::headless {

// One instant of an estimate beside the truth.
struct AccuracySample {
  double time_s = 0.0;
  bool settled = false;          // the truth rested on one face for the settle time
  bool base_face_right = false;  // (settled samples) the estimate names that face
  double orientation_error_rad = 0.0;
  double position_error_m = 0.0;  // horizontal
  double rolled_m = 0.0;          // horizontal path of the truth's centre so far
  sim::geometry::Vec3 true_position_m, estimated_position_m;
};

// How well an estimate followed the truth over a run (docs/results.md, "Sensing").
struct EstimationAccuracy {
  long samples = 0, settled_samples = 0, base_face_right = 0;
  double orientation_rms_deg = 0.0, orientation_max_deg = 0.0;
  double position_rms_m = 0.0, position_end_error_m = 0.0;
  double rolled_m = 0.0;  // horizontal path of the truth's centre
  // The end error over the distance rolled (0 when it did not roll).
  double drift_fraction() const { return rolled_m > 0.0 ? position_end_error_m / rolled_m : 0.0; }
  double base_face_right_fraction() const {
    return settled_samples ? static_cast<double>(base_face_right) / settled_samples : 1.0;
  }
};

// Folds samples into their accuracy (an empty run: all zero).
EstimationAccuracy accuracy_of(const std::vector<AccuracySample>& samples);
// Several runs as one (samples pooled; end errors and distances summed, so the drift is their
// ratio).
EstimationAccuracy pooled(const std::vector<EstimationAccuracy>& runs);

}  // namespace icosa::components::sensing::headless
