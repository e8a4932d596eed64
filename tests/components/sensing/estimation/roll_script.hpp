#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "components/sensing/estimation/hull_geometry.hpp"
#include "synthetic_robot.hpp"

// Scripted rigid poses: resting on a face, and flop after flop over the base face's edges,
// each a turn about the edge on the ground until the next face is down.
namespace icosa::components::sensing::estimation::testing {

// The nodes' offsets from the centre of the rigid robot turned by `orientation`.
inline std::vector<Eigen::Vector3d> rigid_levers(const HullGeometry& hull,
                                                 const Eigen::Quaterniond& orientation) {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t n = 0; n < hull.node_count(); ++n)
    out.push_back(orientation * hull.node_from_centre(n));
  return out;
}

// Resting on `face`, turned by yaw about the vertical, the centre above (x, y).
inline Pose resting_pose(const HullGeometry& hull, std::size_t face, double yaw, double x, double y,
                         double radius) {
  const Eigen::Quaterniond down =
      Eigen::Quaterniond::FromTwoVectors(hull.face_normal(face), -Eigen::Vector3d::UnitZ());
  Pose pose;
  pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) * down;
  double lowest = 1e9;
  for (std::size_t n = 0; n < hull.node_count(); ++n) {
    lowest = std::min(lowest, (pose.orientation * hull.node_from_centre(n)).z());
  }
  pose.centre = Eigen::Vector3d(x, y, radius - lowest);
  return pose;
}

struct Flop {
  double start_s = 0.0, end_s = 0.0;
  Pose before;
  Eigen::Vector3d pivot, axis;
  double angle = 0.0;
  int from_face = -1, to_face = -1;
};

struct RollScript {
  std::vector<Flop> flops;
  Pose start;
  Pose at(double t) const {
    Pose pose = start;
    for (const Flop& flop : flops) {
      if (t < flop.start_s) break;
      const double s = std::clamp((t - flop.start_s) / (flop.end_s - flop.start_s), 0.0, 1.0);
      const double eased = 0.5 * (1.0 - std::cos(M_PI * s));
      const Eigen::Quaterniond turn(Eigen::AngleAxisd(eased * flop.angle, flop.axis));
      pose.orientation = (turn * flop.before.orientation).normalized();
      pose.centre = flop.pivot + turn * (flop.before.centre - flop.pivot);
    }
    return pose;
  }
  Trajectory trajectory() const {
    auto self = std::make_shared<RollScript>(*this);
    return [self](double t) { return self->at(t); };
  }
  int face_at(double t) const {
    int face = flops.empty() ? -1 : flops.front().from_face;
    for (const Flop& flop : flops) {
      if (t >= flop.end_s)
        face = flop.to_face;
      else if (t > flop.start_s)
        return -1;
    }
    return face;
  }
};

// `count` flops from `face`, each over the edge that heads most nearly along `heading`
// (world, horizontal), never straight back; rest_s on each face, flop_s per flop.
inline RollScript roll_script(const HullGeometry& hull, std::size_t face, double yaw, double radius,
                              int count, const Eigen::Vector3d& heading, double rest_s = 1.0,
                              double flop_s = 1.5) {
  RollScript script;
  script.start = resting_pose(hull, face, yaw, 0.0, 0.0, radius);
  Pose pose = script.start;
  int current = static_cast<int>(face), previous = -1;
  double t = rest_s;
  for (int k = 0; k < count; ++k) {
    const auto& v = hull.face_nodes(current);
    const auto world = [&](int n) {
      return Eigen::Vector3d(pose.centre + pose.orientation * hull.node_from_centre(n));
    };
    const Eigen::Vector3d centroid = (world(v[0]) + world(v[1]) + world(v[2])) / 3.0;
    double best = -1e9;
    Flop flop;
    for (int e = 0; e < 3; ++e) {
      const int a = v[e], b = v[(e + 1) % 3];
      int next = -1;
      for (std::size_t f = 0; f < hull.face_count(); ++f) {
        const auto& w = hull.face_nodes(f);
        if (static_cast<int>(f) != current && std::count(w.begin(), w.end(), a) &&
            std::count(w.begin(), w.end(), b))
          next = static_cast<int>(f);
      }
      const double score = (0.5 * (world(a) + world(b)) - centroid).normalized().dot(heading);
      if (next < 0 || next == previous || score <= best) continue;
      best = score;
      flop.pivot = world(a);
      flop.axis = (world(b) - world(a)).normalized();
      flop.from_face = current;
      flop.to_face = next;
    }
    const Eigen::Vector3d normal = pose.orientation * hull.face_normal(flop.to_face);
    const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
    flop.angle = std::atan2(flop.axis.dot(normal.cross(down)), normal.dot(down));
    flop.before = pose;
    flop.start_s = t;
    flop.end_s = t + flop_s;
    script.flops.push_back(flop);
    pose = script.at(flop.end_s);
    previous = current;
    current = flop.to_face;
    t = flop.end_s + rest_s;
  }
  return script;
}

}  // namespace icosa::components::sensing::estimation::testing
