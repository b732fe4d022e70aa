#pragma once
/// @file belief_share.hpp
/// @brief A convoy brain that survives its process (issue 14): the convoy shares its fused belief
/// with the world as escort/belief tiles (only the tiles that changed, every half second), the
/// world keeps the newest of each on escort/belief_record (transient local), and a restarted convoy
/// reads that record back before it says hello.
#include <chrono>
#include <cstdint>

#include "escort/core/belief_map.hpp"
#include "escort/core/mission_params.hpp"
#include "escort/wire/mission.hpp"
#include "robot_link.hpp"

namespace escort::robots {

/// @brief The convoy's side of the belief record (see the file's brief).
class BeliefShare {
 public:
  /// @brief How often the changed tiles are written.
  static constexpr std::chrono::milliseconds kPeriod{500};

  /// @brief Creates the writer of escort/belief and the reader of escort/belief_record on @p link's
  /// participant. @throws Error when DDS fails.
  explicit BeliefShare(RobotLink& link);
  /// @brief The known cells of the world's record of the belief (validated tiles, from the world's
  /// participant only): empty for a new mission, whose record is empty. Waits at most @p max_s for
  /// the record writer, then for the tiles it holds (tiles_known). Call after RobotLink::join().
  MapPatch restore(double max_s);
  /// @brief Writes the tiles of @p belief that changed since the last write, if kPeriod has passed.
  /// Returns the number written. @throws Error when a write fails.
  std::size_t share(const BeliefMap& belief, std::uint64_t tick);

 private:
  RobotLink& link_;
  eprosima::fastdds::dds::DataWriter* belief_w_ = nullptr;
  eprosima::fastdds::dds::DataReader* record_r_ = nullptr;
  wire::BeliefDiff diff_;
  std::chrono::steady_clock::time_point last_share_{};
};

}  // namespace escort::robots
