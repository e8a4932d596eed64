/* A robot that is not simulated by icosa, written against Cyclone DDS in C: it rolls at a
 * fixed speed toward the goal the mission gives it (topic "goal", its robot_id) and
 * publishes its own ground_truth, stamped with the mission's clock (topic "clock": the last
 * sim time received plus the wall time since; at a real-time factor of 1 that is the
 * mission's time). It publishes nothing until it has seen the clock.
 *
 *   icosa_cyclone_robot --robot-id 10 --start 15,15 [--speed 0.5] [--rate 10]
 *                       [--domain D] [--duration S]
 *
 * Domain: --domain, else $ICOSA_DOMAIN_ID, else 0. Stops on SIGINT/SIGTERM or after
 * --duration wall seconds, deleting its participant (other processes see it leave). */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "clock.h"
#include "dds/dds.h"
#include "goal.h"
#include "ground_truth.h"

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

static void usage(const char* program) {
  fprintf(stderr,
          "usage: %s --robot-id N --start X,Y [--speed M_S] [--rate HZ] [--domain D] "
          "[--duration S]\n",
          program);
}

static int fail(const char* what, dds_return_t code) {
  fprintf(stderr, "icosa_cyclone_robot: %s: %s\n", what, dds_strretcode(code));
  return 1;
}

int main(int argc, char** argv) {
  unsigned robot_id = 10;
  double x = 0.0, y = 0.0, speed = 0.5, rate = 10.0, duration = 0.0;
  int have_start = 0;
  const char* env_domain = getenv("ICOSA_DOMAIN_ID");
  long domain = env_domain ? strtol(env_domain, NULL, 10) : 0;
  for (int i = 1; i < argc; ++i) {
    const char* arg = argv[i];
    const char* value = i + 1 < argc ? argv[i + 1] : NULL;
    if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
      usage(argv[0]);
      return 0;
    }
    if (value == NULL) {
      fprintf(stderr, "icosa_cyclone_robot: %s needs a value\n", arg);
      return 2;
    }
    ++i;
    if (strcmp(arg, "--robot-id") == 0) {
      robot_id = (unsigned)strtoul(value, NULL, 10);
    } else if (strcmp(arg, "--start") == 0) {
      if (sscanf(value, "%lf,%lf", &x, &y) != 2) {
        fprintf(stderr, "icosa_cyclone_robot: --start needs X,Y (got '%s')\n", value);
        return 2;
      }
      have_start = 1;
    } else if (strcmp(arg, "--speed") == 0) {
      speed = strtod(value, NULL);
    } else if (strcmp(arg, "--rate") == 0) {
      rate = strtod(value, NULL);
    } else if (strcmp(arg, "--domain") == 0) {
      domain = strtol(value, NULL, 10);
    } else if (strcmp(arg, "--duration") == 0) {
      duration = strtod(value, NULL);
    } else {
      fprintf(stderr, "icosa_cyclone_robot: unknown option '%s'\n", arg);
      usage(argv[0]);
      return 2;
    }
  }
  if (!have_start || !(speed > 0.0) || !(rate > 0.0) || domain < 0 || domain > 232) {
    fprintf(stderr,
            "icosa_cyclone_robot: needs --start X,Y, a positive --speed and --rate, "
            "and a domain in 0-232\n");
    return 2;
  }
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);

  const dds_entity_t participant = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (participant < 0) return fail("dds_create_participant", participant);
  const dds_entity_t state_topic =
      dds_create_topic(participant, &icosa_msg_GroundTruth_desc, "ground_truth", NULL, NULL);
  const dds_entity_t goal_topic =
      dds_create_topic(participant, &icosa_msg_Goal_desc, "goal", NULL, NULL);
  const dds_entity_t clock_topic =
      dds_create_topic(participant, &icosa_msg_Clock_desc, "clock", NULL, NULL);
  if (state_topic < 0 || goal_topic < 0 || clock_topic < 0) return fail("dds_create_topic", -1);

  /* icosa's QoS presets: sensor_data (ground_truth, clock) best effort, keep last 5;
   * command (goal) reliable, keep last 10; both volatile. */
  dds_qos_t* sensor = dds_create_qos();
  dds_qset_reliability(sensor, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(sensor, DDS_HISTORY_KEEP_LAST, 5);
  dds_qset_durability(sensor, DDS_DURABILITY_VOLATILE);
  dds_qos_t* command = dds_create_qos();
  dds_qset_reliability(command, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(command, DDS_HISTORY_KEEP_LAST, 10);
  dds_qset_durability(command, DDS_DURABILITY_VOLATILE);
  const dds_entity_t writer = dds_create_writer(participant, state_topic, sensor, NULL);
  const dds_entity_t clock_reader = dds_create_reader(participant, clock_topic, sensor, NULL);
  const dds_entity_t goal_reader = dds_create_reader(participant, goal_topic, command, NULL);
  dds_delete_qos(sensor);
  dds_delete_qos(command);
  if (writer < 0 || clock_reader < 0 || goal_reader < 0)
    return fail("dds_create_reader/writer", -1);

  printf("icosa_cyclone_robot: robot %u on domain %ld at (%.2f, %.2f), rolling at %.2f m/s\n",
         robot_id, domain, x, y, speed);
  fflush(stdout);

  int have_clock = 0, have_goal = 0;
  double clock_s = 0.0, clock_at = 0.0, goal_x = x, goal_y = y, tolerance = 1.0;
  double heading = 0.0, vx = 0.0, vy = 0.0;
  const double period = 1.0 / rate, started = monotonic_s();
  long published = 0;
  while (!stop_requested && (duration <= 0.0 || monotonic_s() - started < duration)) {
    icosa_msg_Clock clock_sample;
    void* clock_samples[1] = {&clock_sample};
    dds_sample_info_t info;
    while (dds_take(clock_reader, clock_samples, &info, 1, 1) > 0) {
      if (!info.valid_data) continue;
      clock_s = seconds_of(clock_sample.sim_time);
      clock_at = monotonic_s();
      have_clock = 1;
    }
    icosa_msg_Goal goal;
    void* goal_samples[1] = {&goal};
    while (dds_take(goal_reader, goal_samples, &info, 1, 1) > 0) {
      if (!info.valid_data || goal.robot_id != robot_id) continue;
      if (!have_goal || goal.target_m.x != goal_x || goal.target_m.y != goal_y) {
        printf("icosa_cyclone_robot: goal (%.2f, %.2f)\n", goal.target_m.x, goal.target_m.y);
        fflush(stdout);
      }
      goal_x = goal.target_m.x;
      goal_y = goal.target_m.y;
      tolerance = goal.tolerance_m > 0.0 ? goal.tolerance_m : 1.0;
      have_goal = 1;
    }
    /* Roll one period toward the goal, stopping within its tolerance. */
    const double dx = goal_x - x, dy = goal_y - y, distance = hypot(dx, dy);
    vx = vy = 0.0;
    if (have_goal && distance > tolerance) {
      const double step = fmin(speed * period, distance);
      heading = atan2(dy, dx);
      x += step * cos(heading);
      y += step * sin(heading);
      vx = speed * cos(heading);
      vy = speed * sin(heading);
    }
    if (have_clock) {
      icosa_msg_GroundTruth state;
      memset(&state, 0, sizeof state);
      state.robot_id = robot_id;
      state.stamp = time_of(clock_s + (monotonic_s() - clock_at));
      state.body_pose.position_m.x = x;
      state.body_pose.position_m.y = y;
      state.body_pose.position_m.z = 0.7;
      state.body_pose.orientation.w = cos(0.5 * heading);
      state.body_pose.orientation.z = sin(0.5 * heading);
      state.body_velocity.linear_m_s.x = vx;
      state.body_velocity.linear_m_s.y = vy;
      state.base_face = -1;
      const dds_return_t written = dds_write(writer, &state);
      if (written < 0) return fail("dds_write", written);
      ++published;
    }
    const struct timespec pause = {0, (long)(period * 1e9)};
    while (nanosleep(&pause, NULL) != 0 && errno == EINTR && !stop_requested) {
    }
  }
  printf("icosa_cyclone_robot: stopped after %ld states, at (%.2f, %.2f)\n", published, x, y);
  dds_delete(participant);
  return 0;
}
