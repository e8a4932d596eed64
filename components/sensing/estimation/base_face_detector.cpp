#include "components/sensing/estimation/base_face_detector.hpp"

#include <algorithm>

namespace icosa::components::sensing::estimation {

BaseFaceDetector::BaseFaceDetector(const HullGeometry& hull, double tolerance_rad, double settle_s)
    : hull_(&hull), tolerance_rad_(tolerance_rad), settle_s_(settle_s) {}

int BaseFaceDetector::settled_by_gravity(double time_s, const Eigen::Quaterniond& orientation) {
  const auto [face, angle] = hull_->lowest_face(orientation);
  if (angle > tolerance_rad_) {
    candidate_ = -1;
    return -1;
  }
  if (face != candidate_) {
    candidate_ = face;
    candidate_since_s_ = time_s;
  }
  return time_s - candidate_since_s_ >= settle_s_ - 1e-9 ? face : -1;
}

int BaseFaceDetector::face_from_switches(const std::array<bool, kEndCaps>& pressed,
                                         const Eigen::Quaterniond& orientation) const {
  std::array<int, 3> nodes{};
  int count = 0;
  for (std::size_t n = 0; n < hull_->node_count() && n < kEndCaps; ++n) {
    if (!pressed[n]) continue;
    if (count < 3) nodes[count] = static_cast<int>(n);
    ++count;
  }
  if (count == 3) return hull_->face_of(nodes);
  if (count < 3) return -1;
  // Leaning: of the faces whose three end caps are pressed, the one facing the ground.
  int best = -1;
  double lowest = -std::cos(tolerance_rad_);
  for (std::size_t f = 0; f < hull_->face_count(); ++f) {
    const auto& v = hull_->face_nodes(f);
    if (!pressed[v[0]] || !pressed[v[1]] || !pressed[v[2]]) continue;
    const double z = (orientation * hull_->face_normal(f)).z();
    if (z < lowest) {
      lowest = z;
      best = static_cast<int>(f);
    }
  }
  return best;
}

BaseFaceReading BaseFaceDetector::update(double time_s, const Eigen::Quaterniond& orientation,
                                         const std::array<bool, kEndCaps>& pressed,
                                         bool switches_usable) {
  BaseFaceReading out;
  out.gravity_face = settled_by_gravity(time_s, orientation);
  if (switches_usable) {
    out.face = face_from_switches(pressed, orientation);
    out.source = out.face >= 0 ? BaseFaceSource::contacts : BaseFaceSource::none;
    out.node_in_contact = pressed;
    out.leaning = std::count(pressed.begin(), pressed.end(), true) > 3;
    return out;
  }
  out.face = out.gravity_face;
  out.source = out.face >= 0 ? BaseFaceSource::gravity : BaseFaceSource::none;
  if (out.face >= 0) {
    for (int n : hull_->face_nodes(out.face)) out.node_in_contact[n] = true;
  }
  return out;
}

}  // namespace icosa::components::sensing::estimation
