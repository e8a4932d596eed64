#include "coordination/locomotion/flop_roll/final_approach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "coordination/locomotion/flop_roll/flop_state.hpp"
#include "sim/geometry/quaternion.hpp"
#include "sim/geometry/vec3_math.hpp"

namespace icosa::coordination::locomotion::flop_roll {
namespace {

using sim::geometry::Vec3;

bool has_node(const sim::model::HullFace& face, int node) {
  return face.nodes[0] == node || face.nodes[1] == node || face.nodes[2] == node;
}

// The hull face other than `face` with nodes a and b.
int face_across(const sim::model::TensegrityModel& model, int face, int a, int b) {
  for (std::size_t f = 0; f < model.hull_faces.size(); ++f) {
    const auto& other = model.hull_faces[f];
    if (static_cast<int>(f) != face && has_node(other, a) && has_node(other, b)) {
      return static_cast<int>(f);
    }
  }
  throw std::logic_error("flop landings: no hull face across nodes " + std::to_string(a) + ", " +
                         std::to_string(b));
}

struct Best {
  double distance_m = std::numeric_limits<double>::infinity();
  int flops = std::numeric_limits<int>::max();
  // Whether (distance, flops) beats this: within the tolerance fewer flops win, otherwise
  // the nearer landing.
  bool beaten_by(double distance, int flops_used, double tolerance) const {
    const bool in = distance <= tolerance, best_in = distance_m <= tolerance;
    if (in != best_in) return in;
    if (in) return flops_used < flops || (flops_used == flops && distance < distance_m);
    return distance < distance_m;
  }
};

// The best (distance, flops) over sequences of up to `depth` more flops from a landing.
void search(const sim::model::TensegrityModel& model, int face, const HullPose& pose,
            const Vec3& goal, double tolerance, int flops, int depth, Best& best) {
  const double here = sim::geometry::horizontal_distance(pose.centre_m, goal);
  if (best.beaten_by(here, flops, tolerance)) best = Best{here, flops};
  if (depth == 0 || here <= tolerance) return;
  for (const FlopLanding& next : flop_landings(model, face, pose)) {
    search(model, next.face, next.pose, goal, tolerance, flops + 1, depth - 1, best);
  }
}

}  // namespace

std::vector<FlopLanding> flop_landings(const sim::model::TensegrityModel& model, int face,
                                       const HullPose& pose) {
  const auto& v = model.hull_faces.at(static_cast<std::size_t>(face)).nodes;
  std::vector<FlopLanding> out;
  for (int k = 0; k < 3; ++k) {
    const int a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
    if (!joined_by_muscle(model, a, b)) continue;  // the open side of an isosceles face
    FlopLanding landing{FlopState{a, b, c}, face_across(model, face, a, b), {}};
    // Tip about the edge: the turn that lays the next face's outward normal straight down
    // turns about the shared edge (both normals are perpendicular to it).
    const Vec3 normal =
        sim::geometry::rotate(pose.orientation, hull_face_normal(model, landing.face));
    const auto tip = sim::geometry::rotation_between(normal, Vec3{0.0, 0.0, -1.0});
    const Vec3 pivot = pose.centre_m + sim::geometry::rotate(pose.orientation, model.nodes[a]);
    landing.pose.orientation = sim::geometry::multiply(tip, pose.orientation);
    landing.pose.centre_m = pivot + sim::geometry::rotate(tip, pose.centre_m - pivot);
    out.push_back(landing);
  }
  return out;
}

ApproachChoice approach_flop(const sim::model::TensegrityModel& model, int face,
                             const HullPose& pose, const Vec3& goal_m, double tolerance_m,
                             int depth) {
  if (depth < 1) throw std::invalid_argument("final approach: depth must be at least 1");
  std::optional<ApproachChoice> choice;
  Best overall;
  for (const FlopLanding& first : flop_landings(model, face, pose)) {
    Best best;
    search(model, first.face, first.pose, goal_m, tolerance_m, 1, depth - 1, best);
    if (!choice || overall.beaten_by(best.distance_m, best.flops, tolerance_m)) {
      overall = best;
      choice = ApproachChoice{first.state, best.distance_m, best.flops};
    }
  }
  return *choice;
}

namespace {

// Settled: the centre has stayed within kStillM for kQuietS, or kMaxSettleS have passed (a
// robot that rocks gently is not waited for forever).
constexpr double kStillM = 0.02;
constexpr double kQuietS = 0.3;
constexpr double kMaxSettleS = 3.0;

// The face the robot rests on for planning: the contacts' face, or else the face turned most
// nearly straight down.
int resting_face(const sim::model::TensegrityModel& model, int face,
                 const std::array<double, 4>& orientation) {
  if (face >= 0) return face;
  int best = 0;
  double lowest = 2.0;
  for (std::size_t f = 0; f < model.hull_faces.size(); ++f) {
    const double z =
        sim::geometry::rotate(orientation, hull_face_normal(model, static_cast<int>(f))).z;
    if (z < lowest) {
      lowest = z;
      best = static_cast<int>(f);
    }
  }
  return best;
}

}  // namespace

FinalApproach::FinalApproach(std::shared_ptr<const PooledFlopPolicy> policy)
    : policy_(std::move(policy)) {
  if (!policy_) throw std::invalid_argument("final approach: no policy");
}

void FinalApproach::restart() {
  phase_ = Phase::rolling;
  face_ = -1;
  flops_ = 0;
  targets_.clear();
}

std::vector<double> hold_targets(const sim::model::TensegrityModel& model,
                                 const FlopRollSensing& now) {
  if (now.rest_lengths_m.size() == model.muscles.size()) return now.rest_lengths_m;
  std::vector<double> rest;  // no encoders: the rest shape
  for (const auto& muscle : model.muscles) rest.push_back(muscle.rest_length_m);
  return rest;
}

void FinalApproach::settle(const FlopRollSensing& now, double time_s) {
  phase_ = Phase::settling;
  settle_start_s_ = still_since_s_ = time_s;
  still_at_ = now.position_m;
  targets_ = hold_targets(policy_->model(), now);
}

bool FinalApproach::settled(const FlopRollSensing& now, double time_s) {
  const Vec3 moved = now.position_m - still_at_;
  if (norm(moved) > kStillM) {
    still_at_ = now.position_m;
    still_since_s_ = time_s;
  }
  return time_s - still_since_s_ >= kQuietS || time_s - settle_start_s_ >= kMaxSettleS;
}

void FinalApproach::plan(const FlopRollSensing& now, int face, const Vec3& goal_m,
                         double tolerance_m) {
  const ApproachChoice choice = approach_flop(
      policy_->model(), face, HullPose{now.orientation, now.position_m}, goal_m, tolerance_m);
  targets_ = policy_->targets(choice.state);
  ++flops_;
}

std::optional<std::vector<double>> FinalApproach::update(const FlopRollSensing& now, int face,
                                                         double time_s, const Vec3& goal_m,
                                                         double tolerance_m) {
  const bool within = sim::geometry::horizontal_distance(now.position_m, goal_m) <= tolerance_m;
  if (phase_ == Phase::rolling && face >= 0 && face != face_) {
    face_ = face;  // landed: stop within the tolerance, otherwise the next flop
    if (within) {
      settle(now, time_s);
    } else {
      plan(now, face, goal_m, tolerance_m);
    }
  } else if (phase_ == Phase::settling && settled(now, time_s)) {
    if (within) {
      phase_ = Phase::arrived;
    } else {  // it settled outside: approach again from where it lies
      phase_ = Phase::rolling;
      face_ = resting_face(policy_->model(), face, now.orientation);
      plan(now, face_, goal_m, tolerance_m);
    }
  }
  if (targets_.empty()) return std::nullopt;
  return targets_;
}

}  // namespace icosa::coordination::locomotion::flop_roll
