// The Simbody side of the world. Simbody types stay in this file.
#include "sim/world/world.hpp"

#include "sim/geometry/vec3_math.hpp"
#include "sim/model/rod_inertia.hpp"
#include "sim/world/body_orientation.hpp"
#include "sim/world/capsule_contact.hpp"
#include "sim/world/step_pool.hpp"
#include "sim/world/stick_slip_friction.hpp"

#include <Simbody.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>
#include <stdexcept>
#include <thread>

namespace icosa::sim {
namespace {

SimTK::Vec3 to_simtk(const Vec3& v) { return {v.x, v.y, v.z}; }
Vec3 from_simtk(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

// Where a rod end sits: body `rod`, at `station` in the rod's frame.
struct NodeAttachment {
  int rod = -1;
  SimTK::Vec3 station;
};

// Where a rod is and how it moves, in plain vectors: what robot-robot
// contact needs of every rod at the start of a step.
struct RodKinematics {
  Vec3 a, b;  // the rod's ends (its axis)
  Vec3 centre;
  Vec3 velocity;          // of the centre
  Vec3 angular_velocity;  // Ground frame
  double half_length = 0.0;
  double radius = 0.0;
};

Vec3 point_velocity(const RodKinematics& rod, const Vec3& point) {
  return rod.velocity + cross(rod.angular_velocity, point - rod.centre);
}

// Mutable per-robot data the custom force reads (rest lengths, external
// pushes, friction anchors) and writes (tensions and contacts of the last
// evaluation). Terrain contact slots: one per rod end (node n: slot n), then
// one per rod shaft (rod k: slot nodes + k).
struct RobotRuntime {
  std::vector<double> rest_lengths_m;
  std::vector<double> targets_m;
  std::vector<bool> enabled;
  std::vector<double> reel_speed_m_s;  // last step's rest-length change rate
  std::vector<double> noise;           // per muscle: the motor speed is (1 + noise) times
  bool infeasible = false;
  SimTK::Vec3 external_force_n{0.0};
  // Friction anchors in force this step, and which material point of its
  // rod (rod frame) each holds.
  std::vector<FrictionAnchor> anchors;
  std::vector<SimTK::Vec3> anchor_station_m;
  // Pushes from other robots' rods (torque about the rod centre, force; in
  // Ground), from the state at the start of the step.
  std::vector<SimTK::SpatialVec> robot_contact_forces;
  int robot_contacts = 0;
  // Written by every force evaluation:
  mutable std::vector<double> tensions_n;
  mutable std::vector<double> lengths_m;
  mutable std::vector<double> contact_force_n;  // per slot
  mutable std::vector<double> penetration_m;    // per slot
  mutable std::vector<bool> slipping;           // per slot
  mutable std::vector<bool> on_obstacle;        // per slot: the contact is an obstacle's
  mutable std::vector<FrictionAnchor> next_anchors;
  mutable std::vector<SimTK::Vec3> next_anchor_station_m;
  mutable int rod_contacts = 0;           // pairs of this robot's rods touching
  mutable double contact_energy_j = 0.0;  // normal and friction springs, rod-rod springs

  void commit_anchors() {
    anchors = next_anchors;
    anchor_station_m = next_anchor_station_m;
  }
};

FrictionParameters friction_of(const ContactSpec& c) {
  return FrictionParameters{c.static_friction, c.dynamic_friction, c.friction_stiffness_n_m,
                            c.friction_damping_n_s_m};
}

// All the forces internal to one robot (its 24 muscles, its rods touching each
// other) and between it and the terrain (its rods' ends and shafts), plus the
// pushes of other robots found before the step, in one custom force: each
// body's transform is fetched once per evaluation.
class RobotForces final : public SimTK::Force::Custom::Implementation {
 public:
  RobotForces(const SimTK::SimbodyMatterSubsystem& matter, const TensegrityModel& model,
              std::vector<SimTK::MobilizedBodyIndex> bodies, std::vector<NodeAttachment> nodes,
              const Terrain& terrain, RobotRuntime& runtime)
      : matter_(matter),
        model_(model),
        friction_(friction_of(model.contact)),
        bodies_(std::move(bodies)),
        nodes_(std::move(nodes)),
        terrain_(terrain),
        runtime_(runtime) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    const std::size_t rods = bodies_.size();
    std::array<SimTK::Transform, 16> pose;
    std::array<SimTK::SpatialVec, 16> velocity;
    for (std::size_t k = 0; k < rods; ++k) {
      const SimTK::MobilizedBody& body = matter_.getMobilizedBody(bodies_[k]);
      pose[k] = body.getBodyTransform(state);
      velocity[k] = body.getBodyVelocity(state);
    }
    std::array<SimTK::Vec3, 32> p;
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
      p[n] = pose[nodes_[n].rod] * nodes_[n].station;
    }
    auto velocity_at = [&](int rod, const SimTK::Vec3& point) {
      return velocity[rod][1] + velocity[rod][0] % (point - pose[rod].p());
    };
    auto push = [&](int rod, const SimTK::Vec3& point, const SimTK::Vec3& force) {
      body_forces[bodies_[rod]] += SimTK::SpatialVec((point - pose[rod].p()) % force, force);
    };
    runtime_.contact_energy_j = 0.0;

    for (std::size_t i = 0; i < model_.muscles.size(); ++i) {
      const MuscleSpec& muscle = model_.muscles[i];
      const SimTK::Vec3 span = p[muscle.node_b] - p[muscle.node_a];
      const double length = span.norm();
      runtime_.lengths_m[i] = length;
      double tension = 0.0;
      if (runtime_.enabled[i] && length > runtime_.rest_lengths_m[i] && length > 1e-9) {
        const SimTK::Vec3 dir = span / length;
        const double stretch_rate = ~(velocity_at(nodes_[muscle.node_b].rod, p[muscle.node_b]) -
                                      velocity_at(nodes_[muscle.node_a].rod, p[muscle.node_a])) *
                                    dir;
        tension = std::max(0.0, muscle.stiffness_n_m * (length - runtime_.rest_lengths_m[i]) +
                                    muscle.damping_n_s_m * stretch_rate);
        push(nodes_[muscle.node_a].rod, p[muscle.node_a], tension * dir);
        push(nodes_[muscle.node_b].rod, p[muscle.node_b], -tension * dir);
      }
      runtime_.tensions_n[i] = tension;
    }

    // The terrain and obstacles against each rod end's sphere...
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
      const int rod = nodes_[n].rod;
      terrain_contact(n, rod, pose[rod], p[n],
                      terrain_.contact(from_simtk(p[n]), model_.rods[rod].radius_m), velocity_at,
                      push);
    }
    // ...and against each shaft between them (a rod across a crest or an edge).
    for (std::size_t k = 0; k < rods; ++k) {
      const RodSpec& spec = model_.rods[k];
      const std::size_t slot = nodes_.size() + k;
      const SimTK::Vec3& a = p[spec.node_a];
      const SimTK::Vec3& b = p[spec.node_b];
      const auto shaft = terrain_.shaft_contact(from_simtk(a), from_simtk(b), spec.radius_m);
      if (!shaft) {
        clear_slot(slot);
        continue;
      }
      terrain_contact(slot, static_cast<int>(k), pose[k], a + shaft->s * (b - a), shaft->contact,
                      velocity_at, push);
    }

    // Rods of this robot against each other: capsules that cannot pass
    // through each other (normal force only; docs/sim.md, "Collisions").
    runtime_.rod_contacts = 0;
    const ContactSpec& contact = model_.contact;
    for (std::size_t k = 0; k < rods; ++k) {
      for (std::size_t l = k + 1; l < rods; ++l) {
        const RodSpec& rk = model_.rods[k];
        const RodSpec& rl = model_.rods[l];
        const CapsuleOverlap o =
            capsule_overlap(from_simtk(p[rk.node_a]), from_simtk(p[rk.node_b]), rk.radius_m,
                            from_simtk(p[rl.node_a]), from_simtk(p[rl.node_b]), rl.radius_m);
        if (!o.touching) continue;
        ++runtime_.rod_contacts;
        const SimTK::Vec3 on_k = to_simtk(o.on_p), on_l = to_simtk(o.on_q);
        const SimTK::Vec3 normal = to_simtk(o.normal);
        const double approach =
            -(~(velocity_at(static_cast<int>(k), on_k) - velocity_at(static_cast<int>(l), on_l)) *
              normal);
        const double force = hunt_crossley_force(contact.stiffness_n_m, contact.dissipation_s_m,
                                                 o.depth_m, approach);
        push(static_cast<int>(k), on_k, force * normal);
        push(static_cast<int>(l), on_l, -force * normal);
        runtime_.contact_energy_j += 0.5 * contact.stiffness_n_m * o.depth_m * o.depth_m;
      }
    }

    for (std::size_t k = 0; k < rods; ++k)
      body_forces[bodies_[k]] += runtime_.robot_contact_forces[k];

    if (runtime_.external_force_n.normSqr() > 0.0) {
      double mass = 0.0;
      for (const auto& rod : model_.rods) mass += rod.mass_kg;
      for (std::size_t k = 0; k < rods; ++k) {
        body_forces[bodies_[k]][1] += runtime_.external_force_n * (model_.rods[k].mass_kg / mass);
      }
    }
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  void clear_slot(std::size_t slot) const {
    runtime_.contact_force_n[slot] = 0.0;
    runtime_.penetration_m[slot] = 0.0;
    runtime_.slipping[slot] = false;
    runtime_.on_obstacle[slot] = false;
    runtime_.next_anchors[slot] = FrictionAnchor{};
    runtime_.next_anchor_station_m[slot] = SimTK::Vec3(0);
  }

  // One terrain contact: the normal force and stick-slip friction from the
  // slot's anchor, both at `centre` (the centre of the rod's contact sphere,
  // on its axis). Friction there leaves out the spin of a rod about its own
  // axis: the cables pull on the axis, so nothing else resists that spin, and
  // an end cap free to roll on it would let the base of a robot spread
  // without any cable stretching.
  template <class VelocityAt, class Push>
  void terrain_contact(std::size_t slot, int rod, const SimTK::Transform& pose,
                       const SimTK::Vec3& centre, const SurfaceContact& surface,
                       const VelocityAt& velocity_at, const Push& push) const {
    if (surface.depth <= 0.0) {
      clear_slot(slot);
      return;
    }
    const ContactSpec& contact = model_.contact;
    const SimTK::Vec3 normal = to_simtk(surface.normal);
    const double approach = -(~velocity_at(rod, centre) * normal);
    const double normal_force = hunt_crossley_force(contact.stiffness_n_m, contact.dissipation_s_m,
                                                    surface.depth, approach);
    const double radius = model_.rods[rod].radius_m;
    // The anchor holds the point of the rod's axis that touched down. A shaft
    // contact moves along the axis as the rod rolls over a crest or an edge:
    // once the held point is a quarter of the radius from the contact, the
    // anchor moves to the point touching now, keeping its stretch.
    FrictionAnchor anchor = runtime_.anchors[slot];
    SimTK::Vec3 station = runtime_.anchor_station_m[slot];
    const auto station_of = [&](const SimTK::Vec3& point) {
      return ~pose.R() * (point - pose.p());
    };
    if (!anchor.active) {
      station = station_of(centre);
    } else if (const SimTK::Vec3 held_before = pose * station;
               (held_before - centre).norm() > 0.25 * radius) {
      anchor.world = from_simtk(centre) - (from_simtk(held_before) - anchor.world);
      station = station_of(centre);
    }
    const SimTK::Vec3 held = pose * station;
    const FrictionResult friction =
        stick_slip_friction(friction_, anchor, from_simtk(held), from_simtk(velocity_at(rod, held)),
                            surface.normal, normal_force);
    runtime_.contact_force_n[slot] = normal_force;
    runtime_.penetration_m[slot] = surface.depth;
    runtime_.slipping[slot] = friction.anchor.slipping;
    runtime_.on_obstacle[slot] = surface.obstacle;
    runtime_.next_anchors[slot] = friction.anchor;
    runtime_.next_anchor_station_m[slot] = station;
    const double stretch =
        norm(tangential(from_simtk(held) - friction.anchor.world, surface.normal));
    runtime_.contact_energy_j += 0.5 * contact.stiffness_n_m * surface.depth * surface.depth +
                                 0.5 * friction_.stiffness_n_m * stretch * stretch;
    push(rod, centre, normal_force * normal + to_simtk(friction.force));
  }

  const SimTK::SimbodyMatterSubsystem& matter_;
  const TensegrityModel& model_;
  FrictionParameters friction_;
  std::vector<SimTK::MobilizedBodyIndex> bodies_;
  std::vector<NodeAttachment> nodes_;
  const Terrain& terrain_;
  RobotRuntime& runtime_;
};

// Which rod carries each node, and where (the rod's frame has its origin at
// the centre and x along the rod from node_a to node_b).
std::vector<NodeAttachment> attach_nodes(const TensegrityModel& model) {
  std::vector<NodeAttachment> nodes(model.nodes.size());
  for (std::size_t k = 0; k < model.rods.size(); ++k) {
    const RodSpec& rod = model.rods[k];
    const double half = 0.5 * distance(model.nodes[rod.node_a], model.nodes[rod.node_b]);
    nodes[rod.node_a] = {static_cast<int>(k), SimTK::Vec3(-half, 0, 0)};
    nodes[rod.node_b] = {static_cast<int>(k), SimTK::Vec3(half, 0, 0)};
  }
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (nodes[n].rod < 0) {
      throw std::invalid_argument("model '" + model.name + "': node " + std::to_string(n) +
                                  " is on no rod (every node must be a rod end)");
    }
  }
  if (nodes.size() > 32 || model.rods.size() > 16) {
    throw std::invalid_argument("model '" + model.name + "': at most 16 rods and 32 nodes");
  }
  return nodes;
}

}  // namespace

using Matrix3 = std::array<std::array<double, 3>, 3>;

// x with a x = b, by Cramer's rule (a is a positive definite inertia here).
SimTK::Vec3 solve3(const Matrix3& a, const SimTK::Vec3& b) {
  auto det = [](const Matrix3& m) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det(a);
  SimTK::Vec3 x;
  for (int c = 0; c < 3; ++c) {
    Matrix3 m = a;
    for (int r = 0; r < 3; ++r) m[r][c] = b[r];
    x[c] = det(m) / d;
  }
  return x;
}

// What the accelerations of one free rod need: its mobility index and inertia.
struct FreeRod {
  SimTK::MobilizedBodyIndex body;
  SimTK::UIndex first_u;  // angular velocity (3), then linear velocity (3), both in Ground
  SimTK::QIndex first_q;  // orientation quaternion (4), then position (3)
  double mass_kg = 0.0;
  SimTK::Vec3 moments;  // of the central inertia in the body frame (it is diagonal there)
};

// The Simbody system of a block of robots. Shards step independently between
// the robot-robot contact pass, on parallel threads when WorldSpec::threads > 1.
struct Shard {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::vector<std::size_t> robots;                             // world robot indices
  std::vector<std::vector<SimTK::MobilizedBodyIndex>> bodies;  // per robot of the shard
  std::vector<FreeRod> rods;                                   // every body of the shard
  SimTK::Vector udot;
  SimTK::State initial_state;
  mutable SimTK::State state;
};

// Every body is a free rod (no joints, no constraints), so the mass matrix is
// block diagonal and Newton-Euler per body gives udot exactly. This replaces
// Simbody's articulated-body pass (realize(Acceleration)), which inverts a 6x6
// articulated inertia per body through LAPACK and was a quarter of each step.
void free_rod_accelerations(Shard& shard) {
  const SimTK::State& state = shard.state;
  const auto& forces = shard.system.getRigidBodyForces(state, SimTK::Stage::Dynamics);
  for (const FreeRod& rod : shard.rods) {
    const SimTK::MobilizedBody& mobod = shard.matter.getMobilizedBody(rod.body);
    const SimTK::Rotation& R = mobod.getBodyRotation(state);
    const SimTK::Vec3 w_body = ~R * mobod.getBodyAngularVelocity(state);
    const SimTK::SpatialVec& F = forces[rod.body];  // torque about the centre, force; Ground
    const SimTK::Vec3 Iw = rod.moments.elementwiseMultiply(w_body);
    const SimTK::Vec3 wdot_body =
        (~R * F[0] - SimTK::cross(w_body, Iw)).elementwiseDivide(rod.moments);
    const SimTK::Vec3 wdot = R * wdot_body;
    const SimTK::Vec3 a = F[1] / rod.mass_kg;
    double* udot = shard.udot.updContiguousScalarData() + rod.first_u;
    for (int i = 0; i < 3; ++i) {
      udot[i] = wdot[i];
      udot[3 + i] = a[i];
    }
  }
}

// q += dt qdot(q, u_new) for every free rod, then each orientation quaternion
// back to unit length. A free mobilizer's q is the quaternion of its rotation
// and its position; u its angular and linear velocity, both in Ground, so
// qdot is (1/2) (0, w) * quat and v: computing it here spares a second
// Stage::Velocity realization per step (getQDot needs one; checked equal to
// Simbody's to 1e-16 when this replaced it).
//
// Each free rod's orientation quaternion back to unit length after the q
// step. Done here rather than by System::projectQ, which checks constraints
// there are none of, and whose result differs in the last bit with the size
// of the system: robots split over threads then drifted apart from the same
// robots on one thread once they touched.
void advance_free_rods(Shard& shard, double dt) {
  // Raw element access: SimTK::Vector's operator[] is an out-of-line call.
  const double* u = shard.state.getU().getContiguousScalarData();
  double* q = shard.state.updQ().updContiguousScalarData();
  for (const FreeRod& rod : shard.rods) {
    const int i = rod.first_q;
    const int j = rod.first_u;
    const double w0 = q[i], x = q[i + 1], y = q[i + 2], z = q[i + 3];
    const double a = u[j], b = u[j + 1], c = u[j + 2];  // angular velocity in Ground
    // (0, w) * (w0, x, y, z)
    q[i] += dt * 0.5 * (-a * x - b * y - c * z);
    q[i + 1] += dt * 0.5 * (a * w0 + b * z - c * y);
    q[i + 2] += dt * 0.5 * (b * w0 + c * x - a * z);
    q[i + 3] += dt * 0.5 * (c * w0 + a * y - b * x);
    for (int k = 0; k < 3; ++k) q[i + 4 + k] += dt * u[j + 3 + k];
    const double size =
        std::sqrt(q[i] * q[i] + q[i + 1] * q[i + 1] + q[i + 2] * q[i + 2] + q[i + 3] * q[i + 3]);
    for (int k = 0; k < 4; ++k) q[i + k] /= size;
  }
}

struct World::Impl {
  WorldSpec spec;
  std::vector<RobotRuntime> runtimes;                      // per world robot
  std::vector<std::pair<std::size_t, std::size_t>> where;  // robot -> (shard, slot)
  std::vector<std::unique_ptr<Shard>> shards;
  std::vector<ScheduledImpulse> impulses;
  std::vector<std::mt19937_64> rngs;  // per robot: results do not depend on sharding
  std::uint64_t step_count = 0;
  std::unique_ptr<StepPool> pool;
  std::size_t threads_used = 1;  // each steps a contiguous block of shards (one, today)
  // Per robot, per rod: where the rods are at the start of the next step
  // (gathered by each shard at the end of its step), for robot-robot contact.
  std::vector<std::vector<RodKinematics>> kinematics;

  explicit Impl(WorldSpec world_spec) : spec(std::move(world_spec)) {
    if (!(spec.step_s > 0.0)) throw std::invalid_argument("world step must be positive");
    const std::size_t robots = spec.robots.size();
    std::size_t thread_count =
        spec.threads == 0 ? std::thread::hardware_concurrency() : spec.threads;
    thread_count = std::max<std::size_t>(1, std::min(thread_count, robots));
    runtimes.resize(robots);
    rngs.resize(robots);
    where.resize(robots);
    // One Simbody system per thread, holding a contiguous block of robots.
    // Results do not depend on the split (robots that touch included): every
    // step's arithmetic is per rod, and the quaternions are normalised per rod
    // (System::projectQ's result differed in the last bit with system size).
    for (std::size_t k = 0; k < thread_count; ++k) shards.push_back(std::make_unique<Shard>());
    for (std::size_t r = 0; r < robots; ++r) {
      const std::size_t k = r * thread_count / robots;
      where[r] = {k, shards[k]->robots.size()};
      shards[k]->robots.push_back(r);
    }
    for (auto& shard : shards) build(*shard);
    if (thread_count > 1) pool = std::make_unique<StepPool>(thread_count);
    threads_used = thread_count;
    reset();
  }

  void build(Shard& shard) {
    if (spec.gravity) {
      SimTK::Force::UniformGravity(shard.forces, shard.matter,
                                   SimTK::Vec3(0, 0, -spec.gravity_m_s2));
    }
    std::vector<std::vector<SimTK::Transform>> initial_poses;
    for (const std::size_t r : shard.robots) {
      const RobotPlacement& placement = spec.robots[r];
      const TensegrityModel& model = placement.model;
      const auto attachments = attach_nodes(model);
      const SimTK::Transform X_place(
          SimTK::Rotation(SimTK::Quaternion(placement.orientation[0], placement.orientation[1],
                                            placement.orientation[2], placement.orientation[3])),
          to_simtk(placement.position_m));
      std::vector<SimTK::MobilizedBodyIndex> robot_bodies;
      std::vector<SimTK::Transform> poses;
      for (const RodSpec& rod : model.rods) {
        const SimTK::Vec3 a = to_simtk(model.nodes[rod.node_a]);
        const SimTK::Vec3 b = to_simtk(model.nodes[rod.node_b]);
        const double length = (b - a).norm();
        const RodInertia inertia = rod_inertia(rod, length);
        const SimTK::Body::Rigid body(
            SimTK::MassProperties(inertia.mass_kg, SimTK::Vec3(0),
                                  SimTK::Inertia(inertia.axial_kg_m2, inertia.transverse_kg_m2,
                                                 inertia.transverse_kg_m2)));
        SimTK::MobilizedBody::Free mobod(shard.matter.updGround(), SimTK::Transform(), body,
                                         SimTK::Transform());
        robot_bodies.push_back(mobod.getMobilizedBodyIndex());
        const SimTK::Transform X_rod(SimTK::Rotation(SimTK::UnitVec3(b - a), SimTK::XAxis),
                                     0.5 * (a + b));
        poses.push_back(X_place * X_rod);
      }
      RobotRuntime& runtime = runtimes[r];
      const std::size_t muscles = model.muscles.size();
      runtime.tensions_n.assign(muscles, 0.0);
      runtime.lengths_m.assign(muscles, 0.0);
      const std::size_t slots = model.nodes.size() + model.rods.size();
      runtime.contact_force_n.assign(slots, 0.0);
      runtime.penetration_m.assign(slots, 0.0);
      runtime.slipping.assign(slots, false);
      runtime.on_obstacle.assign(slots, false);
      runtime.next_anchors.assign(slots, FrictionAnchor{});
      runtime.next_anchor_station_m.assign(slots, SimTK::Vec3(0));
      SimTK::Force::Custom(shard.forces, new RobotForces(shard.matter, model, robot_bodies,
                                                         attachments, *spec.terrain, runtime));
      shard.bodies.push_back(std::move(robot_bodies));
      initial_poses.push_back(std::move(poses));
    }
    shard.system.realizeTopology();
    shard.initial_state = shard.system.getDefaultState();
    shard.system.realizeModel(shard.initial_state);
    for (const auto& robot_bodies : shard.bodies) {
      for (const SimTK::MobilizedBodyIndex b : robot_bodies) {
        const SimTK::MobilizedBody& mobod = shard.matter.getMobilizedBody(b);
        const SimTK::MassProperties& mass = mobod.getDefaultMassProperties();
        const SimTK::Inertia inertia = mass.calcInertia();  // about the centre (at the origin)
        const SimTK::Vec3 moments = inertia.getMoments();
        if (inertia.getProducts().norm() > 1e-12 * moments.norm()) {
          throw std::logic_error("a rod's central inertia must be diagonal in its body frame");
        }
        shard.rods.push_back(FreeRod{b, mobod.getFirstUIndex(shard.initial_state),
                                     mobod.getFirstQIndex(shard.initial_state), mass.getMass(),
                                     moments});
        if (mobod.getNumQ(shard.initial_state) != 7) {
          throw std::logic_error("a free rod must use a quaternion (7 q's)");
        }
      }
    }
    shard.udot.resize(shard.initial_state.getNU());
    for (std::size_t i = 0; i < shard.bodies.size(); ++i) {
      for (std::size_t k = 0; k < shard.bodies[i].size(); ++k) {
        shard.matter.getMobilizedBody(shard.bodies[i][k])
            .setQToFitTransform(shard.initial_state, initial_poses[i][k]);
      }
    }
  }

  void reset() {
    for (auto& shard : shards) shard->state = shard->initial_state;
    impulses.clear();
    step_count = 0;
    for (std::size_t r = 0; r < runtimes.size(); ++r) {
      rngs[r].seed(spec.seed * 1000003u + spec.noise_stream_offset + r);
      const TensegrityModel& model = spec.robots[r].model;
      RobotRuntime& runtime = runtimes[r];
      runtime.rest_lengths_m.clear();
      runtime.enabled.clear();
      for (const MuscleSpec& muscle : model.muscles) {
        runtime.rest_lengths_m.push_back(muscle.rest_length_m);
        runtime.enabled.push_back(muscle.enabled);
      }
      runtime.targets_m = runtime.rest_lengths_m;
      runtime.reel_speed_m_s.assign(model.muscles.size(), 0.0);
      runtime.noise.assign(model.muscles.size(), 0.0);
      for (std::size_t i = 0; i < runtime.noise.size(); ++i) draw_noise(r, i);
      runtime.infeasible = false;
      runtime.external_force_n = SimTK::Vec3(0);
      const std::size_t slots = model.nodes.size() + model.rods.size();
      runtime.anchors.assign(slots, FrictionAnchor{});
      runtime.anchor_station_m.assign(slots, SimTK::Vec3(0));
      runtime.robot_contact_forces.assign(model.rods.size(), SimTK::SpatialVec(SimTK::Vec3(0)));
      runtime.robot_contacts = 0;
    }
    kinematics.assign(runtimes.size(), {});
    for (auto& shard : shards) gather_kinematics(*shard);
  }

  // Actuation noise x% (5.3.5): the motor's speed is z (1 + u x/100), u uniform
  // in [-1, 1], drawn once per control period (each command) and held.
  void draw_noise(std::size_t robot, std::size_t muscle) {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const double x = spec.actuation_noise_percent;
    runtimes[robot].noise[muscle] = x > 0.0 ? unit(rngs[robot]) * x / 100.0 : 0.0;
  }

  bool robots_can_touch() const { return spec.robots_collide && runtimes.size() > 1; }

  // Where every rod of the shard's robots is now (Stage::Velocity realized).
  void gather_kinematics(Shard& shard) {
    if (!robots_can_touch()) return;
    shard.system.realize(shard.state, SimTK::Stage::Velocity);
    for (std::size_t i = 0; i < shard.robots.size(); ++i) {
      const std::size_t r = shard.robots[i];
      const TensegrityModel& model = spec.robots[r].model;
      std::vector<RodKinematics>& rods = kinematics[r];
      if (rods.size() != model.rods.size()) {  // after reset(): the fixed dimensions, once
        rods.resize(model.rods.size());
        for (std::size_t k = 0; k < model.rods.size(); ++k) {
          rods[k].half_length =
              0.5 * distance(model.nodes[model.rods[k].node_a], model.nodes[model.rods[k].node_b]);
          rods[k].radius = model.rods[k].radius_m;
        }
      }
      for (std::size_t k = 0; k < model.rods.size(); ++k) {
        const SimTK::MobilizedBody& body = shard.matter.getMobilizedBody(shard.bodies[i][k]);
        const SimTK::Transform& X = body.getBodyTransform(shard.state);
        const SimTK::SpatialVec& V = body.getBodyVelocity(shard.state);
        RodKinematics& rod = rods[k];
        rod.a = from_simtk(X * SimTK::Vec3(-rod.half_length, 0, 0));
        rod.b = from_simtk(X * SimTK::Vec3(rod.half_length, 0, 0));
        rod.centre = from_simtk(X.p());
        rod.velocity = from_simtk(V[1]);
        rod.angular_velocity = from_simtk(V[0]);
      }
    }
  }

  // Robot against robot: every rod pair of two robots whose bounding spheres
  // meet, from the state at the start of the step, in a fixed order (the
  // result does not depend on how robots are split over threads).
  void collide_robots() {
    const std::size_t robots = runtimes.size();
    std::vector<Vec3> centre(robots);
    std::vector<double> reach(robots, 0.0);
    for (std::size_t r = 0; r < robots; ++r) {
      RobotRuntime& runtime = runtimes[r];
      std::fill(runtime.robot_contact_forces.begin(), runtime.robot_contact_forces.end(),
                SimTK::SpatialVec(SimTK::Vec3(0)));
      runtime.robot_contacts = 0;
      for (const RodKinematics& rod : kinematics[r]) centre[r] += rod.centre;
      centre[r] = (1.0 / static_cast<double>(kinematics[r].size())) * centre[r];
      for (const RodKinematics& rod : kinematics[r]) {
        reach[r] = std::max(reach[r], norm(rod.centre - centre[r]) + rod.half_length + rod.radius);
      }
    }
    for (std::size_t i = 0; i < robots; ++i) {
      for (std::size_t j = i + 1; j < robots; ++j) {
        if (norm(centre[i] - centre[j]) > reach[i] + reach[j]) continue;
        collide_pair(i, j);
      }
    }
  }

  void collide_pair(std::size_t i, std::size_t j) {
    const ContactSpec& ci = spec.robots[i].model.contact;
    const ContactSpec& cj = spec.robots[j].model.contact;
    const double stiffness = 0.5 * (ci.stiffness_n_m + cj.stiffness_n_m);
    const double dissipation = 0.5 * (ci.dissipation_s_m + cj.dissipation_s_m);
    for (std::size_t k = 0; k < kinematics[i].size(); ++k) {
      const RodKinematics& p = kinematics[i][k];
      for (std::size_t l = 0; l < kinematics[j].size(); ++l) {
        const RodKinematics& q = kinematics[j][l];
        const double apart = p.half_length + q.half_length + p.radius + q.radius;
        if (norm(p.centre - q.centre) > apart) continue;
        const CapsuleOverlap o = capsule_overlap(p.a, p.b, p.radius, q.a, q.b, q.radius);
        if (!o.touching) continue;
        const double approach =
            -dot(point_velocity(p, o.on_p) - point_velocity(q, o.on_q), o.normal);
        const double size = hunt_crossley_force(stiffness, dissipation, o.depth_m, approach);
        const Vec3 force = size * o.normal;
        runtimes[i].robot_contact_forces[k] +=
            SimTK::SpatialVec(to_simtk(cross(o.on_p - p.centre, force)), to_simtk(force));
        runtimes[j].robot_contact_forces[l] -=
            SimTK::SpatialVec(to_simtk(cross(o.on_q - q.centre, force)), to_simtk(force));
        ++runtimes[i].robot_contacts;
        ++runtimes[j].robot_contacts;
      }
    }
  }

  double time() const { return static_cast<double>(step_count) * spec.step_s; }

  // Motors: slew toward the target at their speed (with actuation noise, a
  // speed anywhere in z (1 +- x/100); above 100% it may run the wrong way), or
  // give cable when over the tension limit (back-driven by the cable: no noise).
  void update_motors(std::size_t r) {
    const double dt = spec.step_s;
    const MotorSpec& motor = spec.robots[r].model.motor;
    RobotRuntime& runtime = runtimes[r];
    const double nominal = motor.speed_m_s * spec.motor_speed_factor * dt;
    for (std::size_t i = 0; i < runtime.rest_lengths_m.size(); ++i) {
      double& rest = runtime.rest_lengths_m[i];
      const double before = rest;
      if (runtime.tensions_n[i] > motor.tension_limit_n) {
        if (rest >= motor.max_rest_length_m) runtime.infeasible = true;
        rest = std::min(motor.max_rest_length_m, rest + nominal);
      } else if (const double gap = runtime.targets_m[i] - rest; gap != 0.0) {
        const double move = nominal * (1.0 + runtime.noise[i]);
        rest += move >= 0.0 ? std::clamp(gap, -move, move) : (gap > 0.0 ? move : -move);
        rest = std::clamp(rest, motor.min_rest_length_m, motor.max_rest_length_m);
      }
      runtime.reel_speed_m_s[i] = (before - rest) / dt;
    }
  }

  void apply_impulses() {
    // The step's window [start, end) with `end` computed exactly as the next
    // step's start: `now + step_s` differs from it in the last bit at many
    // times (9 * 0.001 + 0.001 > 10 * 0.001), which applied an impulse twice.
    const double now = time();
    const double end = static_cast<double>(step_count + 1) * spec.step_s;
    for (auto& runtime : runtimes) runtime.external_force_n = SimTK::Vec3(0);
    for (const auto& impulse : impulses) {
      if (impulse.time_s >= now && impulse.time_s < end) {
        runtimes[impulse.robot].external_force_n += to_simtk(impulse.impulse_n_s) / spec.step_s;
      }
    }
  }

  // Semi-explicit Euler: u += dt * udot(q, u); q += dt * qdot(q, u_new).
  void step_shard(Shard& shard, double next_time) {
    SimTK::State& state = shard.state;
    // Forces realized by a read() since the last step may predate this step's
    // inputs (an impulse, a disabled muscle): always evaluate them afresh.
    state.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
    shard.system.realize(state, SimTK::Stage::Dynamics);
    free_rod_accelerations(shard);
    for (const std::size_t r : shard.robots) {
      runtimes[r].commit_anchors();
      update_motors(r);
    }
    const double dt = spec.step_s;
    double* u = state.updU().updContiguousScalarData();
    const double* udot = shard.udot.getContiguousScalarData();
    for (int i = 0; i < shard.udot.size(); ++i) u[i] += dt * udot[i];
    advance_free_rods(shard, dt);
    state.setTime(next_time);
    if (!std::isfinite(state.getQ().normRMS()) || !std::isfinite(state.getU().normRMS())) {
      throw std::runtime_error(
          "the simulation became unstable at t = " + std::to_string(next_time) +
          " s: use a smaller step_s or softer contact/muscles");
    }
    gather_kinematics(shard);
  }

  void step() {
    apply_impulses();
    const double next_time = static_cast<double>(step_count + 1) * spec.step_s;
    if (robots_can_touch()) collide_robots();
    if (pool) {
      pool->run([&](std::size_t t) {
        const std::size_t n = shards.size();
        for (std::size_t k = t * n / threads_used; k < (t + 1) * n / threads_used; ++k) {
          step_shard(*shards[k], next_time);
        }
      });
    } else {
      for (auto& shard : shards) step_shard(*shard, next_time);
    }
    ++step_count;
  }
};

World::World(WorldSpec spec) : impl_(std::make_unique<Impl>(std::move(spec))) {}
World::~World() = default;

void World::reset() { impl_->reset(); }
void World::step() { impl_->step(); }

void World::advance(double seconds) {
  const auto steps = static_cast<std::uint64_t>(std::llround(seconds / impl_->spec.step_s));
  for (std::uint64_t i = 0; i < steps; ++i) impl_->step();
}

double World::time_s() const { return impl_->time(); }
std::size_t World::robot_count() const { return impl_->runtimes.size(); }
const WorldSpec& World::spec() const { return impl_->spec; }

void World::set_targets(std::size_t robot, const std::vector<double>& targets_m,
                        std::uint32_t mask) {
  RobotRuntime& runtime = impl_->runtimes.at(robot);
  const MotorSpec& motor = impl_->spec.robots[robot].model.motor;
  const std::size_t count = std::min({runtime.targets_m.size(), targets_m.size(), std::size_t{32}});
  // std::clamp passes a NaN through, and one NaN target makes the next step unstable for
  // every robot of the world: refused whole, before any target changes.
  for (std::size_t i = 0; i < count; ++i) {
    if ((mask & (1u << i)) && !std::isfinite(targets_m[i])) {
      throw std::invalid_argument("robot " + std::to_string(robot) + ", muscle " +
                                  std::to_string(i) + ": the motor target " +
                                  std::to_string(targets_m[i]) + " is not a finite length");
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (mask & (1u << i)) {
      runtime.targets_m[i] =
          std::clamp(targets_m[i], motor.min_rest_length_m, motor.max_rest_length_m);
      impl_->draw_noise(robot, i);  // a new command: a new control period
    }
  }
}

void World::disable_muscle(std::size_t robot, std::size_t muscle) {
  impl_->runtimes.at(robot).enabled.at(muscle) = false;
}

void World::schedule_impulse(const ScheduledImpulse& impulse) {
  if (impulse.robot >= robot_count()) throw std::out_of_range("impulse for an unknown robot");
  impl_->impulses.push_back(impulse);
}

bool World::any_infeasible() const {
  return std::any_of(impl_->runtimes.begin(), impl_->runtimes.end(),
                     [](const RobotRuntime& r) { return r.infeasible; });
}

RobotReading World::read(std::size_t robot) const {
  Impl& w = *impl_;
  const auto [shard_index, slot] = w.where.at(robot);
  Shard& shard = *w.shards[shard_index];
  shard.system.realize(shard.state, SimTK::Stage::Dynamics);  // refreshes tensions, contacts
  const TensegrityModel& model = w.spec.robots[robot].model;
  const RobotRuntime& runtime = w.runtimes[robot];
  const auto& bodies = shard.bodies[slot];
  RobotReading out;
  out.time_s = w.time();
  double mass = 0.0;
  SimTK::Vec3 com(0), momentum(0);
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const SimTK::MobilizedBody& body = shard.matter.getMobilizedBody(bodies[k]);
    mass += model.rods[k].mass_kg;
    com += model.rods[k].mass_kg * body.getBodyTransform(shard.state).p();
  }
  com /= mass;
  SimTK::Vec3 angular_momentum(0);
  Matrix3 composite_inertia{};  // plain arrays: GCC 12 flags SimTK::Mat33's constructors
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const SimTK::MobilizedBody& body = shard.matter.getMobilizedBody(bodies[k]);
    const SimTK::Transform& X = body.getBodyTransform(shard.state);
    const SimTK::SpatialVec& V = body.getBodyVelocity(shard.state);
    const double m = model.rods[k].mass_kg;
    momentum += m * V[1];
    const SimTK::Vec3 w_body = ~X.R() * V[0];
    const SimTK::Inertia inertia = body.getBodyMassProperties(shard.state).calcInertia();
    // about the robot's centre of mass, in Ground: the rod's own inertia turned
    // into Ground plus its point mass off the centre (parallel axes)
    const SimTK::Vec3 r = X.p() - com;
    const SimTK::Vec3 moments = inertia.getMoments();  // diagonal in the rod frame
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        double own = 0.0;  // (R I R^T)_ij
        for (int k = 0; k < 3; ++k) own += X.R()[i][k] * moments[k] * X.R()[j][k];
        composite_inertia[i][j] += own + m * ((i == j ? r.normSqr() : 0.0) - r[i] * r[j]);
        angular_momentum[i] += own * V[0][j];
      }
    }
    angular_momentum += m * SimTK::cross(r, V[1]);
    out.kinetic_energy_j += 0.5 * m * V[1].normSqr() + 0.5 * (~w_body * (inertia * w_body));
    out.gravity_energy_j += w.spec.gravity ? m * w.spec.gravity_m_s2 * X.p()[2] : 0.0;
  }
  out.centre_of_mass_m = from_simtk(com);
  out.velocity_m_s = from_simtk(momentum / mass);
  // (sum of m r x v_c vanishes about the centre of mass, so v is used as is)
  out.angular_velocity_rad_s = from_simtk(solve3(composite_inertia, angular_momentum));
  const auto attachments = attach_nodes(model);
  std::vector<int> touching;
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const SimTK::MobilizedBody& body = shard.matter.getMobilizedBody(bodies[attachments[n].rod]);
    out.nodes_m.push_back(from_simtk(body.getBodyTransform(shard.state) * attachments[n].station));
    const bool contact = runtime.contact_force_n[n] > 0.0 || runtime.penetration_m[n] > 0.0;
    out.node_in_contact.push_back(contact);
    out.node_contact_force_n.push_back(runtime.contact_force_n[n]);
    out.node_slipping.push_back(contact && runtime.slipping[n]);
    out.node_on_obstacle.push_back(contact && runtime.on_obstacle[n]);
    if (contact) touching.push_back(static_cast<int>(n));
  }
  for (std::size_t k = 0; k < model.rods.size(); ++k) {
    out.shaft_contacts += runtime.penetration_m[model.nodes.size() + k] > 0.0 ? 1 : 0;
  }
  for (std::size_t slot = 0; slot < runtime.on_obstacle.size(); ++slot) {
    out.obstacle_contacts += runtime.on_obstacle[slot] ? 1 : 0;
  }
  out.rod_contacts = runtime.rod_contacts;
  out.robot_contacts = runtime.robot_contacts;
  out.elastic_energy_j += runtime.contact_energy_j;
  out.orientation = best_fit_orientation(model.nodes, out.nodes_m);
  for (std::size_t i = 0; i < model.muscles.size(); ++i) {
    const double stretch = runtime.lengths_m[i] - runtime.rest_lengths_m[i];
    const bool taut = runtime.enabled[i] && stretch > 0.0;
    out.muscles.push_back(MuscleReading{runtime.rest_lengths_m[i], runtime.lengths_m[i],
                                        runtime.tensions_n[i],
                                        runtime.tensions_n[i] * runtime.reel_speed_m_s[i]});
    if (taut) out.elastic_energy_j += 0.5 * model.muscles[i].stiffness_n_m * stretch * stretch;
  }
  if (touching.size() == 3) {
    const std::set<int> contact_set(touching.begin(), touching.end());
    for (std::size_t f = 0; f < model.hull_faces.size(); ++f) {
      const auto& face = model.hull_faces[f].nodes;
      if (contact_set == std::set<int>(face.begin(), face.end()))
        out.base_face = static_cast<int>(f);
    }
  }
  out.infeasible = runtime.infeasible;
  return out;
}

}  // namespace icosa::sim
