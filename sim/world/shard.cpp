// The Simbody system of a block of robots: building it, stepping it, its rods'
// state in and out, their motion. One of the two files of sim/world that
// include Simbody.
#include "sim/world/shard.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/model/rod_inertia.hpp"
#include "sim/world/muscle_motors.hpp"
#include "sim/world/node_attachment.hpp"
#include "sim/world/robot_forces.hpp"
#include "sim/world/rod_frame.hpp"
#include "sim/world/simtk_convert.hpp"

namespace icosa::sim::world {
namespace {

// What the accelerations of one free rod need: its mobility index and inertia.
struct FreeRod {
  SimTK::MobilizedBodyIndex body;
  SimTK::UIndex first_u;  // angular velocity (3), then linear velocity (3), both in Ground
  SimTK::QIndex first_q;  // orientation quaternion (4), then position (3)
  double mass_kg = 0.0;
  SimTK::Vec3 moments;  // of the central inertia in the body frame (it is diagonal there)
};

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

// A rod's pose in its robot's model frame: its centre, x along it from node_a.
SimTK::Transform rod_in_model(const model::TensegrityModel& model, const model::RodSpec& rod) {
  const SimTK::Vec3 a = to_simtk(model.nodes[rod.node_a]);
  const SimTK::Vec3 b = to_simtk(model.nodes[rod.node_b]);
  return SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(b - a), SimTK::XAxis), 0.5 * (a + b));
}

SimTK::Body::Rigid rod_body(const model::TensegrityModel& model, const model::RodSpec& rod) {
  const double length =
      (to_simtk(model.nodes[rod.node_b]) - to_simtk(model.nodes[rod.node_a])).norm();
  const model::RodInertia inertia = rod_inertia(rod, length);
  return SimTK::Body::Rigid(SimTK::MassProperties(
      inertia.mass_kg, SimTK::Vec3(0),
      SimTK::Inertia(inertia.axial_kg_m2, inertia.transverse_kg_m2, inertia.transverse_kg_m2)));
}

}  // namespace

std::array<double, 4> rod_frame_in_model(const model::TensegrityModel& model, std::size_t rod) {
  const SimTK::Quaternion q =
      rod_in_model(model, model.rods.at(rod)).R().convertRotationToQuaternion();
  return {q[0], q[1], q[2], q[3]};
}

struct Shard::Impl {
  const WorldSpec& spec;
  std::vector<RobotRuntime>& runtimes;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::vector<std::size_t> robots;                             // world robot indices
  std::vector<std::vector<SimTK::MobilizedBodyIndex>> bodies;  // per robot of the shard
  std::vector<std::vector<NodeAttachment>> attachments;        // per robot of the shard
  std::vector<FreeRod> rods;                                   // every body of the shard
  std::vector<std::size_t> first_rod;                          // per robot: its first in rods
  SimTK::Vector udot;
  SimTK::State initial_state;
  mutable SimTK::State state;

  Impl(const WorldSpec& world_spec, std::vector<std::size_t> shard_robots,
       std::vector<RobotRuntime>& world_runtimes)
      : spec(world_spec), runtimes(world_runtimes), robots(std::move(shard_robots)) {
    if (spec.gravity) {
      SimTK::Force::UniformGravity(forces, matter, SimTK::Vec3(0, 0, -spec.gravity_m_s2));
    }
    std::vector<std::vector<SimTK::Transform>> initial_poses;
    for (const std::size_t r : robots) initial_poses.push_back(add_robot(r));
    system.realizeTopology();
    initial_state = system.getDefaultState();
    system.realizeModel(initial_state);
    index_free_rods();
    udot.resize(initial_state.getNU());
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      for (std::size_t k = 0; k < bodies[i].size(); ++k) {
        matter.getMobilizedBody(bodies[i][k])
            .setQToFitTransform(initial_state, initial_poses[i][k]);
      }
    }
    state = initial_state;
  }

  // Robot r's rods as free bodies and its custom force; returns the rods'
  // initial poses (its placement times each rod's pose in the model).
  std::vector<SimTK::Transform> add_robot(std::size_t r) {
    const RobotPlacement& placement = spec.robots[r];
    const model::TensegrityModel& model = placement.model;
    attachments.push_back(attach_nodes(model));
    const SimTK::Transform X_place(
        SimTK::Rotation(SimTK::Quaternion(placement.orientation[0], placement.orientation[1],
                                          placement.orientation[2], placement.orientation[3])),
        to_simtk(placement.position_m));
    std::vector<SimTK::MobilizedBodyIndex> robot_bodies;
    std::vector<SimTK::Transform> poses;
    for (const model::RodSpec& rod : model.rods) {
      SimTK::MobilizedBody::Free mobod(matter.updGround(), SimTK::Transform(), rod_body(model, rod),
                                       SimTK::Transform());
      robot_bodies.push_back(mobod.getMobilizedBodyIndex());
      poses.push_back(X_place * rod_in_model(model, rod));
    }
    runtimes[r].size_outputs(model.muscles.size(), model.nodes.size() + model.rods.size());
    add_robot_forces(forces, matter, model, robot_bodies, attachments.back(), *spec.terrain,
                     runtimes[r]);
    bodies.push_back(std::move(robot_bodies));
    return poses;
  }

  void index_free_rods() {
    for (const auto& robot_bodies : bodies) {
      first_rod.push_back(rods.size());
      for (const SimTK::MobilizedBodyIndex b : robot_bodies) {
        const SimTK::MobilizedBody& mobod = matter.getMobilizedBody(b);
        const SimTK::MassProperties& mass = mobod.getDefaultMassProperties();
        const SimTK::Inertia inertia = mass.calcInertia();  // about the centre (at the origin)
        const SimTK::Vec3 moments = inertia.getMoments();
        if (inertia.getProducts().norm() > 1e-12 * moments.norm()) {
          throw std::logic_error("a rod's central inertia must be diagonal in its body frame");
        }
        rods.push_back(FreeRod{b, mobod.getFirstUIndex(initial_state),
                               mobod.getFirstQIndex(initial_state), mass.getMass(), moments});
        if (mobod.getNumQ(initial_state) != 7) {
          throw std::logic_error("a free rod must use a quaternion (7 q's)");
        }
      }
    }
  }

  // Every body is a free rod (no joints, no constraints), so the mass matrix
  // is block diagonal and Newton-Euler per body gives udot exactly. This
  // replaces Simbody's articulated-body pass (realize(Acceleration)), which
  // inverts a 6x6 articulated inertia per body through LAPACK and was a
  // quarter of each step.
  void free_rod_accelerations() {
    const auto& body_forces = system.getRigidBodyForces(state, SimTK::Stage::Dynamics);
    for (const FreeRod& rod : rods) {
      const SimTK::MobilizedBody& mobod = matter.getMobilizedBody(rod.body);
      const SimTK::Rotation& R = mobod.getBodyRotation(state);
      const SimTK::Vec3 w_body = ~R * mobod.getBodyAngularVelocity(state);
      const SimTK::SpatialVec& F = body_forces[rod.body];  // torque about the centre, force
      const SimTK::Vec3 Iw = rod.moments.elementwiseMultiply(w_body);
      const SimTK::Vec3 wdot_body =
          (~R * F[0] - SimTK::cross(w_body, Iw)).elementwiseDivide(rod.moments);
      const SimTK::Vec3 wdot = R * wdot_body;
      const SimTK::Vec3 a = F[1] / rod.mass_kg;
      double* out = udot.updContiguousScalarData() + rod.first_u;
      for (int i = 0; i < 3; ++i) {
        out[i] = wdot[i];
        out[3 + i] = a[i];
      }
    }
  }

  // q += dt qdot(q, u_new) for every free rod, then each orientation
  // quaternion back to unit length. A free mobilizer's q is the quaternion of
  // its rotation and its position; u its angular and linear velocity, both in
  // Ground, so qdot is (1/2) (0, w) * quat and v: computing it here spares a
  // second Stage::Velocity realization per step (getQDot needs one; checked
  // equal to Simbody's to 1e-16 when this replaced it). The normalisation is
  // done here rather than by System::projectQ, which checks constraints there
  // are none of, and whose result differs in the last bit with the size of
  // the system: robots split over threads then drifted apart from the same
  // robots on one thread once they touched.
  void advance_free_rods(double dt) {
    // Raw element access: SimTK::Vector's operator[] is an out-of-line call.
    const double* u = state.getU().getContiguousScalarData();
    double* q = state.updQ().updContiguousScalarData();
    for (const FreeRod& rod : rods) {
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

  // Semi-explicit Euler: u += dt * udot(q, u); q += dt * qdot(q, u_new).
  void step(double next_time) {
    // Forces realized by a read() since the last step may predate this step's
    // inputs (an impulse, a disabled muscle): always evaluate them afresh.
    state.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
    system.realize(state, SimTK::Stage::Dynamics);
    free_rod_accelerations();
    for (const std::size_t r : robots) {
      runtimes[r].commit_anchors();
      update_motors(runtimes[r], spec.robots[r].model.motor, spec.motor_speed_factor, spec.step_s);
    }
    const double dt = spec.step_s;
    double* u = state.updU().updContiguousScalarData();
    const double* accelerations = udot.getContiguousScalarData();
    for (int i = 0; i < udot.size(); ++i) u[i] += dt * accelerations[i];
    advance_free_rods(dt);
    state.setTime(next_time);
    if (!std::isfinite(state.getQ().normRMS()) || !std::isfinite(state.getU().normRMS())) {
      throw std::runtime_error(
          "the simulation became unstable at t = " + std::to_string(next_time) +
          " s: use a smaller step_s or softer contact/muscles");
    }
  }

  void gather_kinematics(std::vector<std::vector<RodKinematics>>& kinematics) const {
    system.realize(state, SimTK::Stage::Velocity);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const model::TensegrityModel& model = spec.robots[robots[i]].model;
      std::vector<RodKinematics>& out = kinematics[robots[i]];
      if (out.size() != model.rods.size()) {  // after a restore: the fixed dimensions, once
        out.resize(model.rods.size());
        for (std::size_t k = 0; k < model.rods.size(); ++k) {
          out[k].half_length =
              0.5 * distance(model.nodes[model.rods[k].node_a], model.nodes[model.rods[k].node_b]);
          out[k].radius = model.rods[k].radius_m;
        }
      }
      for (std::size_t k = 0; k < model.rods.size(); ++k) {
        const SimTK::MobilizedBody& body = matter.getMobilizedBody(bodies[i][k]);
        const SimTK::Transform& X = body.getBodyTransform(state);
        const SimTK::SpatialVec& V = body.getBodyVelocity(state);
        RodKinematics& rod = out[k];
        rod.a = from_simtk(X * SimTK::Vec3(-rod.half_length, 0, 0));
        rod.b = from_simtk(X * SimTK::Vec3(rod.half_length, 0, 0));
        rod.centre = from_simtk(X.p());
        rod.velocity = from_simtk(V[1]);
        rod.angular_velocity = from_simtk(V[0]);
      }
    }
  }

  void save_rods(std::vector<RobotState>& out) const {
    for (std::size_t i = 0; i < robots.size(); ++i) read_rods(i, out[robots[i]].rods);
  }

  // The rods of the robot in `slot`, straight from q and u (no realization).
  void read_rods(std::size_t slot, std::vector<RodState>& saved) const {
    const double* q = state.getQ().getContiguousScalarData();
    const double* u = state.getU().getContiguousScalarData();
    saved.resize(bodies[slot].size());
    for (std::size_t k = 0; k < saved.size(); ++k) {
      const FreeRod& rod = rods[first_rod[slot] + k];
      const double* rod_q = q + static_cast<int>(rod.first_q);
      const double* rod_u = u + static_cast<int>(rod.first_u);
      saved[k] = RodState{{rod_q[0], rod_q[1], rod_q[2], rod_q[3]},
                          {rod_q[4], rod_q[5], rod_q[6]},
                          {rod_u[0], rod_u[1], rod_u[2]},
                          {rod_u[3], rod_u[4], rod_u[5]}};
    }
  }

  void restore_rods(const std::vector<RobotState>& saved, double time_s) {
    state = initial_state;
    double* q = state.updQ().updContiguousScalarData();
    double* u = state.updU().updContiguousScalarData();
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const std::vector<RodState>& robot_rods = saved[robots[i]].rods;
      for (std::size_t k = 0; k < robot_rods.size(); ++k) {
        const FreeRod& rod = rods[first_rod[i] + k];
        const RodState& s = robot_rods[k];
        double* rod_q = q + static_cast<int>(rod.first_q);
        double* rod_u = u + static_cast<int>(rod.first_u);
        for (int c = 0; c < 4; ++c) rod_q[c] = s.orientation[c];
        for (const auto& [to, from] :
             {std::pair{rod_q + 4, &s.position_m}, std::pair{rod_u, &s.angular_velocity_rad_s},
              std::pair{rod_u + 3, &s.velocity_m_s}}) {
          to[0] = from->x, to[1] = from->y, to[2] = from->z;
        }
      }
    }
    state.setTime(time_s);
  }

  // The robot's centre of mass, total mass, momentum and angular momentum
  // (about the centre of mass) and composite inertia, and its energies.
  void read_momentum(std::size_t slot, RobotReading& out) const {
    const model::TensegrityModel& model = spec.robots[robots[slot]].model;
    const auto& robot_bodies = bodies[slot];
    double mass = 0.0;
    SimTK::Vec3 com(0), momentum(0);
    for (std::size_t k = 0; k < robot_bodies.size(); ++k) {
      const SimTK::MobilizedBody& body = matter.getMobilizedBody(robot_bodies[k]);
      mass += model.rods[k].mass_kg;
      com += model.rods[k].mass_kg * body.getBodyTransform(state).p();
    }
    com /= mass;
    SimTK::Vec3 angular_momentum(0);
    Matrix3 composite_inertia{};  // plain arrays: GCC 12 flags SimTK::Mat33's constructors
    for (std::size_t k = 0; k < robot_bodies.size(); ++k) {
      const SimTK::MobilizedBody& body = matter.getMobilizedBody(robot_bodies[k]);
      const SimTK::Transform& X = body.getBodyTransform(state);
      const SimTK::SpatialVec& V = body.getBodyVelocity(state);
      const double m = model.rods[k].mass_kg;
      momentum += m * V[1];
      const SimTK::Vec3 w_body = ~X.R() * V[0];
      const SimTK::Inertia inertia = body.getBodyMassProperties(state).calcInertia();
      // about the robot's centre of mass, in Ground: the rod's own inertia turned
      // into Ground plus its point mass off the centre (parallel axes)
      const SimTK::Vec3 r = X.p() - com;
      const SimTK::Vec3 moments = inertia.getMoments();  // diagonal in the rod frame
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          double own = 0.0;  // (R I R^T)_ij
          for (int c = 0; c < 3; ++c) own += X.R()[i][c] * moments[c] * X.R()[j][c];
          composite_inertia[i][j] += own + m * ((i == j ? r.normSqr() : 0.0) - r[i] * r[j]);
          angular_momentum[i] += own * V[0][j];
        }
      }
      angular_momentum += m * SimTK::cross(r, V[1]);
      out.kinetic_energy_j += 0.5 * m * V[1].normSqr() + 0.5 * (~w_body * (inertia * w_body));
      out.gravity_energy_j += spec.gravity ? m * spec.gravity_m_s2 * X.p()[2] : 0.0;
    }
    out.centre_of_mass_m = from_simtk(com);
    out.velocity_m_s = from_simtk(momentum / mass);
    // (sum of m r x v_c vanishes about the centre of mass, so v is used as is)
    out.angular_velocity_rad_s = from_simtk(solve3(composite_inertia, angular_momentum));
  }

  void read_motion(std::size_t slot, RobotReading& out) const {
    system.realize(state, SimTK::Stage::Dynamics);  // refreshes tensions, contacts
    read_momentum(slot, out);
    for (const NodeAttachment& node : attachments[slot]) {
      const SimTK::MobilizedBody& body = matter.getMobilizedBody(bodies[slot][node.rod]);
      out.nodes_m.push_back(from_simtk(body.getBodyTransform(state) * to_simtk(node.station)));
    }
  }
};

Shard::Shard(const WorldSpec& spec, std::vector<std::size_t> robots,
             std::vector<RobotRuntime>& runtimes)
    : impl_(std::make_unique<Impl>(spec, std::move(robots), runtimes)) {}
Shard::~Shard() = default;

const std::vector<std::size_t>& Shard::robots() const { return impl_->robots; }
void Shard::step(double next_time) { impl_->step(next_time); }
void Shard::gather_kinematics(std::vector<std::vector<RodKinematics>>& kinematics) const {
  impl_->gather_kinematics(kinematics);
}
void Shard::save_rods(std::vector<RobotState>& robots) const { impl_->save_rods(robots); }
void Shard::read_rods(std::size_t slot, std::vector<RodState>& rods) const {
  impl_->read_rods(slot, rods);
}
void Shard::restore_rods(const std::vector<RobotState>& robots, double time_s) {
  impl_->restore_rods(robots, time_s);
}
void Shard::read_motion(std::size_t slot, RobotReading& out) const {
  impl_->read_motion(slot, out);
}

}  // namespace icosa::sim::world
