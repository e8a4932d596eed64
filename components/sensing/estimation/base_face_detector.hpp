#pragma once

#include <Eigen/Dense>
#include <array>

#include "components/sensing/estimation/hull_geometry.hpp"
#include "components/sensing/estimation/lean_detector.hpp"
#include "components/sensing/estimation/robot_estimate.hpp"

// The hull face the robot rests on. From the contact switches: the face of exactly three end
// caps on the ground (with more for longer than a flop takes, a leaning robot, the face of
// touching ones that faces the ground). A degraded switch is left out: its end cap counts as
// touching when it belongs to the face settled by gravity. Without usable switches, from
// gravity: the face whose outward normal, turned by the estimated orientation, points most
// nearly down, once within the tolerance for settle_s (a robot tipping over an edge passes
// faces it does not rest on).
namespace icosa::components::sensing::estimation {

using EndCapFlags = std::array<bool, kEndCaps>;

struct BaseFaceReading {
  int face = -1;
  BaseFaceSource source = BaseFaceSource::none;
  EndCapFlags node_in_contact{};
  bool leaning = false;
  int gravity_face = -1;        // the settled face by gravity alone, whatever the switches say
  double gravity_face_s = 0.0;  // how long the orientation has pointed that face down
};

class BaseFaceDetector {
 public:
  BaseFaceDetector(const HullGeometry& hull, double tolerance_rad, double settle_s,
                   double lean_after_s = 0.5);

  // `pressed`: the switches; `usable`: which of them to use (healthy and enabled). With none
  // usable, the face is gravity's.
  BaseFaceReading update(double time_s, const Eigen::Quaterniond& orientation,
                         const EndCapFlags& pressed, const EndCapFlags& usable);
  // All switches usable, or none.
  BaseFaceReading update(double time_s, const Eigen::Quaterniond& orientation,
                         const EndCapFlags& pressed, bool switches_usable);

 private:
  int settled_by_gravity(double time_s, const Eigen::Quaterniond& orientation);
  void fill_in_from_gravity(BaseFaceReading& out, int touching) const;
  int face_from_contacts(const EndCapFlags& touching, bool leaning,
                         const Eigen::Quaterniond& orientation) const;

  const HullGeometry* hull_;
  double tolerance_rad_;
  double settle_s_;
  LeanDetector lean_;
  int candidate_ = -1;
  double candidate_since_s_ = 0.0;
};

}  // namespace icosa::components::sensing::estimation
