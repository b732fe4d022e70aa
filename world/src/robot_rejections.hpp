#pragma once
/// @file robot_rejections.hpp
/// @brief What the robots refused (issue 14, "rejections counted per topic and reason in
/// escort/status"): each robot writes its own counts on escort/rejections; the world takes them,
/// validated and from the participant bound to the robot's id only, and lists them beside its own
/// as "TOPIC@ROBOT" (e.g. "escort/clock@scout-3") in escort/status and the report.
#include <map>
#include <string>

#include "escort/wire/dds.hpp"
#include "escort/wire/validate.hpp"

namespace escort::world {

class PoseInbox;

/// @brief See the file's brief.
class RobotRejections {
 public:
  /// @brief The reader of escort/rejections on @p p.
  explicit RobotRejections(wire::Participant& p);
  /// @brief Takes the samples that came: validated against @p limits and from the participant that
  /// holds the robot's id in @p watch (a forgery is counted there); a sample for an id nobody holds
  /// (a robot gone) cannot be told from a forgery and is dropped uncounted.
  void drain(PoseInbox& watch, const wire::Limits& limits);
  /// @brief @p own (the world's counts) with every robot's latest counts added as "TOPIC@ROBOT".
  wire::Rejections::Snapshot merged(wire::Rejections::Snapshot own) const;

 private:
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::map<int, wire::Rejections::Snapshot> latest_;  // robot id -> its counts
};

/// @brief "convoy" for id 0, "scout-N" otherwise: the suffix of a robot's rejection topics.
std::string robotLabel(int robot_id);

}  // namespace escort::world
