#include "components/builtin_components.hpp"

#include "components/abstract_world/abstract_world_component.hpp"
#include "components/coordinator/helm_coordinator.hpp"
#include "components/coordinator/poi_source.hpp"
#include "components/demo/clock_source.hpp"
#include "components/demo/demo_commander.hpp"
#include "components/demo/demo_robot.hpp"
#include "components/demo/flow_monitor.hpp"
#include "components/locomotion/flop_roll_locomotion.hpp"
#include "components/locomotion/openloop_locomotion.hpp"
#include "components/mission/mission_scorer.hpp"
#include "components/router/router_component.hpp"
#include "components/sensing/state_estimator_component.hpp"
#include "components/world/world_component.hpp"

namespace icosa::components {

void register_builtin_components(runtime::ComponentRegistry& registry) {
  registry.add<demo::ClockSource>("clock_source",
                                  "publishes a sim clock at a real-time factor (no world needed)");
  registry.add<demo::DemoRobot>("demo_robot",
                                "kinematic stand-in robots publishing robot and muscle state");
  registry.add<demo::DemoCommander>("demo_commander", "periodic muscle commands for demo robots");
  registry.add<world::WorldComponent>(
      "world",
      "the Simbody world on DDS: clock, ground truth, end-cap sensors, muscle state; muscle "
      "commands");
  registry.add<locomotion::OpenLoopLocomotion>(
      "openloop_locomotion",
      "plays an open-loop rolling policy (icosa learn roll) on one robot: muscle commands");
  registry.add<locomotion::FlopRollLocomotion>(
      "flop_roll_locomotion",
      "rolls one robot to its goal or along its path by flop and roll (contact sensing): "
      "muscle commands");
  registry.add<demo::FlowMonitor>("flow_monitor", "counts and reports samples on the robot topics");
  registry.add<abstract_world::AbstractWorldComponent>(
      "abstract_world",
      "low-fidelity world of fixed-speed rolling robots: clock, robot state; goals");
  registry.add<coordinator::PoiSource>("poi_source",
                                       "publishes a mission's points of interest (latched)");
  registry.add<coordinator::HelmCoordinator>(
      "helm_coordinator",
      "assigns robots to POIs with a learned HELM policy: task assignments, goals");
  registry.add<router::RouterComponent>(
      "router", "routes each robot to its assigned POI around the obstacles (OMPL): paths, goals");
  registry.add<sensing::StateEstimatorComponent>(
      "state_estimator",
      "estimates each robot's state from its end caps' sensors (or copies ground truth): "
      "robot_state");
  registry.add<mission::MissionScorer>(
      "mission_scorer",
      "scores a mission (G of eq. 6.1, POIs observed): mission_score, summary, picture");
}

}  // namespace icosa::components
