// A component written outside icosa: it watches every robot's speed and warns, on the
// domain, when one rolls faster than a limit. Everything here comes from the installed SDK.
#include <cmath>
#include <cstdint>
#include <map>
#include <string>

#include "components/runtime/component.hpp"
#include "components/runtime/plugin.hpp"

namespace watcher {

class SpeedWatcher final : public icosa::components::runtime::Component {
 public:
  using Component::Component;

 private:
  struct Watch {
    bool too_fast = false;
    double last_warning_s = -1e9;
  };

  void on_configure(icosa::components::runtime::Parameters& params) override {
    max_speed_m_s_ = params.get_in_range("max_speed_m_s", 1.0, 0.0, 100.0);
    repeat_s_ = params.get_in_range("repeat_s", 2.0, 0.1, 3600.0);
    create_subscription(icosa::components::runtime::topics::robot_state,
                        [this](const icosa::msg::RobotState& state) { check(state); });
  }

  void check(const icosa::msg::RobotState& state) {
    const auto& v = state.body_velocity().linear_m_s();
    const double speed = std::hypot(v.x(), v.y());
    Watch& watch = watches_[state.robot_id()];
    // now(): the container's clock (sim time when it follows the world), never the system's.
    const double now_s = icosa::components::runtime::to_seconds(now());
    if (speed > max_speed_m_s_) {
      // Warn when it starts, then again every repeat_s while it lasts (late listeners see it).
      if (!watch.too_fast || now_s - watch.last_warning_s >= repeat_s_) {
        report(icosa::components::runtime::StatusLevel::warning,
               "robot " + std::to_string(state.robot_id()) + " is too fast: " +
                   std::to_string(speed) + " m/s > " + std::to_string(max_speed_m_s_) + " m/s");
        watch.last_warning_s = now_s;
      }
      watch.too_fast = true;
    } else if (watch.too_fast) {
      watch.too_fast = false;
      log("robot " + std::to_string(state.robot_id()) + " is back under the limit");
      if (none_too_fast()) report(icosa::components::runtime::StatusLevel::ok, "");
    }
  }

  bool none_too_fast() const {
    for (const auto& [robot, watch] : watches_) {
      if (watch.too_fast) return false;
    }
    return true;
  }

  double max_speed_m_s_ = 1.0;
  double repeat_s_ = 2.0;
  std::map<std::uint32_t, Watch> watches_;
};

}  // namespace watcher

ICOSA_COMPONENT_PLUGIN(registry) {
  registry.add<watcher::SpeedWatcher>(
      "speed_watcher", "warns when a robot rolls faster than max_speed_m_s (every repeat_s)");
}
