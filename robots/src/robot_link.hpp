#pragma once
/// @file robot_link.hpp
/// @brief What every robot process shares: its participant, the terrain it assembles from the
/// world's tiles, the clock it steps on, its pose writer (hello, per-tick poses, liveliness), and
/// the watch on the world (a dead world makes the robot stop with a clear message).
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "escort/core/error.hpp"
#include "escort/core/mission_params.hpp"
#include "escort/core/terrain.hpp"
#include "escort/idl/convert.hpp"
#include "escort/idl/dds.hpp"
#include "escort/idl/escort.h"

namespace escort::robots {

/// @brief The world went away (its clock writer unmatched for a few seconds, or never came).
class WorldLost : public Error {
 public:
  using Error::Error;
};

class RobotLink {
 public:
  /// @brief Joins @p domain as robot @p robot_id; waits at most @p wait_s for the world.
  RobotLink(int domain, int robot_id, double wait_s);

  dds::Participant& participant() { return *participant_; }
  int id() const { return id_; }

  /// @brief Assembles the terrain from escort/terrain. @throws WorldLost after wait_s.
  TerrainMap waitTerrain();
  /// @brief The next clock sample (in tick order), or nullopt after @p timeout_s. Asserts the pose
  /// writer's liveliness while it waits. @throws WorldLost when the world has gone.
  std::optional<msg::Clock> nextClock(double timeout_s);
  /// @brief Announces the robot (pose with HELLO_TICK).
  void hello(const RobotState& s);
  /// @brief Keeps liveliness asserted and the world watched while the robot waits for something else.
  void idle();
  void publishPose(const RobotState& s, std::uint64_t tick);

  /// @brief The pose of @p id in a clock (its pose at tick k-1), if any.
  static std::optional<RobotState> poseIn(const msg::Clock& c, int id);
  static bool inRoster(const msg::Clock& c, int id);

 private:
  void keepAlive();
  void checkWorld();

  int id_;
  double wait_s_;
  std::unique_ptr<dds::Participant> participant_;
  eprosima::fastdds::dds::DataReader *terrain_r_ = nullptr, *clock_r_ = nullptr;
  eprosima::fastdds::dds::DataWriter* pose_w_ = nullptr;
  std::chrono::steady_clock::time_point last_assert_, unmatched_since_, started_;
  bool world_seen_ = false;
  bool unmatched_ = false;
};

}  // namespace escort::robots
