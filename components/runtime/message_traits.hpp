#pragma once

// Binds each generated topic type to its fastddsgen support classes, so the
// typed publisher and subscription templates can find them from the type alone.

#include "icosa/msg/clock.h"
#include "icosa/msg/clockPubSubTypes.h"
#include "icosa/msg/clockTypeObject.h"
#include "icosa/msg/component_status.h"
#include "icosa/msg/component_statusPubSubTypes.h"
#include "icosa/msg/component_statusTypeObject.h"
#include "icosa/msg/goal.h"
#include "icosa/msg/goalPubSubTypes.h"
#include "icosa/msg/goalTypeObject.h"
#include "icosa/msg/log.h"
#include "icosa/msg/logPubSubTypes.h"
#include "icosa/msg/logTypeObject.h"
#include "icosa/msg/mission_score.h"
#include "icosa/msg/mission_scorePubSubTypes.h"
#include "icosa/msg/mission_scoreTypeObject.h"
#include "icosa/msg/muscle_command.h"
#include "icosa/msg/muscle_commandPubSubTypes.h"
#include "icosa/msg/muscle_commandTypeObject.h"
#include "icosa/msg/muscle_state.h"
#include "icosa/msg/muscle_statePubSubTypes.h"
#include "icosa/msg/muscle_stateTypeObject.h"
#include "icosa/msg/path.h"
#include "icosa/msg/pathPubSubTypes.h"
#include "icosa/msg/pathTypeObject.h"
#include "icosa/msg/poi_set.h"
#include "icosa/msg/poi_setPubSubTypes.h"
#include "icosa/msg/poi_setTypeObject.h"
#include "icosa/msg/robot_state.h"
#include "icosa/msg/robot_statePubSubTypes.h"
#include "icosa/msg/robot_stateTypeObject.h"
#include "icosa/msg/task_assignment.h"
#include "icosa/msg/task_assignmentPubSubTypes.h"
#include "icosa/msg/task_assignmentTypeObject.h"

namespace icosa::runtime {

template <class Message>
struct MessageTraits;  // Specialised below for every topic type.

#define ICOSA_MESSAGE_TRAITS(Type, idl_file, keyed_by_robot)            \
  template <>                                                           \
  struct MessageTraits<::icosa::msg::Type> {                            \
    using PubSubType = ::icosa::msg::Type##PubSubType;                  \
    static constexpr bool has_robot_id = keyed_by_robot;                \
    /* Registers the XTypes type object (needed by content filters). */ \
    static void register_type_object() { register##idl_file##Types(); } \
  };

ICOSA_MESSAGE_TRAITS(Clock, clock, false)
ICOSA_MESSAGE_TRAITS(RobotState, robot_state, true)
ICOSA_MESSAGE_TRAITS(MuscleState, muscle_state, true)
ICOSA_MESSAGE_TRAITS(MuscleCommand, muscle_command, true)
ICOSA_MESSAGE_TRAITS(Goal, goal, true)
ICOSA_MESSAGE_TRAITS(Path, path, true)
ICOSA_MESSAGE_TRAITS(PoiSet, poi_set, false)
ICOSA_MESSAGE_TRAITS(TaskAssignment, task_assignment, true)
ICOSA_MESSAGE_TRAITS(MissionScore, mission_score, false)
ICOSA_MESSAGE_TRAITS(ComponentStatus, component_status, false)
ICOSA_MESSAGE_TRAITS(LogEntry, log, false)

#undef ICOSA_MESSAGE_TRAITS

}  // namespace icosa::runtime
