#include "components/builtin_components.hpp"

#include "components/demo/clock_source.hpp"
#include "components/demo/demo_commander.hpp"
#include "components/demo/demo_robot.hpp"
#include "components/demo/flow_monitor.hpp"
#include "components/world/world_component.hpp"

namespace icosa::components {

void register_builtin_components(runtime::ComponentRegistry& registry) {
  registry.add<ClockSource>("clock_source",
                            "publishes a sim clock at a real-time factor (no world needed)");
  registry.add<DemoRobot>("demo_robot",
                          "kinematic stand-in robots publishing robot and muscle state");
  registry.add<DemoCommander>("demo_commander", "periodic muscle commands for demo robots");
  registry.add<WorldComponent>(
      "world", "the Simbody world on DDS: clock, robot and muscle state; muscle commands");
  registry.add<FlowMonitor>("flow_monitor", "counts and reports samples on the robot topics");
}

}  // namespace icosa::components
