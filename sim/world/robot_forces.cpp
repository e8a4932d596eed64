// The force law of one robot (docs/sim.md, "Physics"). One of the two files
// of sim/world that include Simbody.
#include "sim/world/robot_forces.hpp"

#include <algorithm>
#include <array>

#include "sim/geometry/vec3_math.hpp"
#include "sim/world/capsule_contact.hpp"
#include "sim/world/stick_slip_friction.hpp"

namespace icosa::sim::world {
namespace {

FrictionParameters friction_of(const model::ContactSpec& c) {
  return FrictionParameters{c.static_friction, c.dynamic_friction, c.friction_stiffness_n_m,
                            c.friction_damping_n_s_m};
}

// One force evaluation's view of the robot: every rod's transform and
// velocity and every node's position, fetched once, and the body forces it
// adds to.
struct Evaluation {
  std::array<SimTK::Transform, 16> pose;
  std::array<SimTK::SpatialVec, 16> velocity;
  std::array<SimTK::Vec3, 32> p;  // node positions
  const std::vector<SimTK::MobilizedBodyIndex>& bodies;
  SimTK::Vector_<SimTK::SpatialVec>& body_forces;

  SimTK::Vec3 velocity_at(int rod, const SimTK::Vec3& point) const {
    return velocity[rod][1] + velocity[rod][0] % (point - pose[rod].p());
  }
  void push(int rod, const SimTK::Vec3& point, const SimTK::Vec3& force) {
    body_forces[bodies[rod]] += SimTK::SpatialVec((point - pose[rod].p()) % force, force);
  }
};

class RobotForces final : public SimTK::Force::Custom::Implementation {
 public:
  RobotForces(const SimTK::SimbodyMatterSubsystem& matter, const model::TensegrityModel& model,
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
    Evaluation e{{}, {}, {}, bodies_, body_forces};
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      const SimTK::MobilizedBody& body = matter_.getMobilizedBody(bodies_[k]);
      e.pose[k] = body.getBodyTransform(state);
      e.velocity[k] = body.getBodyVelocity(state);
    }
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
      e.p[n] = e.pose[nodes_[n].rod] * to_simtk(nodes_[n].station);
    }
    runtime_.contact_energy_j = 0.0;
    add_muscles(e);
    add_terrain(e);
    add_own_rod_contacts(e);
    add_external_pushes(e);
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  void add_muscles(Evaluation& e) const {
    const RobotState& robot = runtime_.state;
    for (std::size_t i = 0; i < model_.muscles.size(); ++i) {
      const model::MuscleSpec& muscle = model_.muscles[i];
      const int rod_a = nodes_[muscle.node_a].rod, rod_b = nodes_[muscle.node_b].rod;
      const SimTK::Vec3 span = e.p[muscle.node_b] - e.p[muscle.node_a];
      const double length = span.norm();
      runtime_.lengths_m[i] = length;
      double tension = 0.0;
      if (robot.muscle_enabled[i] && length > robot.rest_lengths_m[i] && length > 1e-9) {
        const SimTK::Vec3 dir = span / length;
        const double stretch_rate =
            ~(e.velocity_at(rod_b, e.p[muscle.node_b]) - e.velocity_at(rod_a, e.p[muscle.node_a])) *
            dir;
        tension = std::max(0.0, muscle.stiffness_n_m * (length - robot.rest_lengths_m[i]) +
                                    muscle.damping_n_s_m * stretch_rate);
        e.push(rod_a, e.p[muscle.node_a], tension * dir);
        e.push(rod_b, e.p[muscle.node_b], -tension * dir);
      }
      runtime_.tensions_n[i] = tension;
    }
  }

  // The terrain and obstacles against each rod end's sphere, and against each
  // shaft between them (a rod across a crest or an edge).
  void add_terrain(Evaluation& e) const {
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
      const int rod = nodes_[n].rod;
      terrain_contact(e, n, rod, e.p[n],
                      terrain_.contact(from_simtk(e.p[n]), model_.rods[rod].radius_m));
    }
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      const model::RodSpec& spec = model_.rods[k];
      const std::size_t slot = nodes_.size() + k;
      const SimTK::Vec3& a = e.p[spec.node_a];
      const SimTK::Vec3& b = e.p[spec.node_b];
      const auto shaft = terrain_.shaft_contact(from_simtk(a), from_simtk(b), spec.radius_m);
      if (!shaft) {
        clear_slot(slot);
        continue;
      }
      terrain_contact(e, slot, static_cast<int>(k), a + shaft->s * (b - a), shaft->contact);
    }
  }

  // Rods of this robot against each other: capsules that cannot pass through
  // each other (normal force only; docs/sim.md, "Collisions").
  void add_own_rod_contacts(Evaluation& e) const {
    runtime_.rod_contacts = 0;
    const model::ContactSpec& contact = model_.contact;
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      for (std::size_t l = k + 1; l < bodies_.size(); ++l) {
        const model::RodSpec& rk = model_.rods[k];
        const model::RodSpec& rl = model_.rods[l];
        const CapsuleOverlap o =
            capsule_overlap(from_simtk(e.p[rk.node_a]), from_simtk(e.p[rk.node_b]), rk.radius_m,
                            from_simtk(e.p[rl.node_a]), from_simtk(e.p[rl.node_b]), rl.radius_m);
        if (!o.touching) continue;
        ++runtime_.rod_contacts;
        const SimTK::Vec3 on_k = to_simtk(o.on_p), on_l = to_simtk(o.on_q);
        const SimTK::Vec3 normal = to_simtk(o.normal);
        const double approach = -(
            ~(e.velocity_at(static_cast<int>(k), on_k) - e.velocity_at(static_cast<int>(l), on_l)) *
            normal);
        const double force = hunt_crossley_force(contact.stiffness_n_m, contact.dissipation_s_m,
                                                 o.depth_m, approach);
        e.push(static_cast<int>(k), on_k, force * normal);
        e.push(static_cast<int>(l), on_l, -force * normal);
        runtime_.contact_energy_j += 0.5 * contact.stiffness_n_m * o.depth_m * o.depth_m;
      }
    }
  }

  // Other robots' pushes (found before the step) and scheduled impulses (at
  // the rods' centres in proportion to their mass).
  void add_external_pushes(Evaluation& e) const {
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      const RodPush& push = runtime_.state.robot_pushes[k];
      e.body_forces[bodies_[k]] +=
          SimTK::SpatialVec(to_simtk(push.torque_n_m), to_simtk(push.force_n));
    }
    const SimTK::Vec3 external = to_simtk(runtime_.external_force_n);
    if (external.normSqr() > 0.0) {
      double mass = 0.0;
      for (const auto& rod : model_.rods) mass += rod.mass_kg;
      for (std::size_t k = 0; k < bodies_.size(); ++k) {
        e.body_forces[bodies_[k]][1] += external * (model_.rods[k].mass_kg / mass);
      }
    }
  }

  void clear_slot(std::size_t slot) const {
    runtime_.contact_force_n[slot] = 0.0;
    runtime_.penetration_m[slot] = 0.0;
    runtime_.slipping[slot] = false;
    runtime_.on_obstacle[slot] = false;
    runtime_.next_anchors[slot] = FrictionAnchor{};
    runtime_.next_anchor_stations_m[slot] = geometry::Vec3{};
  }

  // One terrain contact: the normal force and stick-slip friction from the
  // slot's anchor, both at `centre` (the centre of the rod's contact sphere,
  // on its axis). Friction there leaves out the spin of a rod about its own
  // axis: the cables pull on the axis, so nothing else resists that spin, and
  // an end cap free to roll on it would let the base of a robot spread
  // without any cable stretching. With friction at the surface (Bullet-like)
  // both act at the contact point instead, and the rod may roll.
  void terrain_contact(Evaluation& e, std::size_t slot, int rod, const SimTK::Vec3& axis_point,
                       const SurfaceContact& surface) const {
    const SimTK::Vec3 centre =
        model_.contact.friction_at == model::ContactSpec::FrictionAt::surface
            ? axis_point - model_.rods[rod].radius_m * to_simtk(surface.normal)
            : axis_point;
    if (surface.depth <= 0.0) {
      clear_slot(slot);
      return;
    }
    const model::ContactSpec& contact = model_.contact;
    const SimTK::Vec3 normal = to_simtk(surface.normal);
    const double approach = -(~e.velocity_at(rod, centre) * normal);
    const double normal_force = hunt_crossley_force(contact.stiffness_n_m, contact.dissipation_s_m,
                                                    surface.depth, approach);
    FrictionAnchor anchor = runtime_.state.friction_anchors[slot];
    const SimTK::Vec3 station = held_station(e.pose[rod], centre, rod, slot, anchor);
    const SimTK::Vec3 held = e.pose[rod] * station;
    const FrictionResult friction =
        stick_slip_friction(friction_, anchor, from_simtk(held),
                            from_simtk(e.velocity_at(rod, held)), surface.normal, normal_force);
    runtime_.contact_force_n[slot] = normal_force;
    runtime_.penetration_m[slot] = surface.depth;
    runtime_.slipping[slot] = friction.anchor.slipping;
    runtime_.on_obstacle[slot] = surface.obstacle;
    runtime_.next_anchors[slot] = friction.anchor;
    runtime_.next_anchor_stations_m[slot] = from_simtk(station);
    const double stretch =
        norm(tangential(from_simtk(held) - friction.anchor.world, surface.normal));
    runtime_.contact_energy_j += 0.5 * contact.stiffness_n_m * surface.depth * surface.depth +
                                 0.5 * friction_.stiffness_n_m * stretch * stretch;
    e.push(rod, centre, normal_force * normal + to_simtk(friction.force));
  }

  // The point of the rod's axis (its station, in the rod's frame) that the
  // slot's anchor holds: the one that touched down. A shaft contact moves
  // along the axis as the rod rolls over a crest or an edge: once the held
  // point is a quarter of the radius from the contact, the anchor moves to the
  // point touching now, keeping its stretch (`anchor` is moved with it).
  SimTK::Vec3 held_station(const SimTK::Transform& pose, const SimTK::Vec3& centre, int rod,
                           std::size_t slot, FrictionAnchor& anchor) const {
    const auto station_of = [&](const SimTK::Vec3& point) {
      return ~pose.R() * (point - pose.p());
    };
    if (!anchor.active) return station_of(centre);
    const SimTK::Vec3 station = to_simtk(runtime_.state.anchor_stations_m[slot]);
    const SimTK::Vec3 held_before = pose * station;
    if ((held_before - centre).norm() > 0.25 * model_.rods[rod].radius_m) {
      anchor.world = from_simtk(centre) - (from_simtk(held_before) - anchor.world);
      return station_of(centre);
    }
    return station;
  }

  const SimTK::SimbodyMatterSubsystem& matter_;
  const model::TensegrityModel& model_;
  FrictionParameters friction_;
  std::vector<SimTK::MobilizedBodyIndex> bodies_;
  std::vector<NodeAttachment> nodes_;
  const Terrain& terrain_;
  RobotRuntime& runtime_;
};

}  // namespace

void add_robot_forces(SimTK::GeneralForceSubsystem& forces,
                      const SimTK::SimbodyMatterSubsystem& matter,
                      const model::TensegrityModel& model,
                      std::vector<SimTK::MobilizedBodyIndex> bodies,
                      std::vector<NodeAttachment> nodes, const Terrain& terrain,
                      RobotRuntime& runtime) {
  SimTK::Force::Custom(forces, new RobotForces(matter, model, std::move(bodies), std::move(nodes),
                                               terrain, runtime));
}

}  // namespace icosa::sim::world
