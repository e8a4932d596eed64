#include "components/sensing/estimation/base_face_detector.hpp"

#include <algorithm>
#include <cmath>

namespace icosa::components::sensing::estimation {

BaseFaceDetector::BaseFaceDetector(const HullGeometry& hull, double tolerance_rad, double settle_s,
                                   double lean_after_s)
    : hull_(&hull), tolerance_rad_(tolerance_rad), settle_s_(settle_s), lean_(lean_after_s) {}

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

int BaseFaceDetector::face_from_contacts(const EndCapFlags& touching, bool leaning,
                                         const Eigen::Quaterniond& orientation) const {
  std::array<int, 3> nodes{};
  int count = 0;
  for (std::size_t n = 0; n < hull_->node_count() && n < kEndCaps; ++n) {
    if (!touching[n]) continue;
    if (count < 3) nodes[count] = static_cast<int>(n);
    ++count;
  }
  if (count == 3) return hull_->face_of(nodes);
  if (count < 3 || !leaning) return -1;  // more than three, briefly: landing mid-flop
  // Leaning: of the faces whose three end caps touch, the one facing the ground.
  int best = -1;
  double lowest = -std::cos(tolerance_rad_);
  for (std::size_t f = 0; f < hull_->face_count(); ++f) {
    const auto& v = hull_->face_nodes(f);
    if (!touching[v[0]] || !touching[v[1]] || !touching[v[2]]) continue;
    const double z = (orientation * hull_->face_normal(f)).z();
    if (z < lowest) {
      lowest = z;
      best = static_cast<int>(f);
    }
  }
  return best;
}

void BaseFaceDetector::fill_in_from_gravity(BaseFaceReading& out, int touching) const {
  // The switches name no face, but two of gravity's settled face press and at most one other
  // does: its third switch missed a light contact (or is stuck released), or one other touches
  // an obstacle (or is stuck pressed). The face is gravity's, its end caps the contacts.
  const auto& nodes = hull_->face_nodes(out.gravity_face);
  const int on = static_cast<int>(
      std::count_if(nodes.begin(), nodes.end(), [&](int n) { return out.node_in_contact[n]; }));
  if (on < 2 || touching - on > 1) return;
  out.face = out.gravity_face;
  out.source = BaseFaceSource::gravity;
  out.node_in_contact = EndCapFlags{};
  for (int n : nodes) out.node_in_contact[n] = true;
}

BaseFaceReading BaseFaceDetector::update(double time_s, const Eigen::Quaterniond& orientation,
                                         const EndCapFlags& pressed, const EndCapFlags& usable) {
  BaseFaceReading out;
  out.gravity_face = settled_by_gravity(time_s, orientation);
  out.gravity_face_s = out.gravity_face >= 0 ? time_s - candidate_since_s_ : 0.0;
  EndCapFlags by_gravity{};
  if (out.gravity_face >= 0) {
    for (int n : hull_->face_nodes(out.gravity_face)) by_gravity[n] = true;
  }
  if (std::none_of(usable.begin(), usable.end(), [](bool u) { return u; })) {
    out.face = out.gravity_face;
    out.source = out.face >= 0 ? BaseFaceSource::gravity : BaseFaceSource::none;
    out.node_in_contact = by_gravity;
    lean_.update(time_s, 0);
    return out;
  }
  // A degraded switch says nothing: its end cap touches when gravity's face holds it.
  for (std::size_t n = 0; n < kEndCaps; ++n)
    out.node_in_contact[n] = usable[n] ? pressed[n] : by_gravity[n];
  const int touching =
      static_cast<int>(std::count(out.node_in_contact.begin(), out.node_in_contact.end(), true));
  out.leaning = lean_.update(time_s, touching);
  out.face = face_from_contacts(out.node_in_contact, out.leaning, orientation);
  out.source = out.face >= 0 ? BaseFaceSource::contacts : BaseFaceSource::none;
  if (out.face < 0 && out.gravity_face >= 0) fill_in_from_gravity(out, touching);
  return out;
}

BaseFaceReading BaseFaceDetector::update(double time_s, const Eigen::Quaterniond& orientation,
                                         const EndCapFlags& pressed, bool switches_usable) {
  EndCapFlags usable{};
  usable.fill(switches_usable);
  return update(time_s, orientation, pressed, usable);
}

}  // namespace icosa::components::sensing::estimation
