#pragma once
/// @file report_inbox.hpp
/// @brief The scouts' reports, buffered by (scout, tick) until the convoy fuses them.
#include <fastdds/rtps/common/Guid.h>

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

/// @brief The scouts' reports counted against each writer's sequence numbers (Report.seq: 0, 1, 2,
/// ... per writer), issue 14. A report is known to be sent once it or a later one of its writer
/// arrived: sent() is, per writer, its highest seq received + 1 (counted from its first report
/// received after countFromFirst()); reports after a writer's last one received are not known.
class PatchCounter {
 public:
  using Guid = eprosima::fastrtps::rtps::GUID_t;
  /// @brief The report @p seq of @p writer (scout @p id) arrived (a valid one, from the writer
  /// holding its id). A gap in a writer's seq is logged, once per gap.
  void count(const Guid& writer, int id, std::uint64_t seq);
  /// @brief For a convoy that joined a running mission: each writer counts from the first report
  /// received, since the ones before were written while nobody listened here.
  void countFromFirst() { from_first_ = true; }
  std::uint64_t sent() const;
  std::uint64_t received() const;

 private:
  struct Writer {
    std::uint64_t first = 0, last = 0, received = 0;
  };
  std::map<Guid, Writer> writers_;
  bool from_first_ = false;
};

}  // namespace escort::robots
