// The flop-and-roll policy file: read back to the same numbers; mistakes name their field.
#include "coordination/locomotion/flop_roll/flop_roll_policy.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "sim/config/config_error.hpp"
#include "sim/world/world_file.hpp"

namespace icosa::coordination::locomotion::flop_roll {
namespace {

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("icosa_flop_policy_" + std::to_string(::getpid()) + "_" + name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

TEST(FlopRollPolicy, ReadsBackTheNumbersItWrote) {
  FlopRollPolicy policy{"superball-openloop", 0.1, 61.25, {}, {1, 4, 7}};
  for (int m = 0; m < 24; ++m) {
    policy.lengths[0].push_back(0.7 + 0.4 / 7.0 * (m % 8));
    policy.lengths[1].push_back(1.1 - 0.4 / 3.0 * (m % 4));
  }
  const auto file = write("round", policy_text(policy));
  const FlopRollPolicy back = load_flop_roll_policy(file);
  EXPECT_EQ(policy_kind(file), "flop_roll");
  std::filesystem::remove(file);
  EXPECT_EQ(back.model, policy.model);
  EXPECT_EQ(back.episode_score_m, policy.episode_score_m);
  EXPECT_EQ(back.lengths, policy.lengths) << "17 digits: every bit";
  EXPECT_EQ(back.actuated_muscles, policy.actuated_muscles);
  EXPECT_EQ(actuated_mask(back.actuated_muscles, 24), (1u << 1) | (1u << 4) | (1u << 7));
  EXPECT_EQ(actuated_mask({}, 24), 0xFFFFFFu) << "none listed: all";
  EXPECT_NO_THROW(check_policy_fits(back, sim::world::load_model_by_name(back.model)));
}

TEST(FlopRollPolicy, MistakesNameTheirField) {
  const auto no_iso = write("noiso", "kind: flop_roll\nmodel: superball\nequilateral: [0.9]\n");
  try {
    load_flop_roll_policy(no_iso);
    ADD_FAILURE() << "read without isosceles";
  } catch (const sim::config::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("isosceles"), std::string::npos) << error.what();
  }
  std::filesystem::remove(no_iso);
  const auto typo = write("typo",
                          "kind: flop_roll\nmodel: superball\nequilateral: [0.9]\n"
                          "isosceles: [0.9]\ncontrol_period: 0.1\n");
  EXPECT_THROW(load_flop_roll_policy(typo), sim::config::ConfigError);
  std::filesystem::remove(typo);

  FlopRollPolicy short_one{
      "superball", 0.1, 0.0, {std::vector<double>(24, 0.9), std::vector<double>(23, 0.9)}, {}};
  EXPECT_THROW(check_policy_fits(short_one, sim::model::load_model_preset("superball")),
               std::invalid_argument);
  short_one.lengths[1].push_back(1.3);  // beyond the motor's range
  EXPECT_THROW(check_policy_fits(short_one, sim::model::load_model_preset("superball")),
               std::invalid_argument);
  short_one.lengths[1].back() = 0.9;
  EXPECT_NO_THROW(check_policy_fits(short_one, sim::model::load_model_preset("superball")));
  short_one.actuated_muscles = {3, 30};  // a muscle the robot lacks
  EXPECT_THROW(check_policy_fits(short_one, sim::model::load_model_preset("superball")),
               std::invalid_argument);
}

// Issue 25: an open-loop policy given where a flop-and-roll one is needed is named as the
// wrong kind, not as a flop-and-roll policy with an unknown field.
TEST(FlopRollPolicy, AnotherKindOfPolicyIsNamedByItsKind) {
  const auto openloop = write("openloop",
                              "kind: openloop\nmodel: superball\nperiod_s: 1.0\n"
                              "signals: []\n");
  try {
    load_flop_roll_policy(openloop);
    ADD_FAILURE() << "read an open-loop policy as flop and roll";
  } catch (const sim::config::ConfigError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("kind is openloop, but a flop_roll policy is needed here"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("kind"), std::string::npos) << what;
    EXPECT_EQ(what.find("period_s"), std::string::npos) << what;
  }
  std::filesystem::remove(openloop);
}

// Issue 22: a controller divides sim time by the control period in nanoseconds: 1e-10 s was
// 0 ns (SIGFPE on the first state). Periods outside [1e-4, 1e4] s name their field.
TEST(FlopRollPolicy, AControlPeriodOutsideItsRangeNamesTheField) {
  FlopRollPolicy policy{
      "superball", 0.1, 0.0, {std::vector<double>(24, 0.9), std::vector<double>(24, 0.9)}, {}};
  for (const double period : {1e-10, 0.0, -0.1, 5e-5, 2e4}) {
    policy.control_period_s = period;
    const std::string text = policy_text(policy);
    const auto line =
        1 + std::count(text.begin(), text.begin() + text.find("control_period_s"), '\n');
    const auto file = write("period", text);
    try {
      load_flop_roll_policy(file);
      ADD_FAILURE() << "control_period_s " << period << " was accepted";
    } catch (const sim::config::ConfigError& error) {
      const std::string what = error.what();
      EXPECT_NE(what.find(file.string() + ":" + std::to_string(line) + ":"), std::string::npos)
          << what;
      EXPECT_NE(what.find("field 'control_period_s'"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
    std::filesystem::remove(file);
  }
  for (const double period : {1e-4, 0.1, 1e4}) {
    policy.control_period_s = period;
    const auto file = write("period_ok", policy_text(policy));
    EXPECT_EQ(load_flop_roll_policy(file).control_period_s, period);
    std::filesystem::remove(file);
  }
}

}  // namespace
}  // namespace icosa::coordination::locomotion::flop_roll
