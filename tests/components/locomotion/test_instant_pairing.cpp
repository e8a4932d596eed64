// robot_state paired with the muscle_state of its instant, in either order of arrival; a robot
// without muscle_state is controlled on its states as they come.
#include "components/locomotion/instant_pairing.hpp"

#include <gtest/gtest.h>

#include "components/runtime/message_time.hpp"

namespace icosa::components::locomotion {
namespace {

msg::RobotState state_at(double seconds) {
  msg::RobotState state;
  state.robot_id(3);
  state.stamp(runtime::to_message_time(runtime::from_seconds(seconds)));
  return state;
}

std::int64_t ns(double seconds) { return runtime::from_seconds(seconds).count(); }

TEST(InstantPairing, WithoutMuscleStateEveryStateIsControlledOnAtOnce) {
  InstantPairing pairing;
  EXPECT_TRUE(pairing.on_state(state_at(0.0)));
  EXPECT_TRUE(pairing.on_state(state_at(0.01)));
}

TEST(InstantPairing, AStateWaitsForItsInstantsMuscleStateInEitherOrder) {
  InstantPairing pairing;
  EXPECT_FALSE(pairing.on_muscles(ns(0.0))) << "no state waits";
  EXPECT_TRUE(pairing.on_state(state_at(0.0))) << "its encoders came first";
  EXPECT_FALSE(pairing.on_state(state_at(0.01))) << "its encoders have not come yet";
  EXPECT_FALSE(pairing.on_muscles(ns(0.005))) << "another instant's encoders";
  const auto ready = pairing.on_muscles(ns(0.01));
  ASSERT_TRUE(ready);
  EXPECT_EQ(runtime::from_message_time(ready->stamp()).count(), ns(0.01));
  EXPECT_FALSE(pairing.on_muscles(ns(0.01))) << "controlled on once";
}

TEST(InstantPairing, ANewerStateReplacesAWaitingOne) {
  InstantPairing pairing;
  pairing.on_muscles(ns(0.0));
  EXPECT_FALSE(pairing.on_state(state_at(0.01)));
  EXPECT_FALSE(pairing.on_state(state_at(0.02)));  // 0.01's encoders were lost
  EXPECT_FALSE(pairing.on_muscles(ns(0.01))) << "the state of 0.01 no longer waits";
  EXPECT_TRUE(pairing.on_muscles(ns(0.02)));
}

}  // namespace
}  // namespace icosa::components::locomotion
