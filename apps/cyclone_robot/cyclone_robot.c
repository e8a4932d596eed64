/* A robot that is not simulated by icosa, written against Cyclone DDS in C: a kinematic
 * SUPERball that rolls by flops toward the goal the mission gives it (topic "goal", its
 * robot_id) and publishes what a real SUPERball's end caps measure, so that icosa estimates
 * its state from its sensors as it does for a simulated robot (docs/missions.md, "Robots from
 * elsewhere"; the topic contract: docs/sensing.md).
 *
 * The body is the `superball` model's hull at its rest shape, rigid (superball_hull.c), on
 * flat ground; each flop turns it about an edge of its base face until the next face lands,
 * with an average speed of --speed (roller.h). It publishes, stamped with the mission's clock
 * (topic "clock": the last sim time received plus the wall time since; at a real-time factor
 * of 1 that is the mission's time), and nothing until it has seen the clock:
 *   - end_cap_sensors, 100 Hz, one sample per end cap: specific force, angular rate and
 *     magnetic field in the end cap's IMU frame (sim/sensors/mounting.hpp) from the rigid
 *     body's kinematics, with datasheet noise (end_cap_readings.c); its two carried cables
 *     (sim::sensors::carried_cables) at the rest shape's tension (55.7 N) and rest length
 *     (0.9 m), torque 0 (the motors are not modelled: they never move); the pressure switch
 *     pressed for the end caps on the ground (the base face's three at rest, the hinge's two
 *     while tipping); every *_ok true.
 *   - battery_state, 1 Hz per end cap: an idle draw of 2 W from 70 Wh (docs/sensing.md).
 *   - ground_truth, --rate Hz (10): its true pose, as a lab's motion capture would publish it.
 *     No controller reads it (they read the estimator's robot_state); the mission scorer
 *     counts and scores robots from it, and the viewer draws them from it.
 *
 *   icosa_cyclone_robot --robot-id 10 --start 15,15.5 [--speed 0.5] [--rate 10]
 *                       [--domain D] [--duration S]
 *
 * --start is where its centre stands, resting on face 1 (give the estimator the same start_m).
 * Domain: --domain, else $ICOSA_DOMAIN_ID, else 0. Stops on SIGINT/SIGTERM or after
 * --duration wall seconds, deleting its participant (other processes see it leave). */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "battery_state.h"
#include "clock.h"
#include "dds/dds.h"
#include "end_cap_readings.h"
#include "end_cap_sensors.h"
#include "goal.h"
#include "ground_truth.h"

static const double kSensorRateHz = 100.0;      /* SUPERball's firmware (dissertation Table 7.1) */
static const double kBatteryRateHz = 1.0;       /* docs/sensing.md */
static const double kCapacityJ = 70.0 * 3600.0; /* about 70 Wh per end cap (7.4) */
static const double kIdleW = 2.0;               /* microcontroller, IMU and radio (sensing.md) */
static const double kWeightN = HULL_RODS * HULL_ROD_MASS_KG * 9.81;
/* Ten periods of the world's default 10 Hz clock: without a clock sample for this long the
 * mission's time has stalled or ended, and the robot waits for it rather than run ahead. */
static const double kMaxAheadS = 1.0;

static volatile sig_atomic_t stop_requested = 0;
static void on_signal(int sig) {
  (void)sig;
  stop_requested = 1;
}

static double monotonic_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double seconds_of(icosa_msg_Time t) { return (double)t.sec + 1e-9 * (double)t.nanosec; }

static icosa_msg_Time time_of(double s) {
  icosa_msg_Time t;
  t.sec = (int32_t)floor(s);
  t.nanosec = (uint32_t)llround((s - floor(s)) * 1e9);
  if (t.nanosec >= 1000000000u) {
    t.sec += 1;
    t.nanosec -= 1000000000u;
  }
  return t;
}

static icosa_msg_Vector3 msg_vector(vec3 v) {
  icosa_msg_Vector3 out = {v.x, v.y, v.z};
  return out;
}

typedef struct {
  unsigned robot_id;
  double x, y, speed, rate, duration;
  int have_start;
  long domain;
} options;

static void usage(const char* program) {
  fprintf(stderr,
          "usage: %s --robot-id N --start X,Y [--speed M_S] [--rate HZ] [--domain D] "
          "[--duration S]\n",
          program);
}

/* One option and its value; 0 when it is known and well formed, 2 (a usage error) if not. */
static int parse_option(options* o, const char* arg, const char* value) {
  if (strcmp(arg, "--robot-id") == 0) {
    o->robot_id = (unsigned)strtoul(value, NULL, 10);
  } else if (strcmp(arg, "--start") == 0) {
    if (sscanf(value, "%lf,%lf", &o->x, &o->y) != 2) {
      fprintf(stderr, "icosa_cyclone_robot: --start needs X,Y (got '%s')\n", value);
      return 2;
    }
    o->have_start = 1;
  } else if (strcmp(arg, "--speed") == 0) {
    o->speed = strtod(value, NULL);
  } else if (strcmp(arg, "--rate") == 0) {
    o->rate = strtod(value, NULL);
  } else if (strcmp(arg, "--domain") == 0) {
    o->domain = strtol(value, NULL, 10);
  } else if (strcmp(arg, "--duration") == 0) {
    o->duration = strtod(value, NULL);
  } else {
    fprintf(stderr, "icosa_cyclone_robot: unknown option '%s'\n", arg);
    return 2;
  }
  return 0;
}

/* -1: run; otherwise the exit code (0 after --help). */
static int parse_options(int argc, char** argv, options* o) {
  const char* env_domain = getenv("ICOSA_DOMAIN_ID");
  *o = (options){10, 0.0, 0.0, 0.5, 10.0, 0.0, 0, env_domain ? strtol(env_domain, NULL, 10) : 0};
  for (int i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      usage(argv[0]);
      return 0;
    }
    if (i + 1 >= argc) {
      fprintf(stderr, "icosa_cyclone_robot: %s needs a value\n", argv[i]);
      return 2;
    }
    if (parse_option(o, argv[i], argv[i + 1]) != 0) {
      usage(argv[0]);
      return 2;
    }
    ++i;
  }
  if (!o->have_start || !(o->speed > 0.0) || !(o->rate > 0.0) || o->domain < 0 || o->domain > 232) {
    fprintf(stderr,
            "icosa_cyclone_robot: needs --start X,Y, a positive --speed and --rate, "
            "and a domain in 0-232\n");
    return 2;
  }
  return -1;
}

typedef struct {
  dds_entity_t participant, waitset;
  dds_entity_t truth_writer, sensor_writer, battery_writer, clock_reader, goal_reader;
} dds_io;

static int fail(const char* what, dds_return_t code) {
  fprintf(stderr, "icosa_cyclone_robot: %s: %s\n", what, dds_strretcode(code));
  return 1;
}

/* icosa's QoS presets (docs/runtime.md): sensor_data best effort, keep last 5; command
 * reliable, keep last 10; both volatile. */
static dds_qos_t* preset_qos(int reliable) {
  dds_qos_t* qos = dds_create_qos();
  if (reliable) {
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  } else {
    dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  }
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, reliable ? 10 : 5);
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  return qos;
}

static dds_entity_t endpoint(dds_entity_t participant, const dds_topic_descriptor_t* type,
                             const char* name, int writer, int reliable) {
  const dds_entity_t topic = dds_create_topic(participant, type, name, NULL, NULL);
  if (topic < 0) return topic;
  dds_qos_t* qos = preset_qos(reliable);
  const dds_entity_t entity = writer ? dds_create_writer(participant, topic, qos, NULL)
                                     : dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  return entity;
}

/* The readers wake a waitset, so a clock sample is timed when it arrives, not at the next
 * tick: the estimator takes samples up to 20 ms late, and a stamp 10 ms behind eats half. */
static int watch(dds_io* io, dds_entity_t reader) {
  const dds_entity_t condition = dds_create_readcondition(reader, DDS_ANY_STATE);
  if (condition < 0) return condition;
  return dds_waitset_attach(io->waitset, condition, reader);
}

static int open_dds(long domain, dds_io* io) {
  io->participant = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (io->participant < 0) return fail("dds_create_participant", io->participant);
  const dds_entity_t p = io->participant;
  io->truth_writer = endpoint(p, &icosa_msg_GroundTruth_desc, "ground_truth", 1, 0);
  io->sensor_writer = endpoint(p, &icosa_msg_EndCapSensors_desc, "end_cap_sensors", 1, 0);
  io->battery_writer = endpoint(p, &icosa_msg_BatteryState_desc, "battery_state", 1, 0);
  io->clock_reader = endpoint(p, &icosa_msg_Clock_desc, "clock", 0, 0);
  io->goal_reader = endpoint(p, &icosa_msg_Goal_desc, "goal", 0, 1);
  if (io->truth_writer < 0 || io->sensor_writer < 0 || io->battery_writer < 0 ||
      io->clock_reader < 0 || io->goal_reader < 0) {
    return fail("dds_create_topic/reader/writer", DDS_RETCODE_ERROR);
  }
  io->waitset = dds_create_waitset(p);
  if (io->waitset < 0) return fail("dds_create_waitset", io->waitset);
  if (watch(io, io->clock_reader) < 0 || watch(io, io->goal_reader) < 0) {
    return fail("dds_waitset_attach", DDS_RETCODE_ERROR);
  }
  return 0;
}

typedef struct {
  int have_clock, have_goal;
  double clock_s, clock_at, goal_x, goal_y, tolerance;
} inputs;

static void take_clock(const dds_io* io, inputs* in) {
  icosa_msg_Clock sample;
  void* samples[1] = {&sample};
  dds_sample_info_t info;
  while (dds_take(io->clock_reader, samples, &info, 1, 1) > 0) {
    if (!info.valid_data) continue;
    in->clock_s = seconds_of(sample.sim_time);
    in->clock_at = monotonic_s();
    in->have_clock = 1;
  }
}

static void take_goals(const dds_io* io, unsigned robot_id, inputs* in) {
  icosa_msg_Goal goal;
  void* samples[1] = {&goal};
  dds_sample_info_t info;
  while (dds_take(io->goal_reader, samples, &info, 1, 1) > 0) {
    if (!info.valid_data || goal.robot_id != robot_id) continue;
    if (!in->have_goal || goal.target_m.x != in->goal_x || goal.target_m.y != in->goal_y) {
      printf("icosa_cyclone_robot: goal (%.2f, %.2f)\n", goal.target_m.x, goal.target_m.y);
      fflush(stdout);
    }
    in->goal_x = goal.target_m.x;
    in->goal_y = goal.target_m.y;
    in->tolerance = goal.tolerance_m > 0.0 ? goal.tolerance_m : 1.0;
    in->have_goal = 1;
  }
}

typedef struct {
  unsigned id;
  roller body;
  noise_stream noise;
  double last_s, first_s, next_truth_s, next_battery_s;
  long truths, epochs;
} robot;

/* One end cap's 100 Hz sample (docs/sensing.md's end_cap_sensors). */
static icosa_msg_EndCapSensors end_cap_sample(robot* r, const roller_motion* motion, int n,
                                              icosa_msg_Time stamp) {
  icosa_msg_EndCapSensors s;
  memset(&s, 0, sizeof s);
  s.robot_id = r->id;
  s.end_cap = (uint16_t)n;
  s.stamp = stamp;
  const imu_reading imu = end_cap_imu(motion, n, &r->noise);
  s.specific_force_m_s2 = msg_vector(imu.specific_force_m_s2);
  s.angular_rate_rad_s = msg_vector(imu.angular_rate_rad_s);
  s.magnetic_field_ut = msg_vector(imu.magnetic_field_ut);
  s.imu_ok = true;
  for (int c = 0; c < 2; ++c) {
    const cable_reading cable = end_cap_cable(hull_carried[n][c], &r->noise);
    s.cable[c] = (uint16_t)hull_carried[n][c];
    s.tension_n[c] = cable.tension_n;
    s.rest_length_m[c] = cable.rest_length_m;
    s.motor_torque_n_m[c] = 0.0;
    s.tension_ok[c] = s.motor_ok[c] = true;
  }
  s.contact = motion->in_contact[n] != 0;
  s.contact_ok = true;
  return s;
}

static int publish_end_caps(const dds_io* io, robot* r, const roller_motion* motion,
                            icosa_msg_Time stamp) {
  for (int n = 0; n < HULL_NODES; ++n) {
    const icosa_msg_EndCapSensors s = end_cap_sample(r, motion, n, stamp);
    const dds_return_t written = dds_write(io->sensor_writer, &s);
    if (written < 0) return fail("dds_write end_cap_sensors", written);
  }
  ++r->epochs;
  return 0;
}

static int publish_batteries(const dds_io* io, robot* r, double t_s) {
  const double used_j = kIdleW * (t_s - r->first_s);
  for (int n = 0; n < HULL_NODES; ++n) {
    icosa_msg_BatteryState b;
    memset(&b, 0, sizeof b);
    b.robot_id = r->id;
    b.end_cap = (uint16_t)n;
    b.stamp = time_of(t_s);
    b.state_of_charge = fmax(0.0, 1.0 - used_j / kCapacityJ);
    b.energy_used_j = used_j;
    b.power_w = kIdleW;
    const dds_return_t written = dds_write(io->battery_writer, &b);
    if (written < 0) return fail("dds_write battery_state", written);
  }
  return 0;
}

/* The truth, as motion capture would see it; each end cap on the ground bears an equal share
 * of the weight (the kinematic body has no contact model). */
static int publish_truth(const dds_io* io, robot* r, const roller_motion* m, icosa_msg_Time st) {
  icosa_msg_GroundTruth g;
  memset(&g, 0, sizeof g);
  g.robot_id = r->id;
  g.stamp = st;
  double q[4];
  m3_to_quaternion(&m->orientation, q);
  g.body_pose.position_m = msg_vector(m->centre_m);
  g.body_pose.orientation = (icosa_msg_Quaternion){q[0], q[1], q[2], q[3]};
  g.body_velocity.linear_m_s = msg_vector(m->velocity_m_s);
  g.body_velocity.angular_rad_s = msg_vector(m->angular_velocity_rad_s);
  for (int n = 0; n < HULL_NODES; ++n) {
    g.rod_end_positions_m[n] = msg_vector(roller_node_position(m, n));
    g.rod_end_in_contact[n] = m->in_contact[n] != 0;
    g.rod_end_contact_force_n[n] = m->in_contact[n] ? kWeightN / m->contacts : 0.0;
  }
  g.base_face = (int16_t)m->base_face;
  const dds_return_t written = dds_write(io->truth_writer, &g);
  if (written < 0) return fail("dds_write ground_truth", written);
  ++r->truths;
  return 0;
}

/* The next instant of a periodic topic: one period on, or from now after a stall. */
static double next_due(double due_s, double period_s, double t_s) {
  return due_s + period_s > t_s ? due_s + period_s : t_s + period_s;
}

/* One 100 Hz instant: move on to the mission's time now and publish what is due then. The
 * stamps only increase: after the mission's clock has run slow (it resets the extrapolation
 * back), instants are skipped until it is past the last one. */
static int tick(const dds_io* io, const inputs* in, const options* o, robot* r) {
  const double since_clock_s = monotonic_s() - in->clock_at;
  if (!in->have_clock || since_clock_s > kMaxAheadS) return 0;
  const double t_s = in->clock_s + since_clock_s;
  if (r->epochs > 0 && t_s <= r->last_s + 1e-4) return 0;
  if (r->epochs == 0) r->first_s = r->next_truth_s = r->next_battery_s = t_s;
  r->last_s = t_s;
  if (in->have_goal) roller_update(&r->body, in->goal_x, in->goal_y, in->tolerance, o->speed, t_s);
  roller_motion motion;
  roller_at(&r->body, t_s, &motion);
  const icosa_msg_Time stamp = time_of(t_s);
  if (publish_end_caps(io, r, &motion, stamp) != 0) return 1;
  if (t_s >= r->next_battery_s) {
    if (publish_batteries(io, r, t_s) != 0) return 1;
    r->next_battery_s = next_due(r->next_battery_s, 1.0 / kBatteryRateHz, t_s);
  }
  if (t_s >= r->next_truth_s) {
    if (publish_truth(io, r, &motion, stamp) != 0) return 1;
    r->next_truth_s = next_due(r->next_truth_s, 1.0 / o->rate, t_s);
  }
  return 0;
}

/* Waits for the next 100 Hz instant, taking the clock and goals the moment they arrive. */
static int run(const dds_io* io, const options* o, robot* r) {
  inputs in = {0, 0, 0.0, 0.0, o->x, o->y, 1.0};
  const double period = 1.0 / kSensorRateHz, started = monotonic_s();
  double next_tick = started;
  while (!stop_requested && (o->duration <= 0.0 || monotonic_s() - started < o->duration)) {
    const double wait = next_tick - monotonic_s();
    dds_waitset_wait(io->waitset, NULL, 0, wait > 0.0 ? (dds_duration_t)(wait * 1e9) : 0);
    take_clock(io, &in);
    take_goals(io, r->id, &in);
    const double now = monotonic_s();
    if (now < next_tick) continue;
    next_tick = next_due(next_tick, period, now);
    if (tick(io, &in, o, r) != 0) return 1;
  }
  return 0;
}

int main(int argc, char** argv) {
  options o;
  const int parsed = parse_options(argc, argv, &o);
  if (parsed >= 0) return parsed;
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  dds_io io;
  if (open_dds(o.domain, &io) != 0) return 1;
  robot r;
  memset(&r, 0, sizeof r);
  r.id = o.robot_id;
  r.noise.state = 0x5EBA11u + o.robot_id; /* one stream per robot id: runs repeat */
  roller_init(&r.body, o.x, o.y);
  printf("icosa_cyclone_robot: robot %u on domain %ld at (%.2f, %.2f), rolling at %.2f m/s\n",
         o.robot_id, o.domain, o.x, o.y, o.speed);
  fflush(stdout);
  const int failed = run(&io, &o, &r);
  printf(
      "icosa_cyclone_robot: stopped after %ld states and %ld sensor instants, %ld flops, "
      "at (%.2f, %.2f)\n",
      r.truths, r.epochs, r.body.flops, r.body.centre_m.x, r.body.centre_m.y);
  dds_delete(io.participant);
  return failed;
}
