#pragma once

#include <Eigen/Dense>
#include <array>

#include "components/sensing/estimation/hull_geometry.hpp"
#include "components/sensing/estimation/robot_estimate.hpp"

// The hull face the robot rests on. From the contact switches: the face of exactly three
// pressed end caps (with more pressed, a leaning robot, the face of pressed ones that faces
// the ground). Without usable switches, from gravity: the face whose outward normal, turned by
// the estimated orientation, points most nearly down, once within the tolerance for settle_s
// (a robot tipping over an edge passes faces it does not rest on).
namespace icosa::components::sensing::estimation {

struct BaseFaceReading {
  int face = -1;
  BaseFaceSource source = BaseFaceSource::none;
  std::array<bool, kEndCaps> node_in_contact{};
  bool leaning = false;
  int gravity_face = -1;  // the settled face by gravity alone, whatever the switches say
};

class BaseFaceDetector {
 public:
  BaseFaceDetector(const HullGeometry& hull, double tolerance_rad, double settle_s);

  // `pressed`: the switches; `switches_usable`: use them (all healthy and enabled).
  BaseFaceReading update(double time_s, const Eigen::Quaterniond& orientation,
                         const std::array<bool, kEndCaps>& pressed, bool switches_usable);

 private:
  int settled_by_gravity(double time_s, const Eigen::Quaterniond& orientation);
  int face_from_switches(const std::array<bool, kEndCaps>& pressed,
                         const Eigen::Quaterniond& orientation) const;

  const HullGeometry* hull_;
  double tolerance_rad_;
  double settle_s_;
  int candidate_ = -1;
  double candidate_since_s_ = 0.0;
};

}  // namespace icosa::components::sensing::estimation
