#include "components/sensing/headless/estimation_accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace icosa::components::sensing::headless {

EstimationAccuracy accuracy_of(const std::vector<AccuracySample>& samples) {
  EstimationAccuracy out;
  double orientation_sq = 0.0, position_sq = 0.0;
  for (const AccuracySample& s : samples) {
    ++out.samples;
    if (s.settled) {
      ++out.settled_samples;
      if (s.base_face_right) ++out.base_face_right;
    }
    orientation_sq += s.orientation_error_rad * s.orientation_error_rad;
    out.orientation_max_deg =
        std::max(out.orientation_max_deg, s.orientation_error_rad * 180.0 / std::numbers::pi);
    position_sq += s.position_error_m * s.position_error_m;
  }
  if (samples.empty()) return out;
  const double n = static_cast<double>(samples.size());
  out.orientation_rms_deg = std::sqrt(orientation_sq / n) * 180.0 / std::numbers::pi;
  out.position_rms_m = std::sqrt(position_sq / n);
  out.position_end_error_m = samples.back().position_error_m;
  out.rolled_m = samples.back().rolled_m;
  return out;
}

EstimationAccuracy pooled(const std::vector<EstimationAccuracy>& runs) {
  EstimationAccuracy out;
  double orientation_sq = 0.0, position_sq = 0.0;
  for (const EstimationAccuracy& r : runs) {
    out.samples += r.samples;
    out.settled_samples += r.settled_samples;
    out.base_face_right += r.base_face_right;
    orientation_sq += r.orientation_rms_deg * r.orientation_rms_deg * r.samples;
    position_sq += r.position_rms_m * r.position_rms_m * r.samples;
    out.orientation_max_deg = std::max(out.orientation_max_deg, r.orientation_max_deg);
    out.position_end_error_m += r.position_end_error_m;
    out.rolled_m += r.rolled_m;
  }
  if (out.samples == 0) return out;
  out.orientation_rms_deg = std::sqrt(orientation_sq / out.samples);
  out.position_rms_m = std::sqrt(position_sq / out.samples);
  return out;
}

}  // namespace icosa::components::sensing::headless
