#pragma once
/// @file belief_record.hpp
/// @brief The world's record of the convoy's belief (issue 14, "a convoy brain that survives its
/// process"): it takes the convoy's escort/belief tiles (validated, from the convoy's participant
/// only) and keeps the newest of each on escort/belief_record (transient local), where a restarted
/// convoy reads them back.
#include <cstdint>
#include <set>
#include <string>

#include "escort/wire/dds.hpp"
#include "escort/wire/validate.hpp"

namespace escort::world {

class PoseInbox;

/// @brief See the file's brief.
class BeliefRecord {
 public:
  /// @brief The reader of escort/belief and the writer of escort/belief_record on @p p.
  explicit BeliefRecord(wire::Participant& p);
  /// @brief Takes the tiles that came, validated against @p limits and from @p watch's convoy
  /// (rejections counted there), and rewrites each on the record. Returns the tiles taken.
  std::size_t drain(PoseInbox& watch, const wire::Limits& limits);
  /// @brief Tiles the record holds.
  std::size_t tiles() const { return held_.size(); }

 private:
  eprosima::fastdds::dds::DataReader* belief_r_ = nullptr;
  eprosima::fastdds::dds::DataWriter* record_w_ = nullptr;
  std::set<std::uint32_t> held_;
};

}  // namespace escort::world
