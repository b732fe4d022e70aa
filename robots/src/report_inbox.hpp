#pragma once
/// @file report_inbox.hpp
/// @brief The scouts' reports, buffered by (scout, tick) until the convoy fuses them.
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "escort/core/convoy.hpp"
#include "escort/msg/escort.h"

namespace escort::robots {

/// @brief The scouts' reports by (scout, tick). Filled by the report reader's listener (in Fast
/// DDS's receive thread), read by the convoy's step: both under the RobotLink's lock.
class ReportInbox {
 public:
  /// @brief Keeps @p m (a later report of the same scout and tick replaces it).
  void add(msg::Report&& m);
  /// @brief True when the report of scout @p id at @p tick is here.
  bool complete(int id, std::uint64_t tick) const { return inbox_.count({id, tick}) > 0; }
  /// @brief Takes the reports of @p ids at @p tick (those that came), or with @p everything every
  /// report held, and drops the other reports of any tick <= @p tick. Sorted by (tick, scout).
  std::vector<ScoutReport> take(const std::vector<int>& ids, std::uint64_t tick, bool everything);
  /// @brief Drops the reports of ticks outside [@p lo, @p hi] (the tick window): a flood of
  /// future ticks cannot grow the inbox.
  void purge(std::uint64_t lo, std::uint64_t hi);
  std::size_t size() const { return inbox_.size(); }

 private:
  struct Slot {
    MapPatch patch;
    std::vector<IntruderSighting> sightings;
  };
  std::map<std::pair<int, std::uint64_t>, Slot> inbox_;
};

}  // namespace escort::robots
