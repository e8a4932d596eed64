#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "coordination/locomotion/flop_roll/flop_roll_controller.hpp"
#include "coordination/locomotion/flop_roll/model_symmetry.hpp"
#include "sim/geometry/icosahedron.hpp"
#include "sim/model/tensegrity_model.hpp"

// The last metres to a goal. Flopping over the side that faces the goal (flop_state_toward)
// is what the policy learned, and far from the goal it is the fastest way there; near it, it
// circles: each flop moves the centre about half a metre, in one of only two or three
// directions, the goal's bearing swings after every flop, and a robot told to stop as it
// passes the goal rolls on with its momentum. The dissertation's policy can only flop over a
// side of its base, so the approach only chooses which side, and when to stop:
// - on every landing outside the tolerance, the first flop of the sequence of flops (up to
//   `depth`) that ends nearest the goal, each landing predicted by tipping the rigid hull
//   over the side's edge (re-planned on every landing, so a deforming robot that lands off
//   its prediction is corrected on the next);
// - on a landing within the tolerance, it holds its motors where they are until it has
//   settled; settled within the tolerance it has arrived, settled outside it approaches again.
namespace icosa::coordination::locomotion::flop_roll {

// Where the rigid hull is: the model frame turned into the world (w, x, y, z) and its origin
// (the model's centre) in the world.
struct HullPose {
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};
  sim::geometry::Vec3 centre_m;
};

// One flop the base face allows (never over the open side of an isosceles face) and where the
// rigid hull lands after it: tipped about the side's edge until the neighbouring face across
// it lies flat.
struct FlopLanding {
  FlopState state;  // the side (a, b) and the base's third node
  int face = -1;    // the face it lands on
  HullPose pose;
};
std::vector<FlopLanding> flop_landings(const sim::model::TensegrityModel& model, int face,
                                       const HullPose& pose);

struct ApproachChoice {
  FlopState state;
  double predicted_distance_m = 0.0;  // of the sequence's nearest landing from the goal
  int flops = 0;                      // flops in that sequence until its nearest landing
};

// The flop to make on `face` at `pose` toward `goal_m` (horizontal): the first of the sequence
// of up to `depth` flops whose landing comes nearest the goal, fewer flops first among those
// within `tolerance_m` of it.
ApproachChoice approach_flop(const sim::model::TensegrityModel& model, int face,
                             const HullPose& pose, const sim::geometry::Vec3& goal_m,
                             double tolerance_m, int depth = 4);

// What a robot that stops commands: its motors held where their encoders say they are
// (now.rest_lengths_m), or, without encoders, the model's rest shape.
std::vector<double> hold_targets(const sim::model::TensegrityModel& model,
                                 const FlopRollSensing& now);

// The approach as a robot runs it, one instant at a time (FlopRollDriver runs it near the last
// waypoint of a route).
class FinalApproach {
 public:
  explicit FinalApproach(std::shared_ptr<const PooledFlopPolicy> policy);

  // A new approach.
  void restart();
  // The targets for this instant; nullopt until the first landing (the flop under way goes
  // on). `face` is the face the robot rests on now (-1 mid-flop).
  std::optional<std::vector<double>> update(const FlopRollSensing& now, int face, double time_s,
                                            const sim::geometry::Vec3& goal_m, double tolerance_m);
  bool arrived() const { return phase_ == Phase::arrived; }
  // Holding still to see where it settles (or arrived).
  bool holding() const { return phase_ != Phase::rolling; }
  // Flops chosen so far.
  std::size_t flops() const { return flops_; }

 private:
  enum class Phase { rolling, settling, arrived };
  void settle(const FlopRollSensing& now, double time_s);
  bool settled(const FlopRollSensing& now, double time_s);
  void plan(const FlopRollSensing& now, int face, const sim::geometry::Vec3& goal_m,
            double tolerance_m);

  std::shared_ptr<const PooledFlopPolicy> policy_;
  Phase phase_ = Phase::rolling;
  int face_ = -1;  // the face of the last landing
  std::size_t flops_ = 0;
  std::vector<double> targets_;  // what it commands: the flop's, or the hold
  // Settling: since when, and the quiet window (where the centre was when it last moved).
  double settle_start_s_ = 0.0, still_since_s_ = 0.0;
  sim::geometry::Vec3 still_at_;
};

}  // namespace icosa::coordination::locomotion::flop_roll
