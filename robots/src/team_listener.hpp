#pragma once
/// @file team_listener.hpp
/// @brief The convoy's listener on the scouts' topics: their reports and, as the pose reader's
/// PeerWatch, their deaths, handed to the convoy as they come, in Fast DDS's threads.
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <vector>

#include "escort/msg/escort.h"
#include "escort/wire/validate.hpp"
#include "escort/wire/watch.hpp"
#include "report_inbox.hpp"
#include "robot_link.hpp"

namespace escort::robots {

/// @brief Listens on escort/report and escort/pose for the convoy. It must outlive the participant
/// that calls it; close() ends the deliveries before what they touch goes. Every sample is validated
/// (RobotLink::limits()); a robot id belongs to the participant that sent it first (pose or report)
/// until that participant's pose writer loses its liveliness: another's samples for it are rejected.
class TeamListener : public wire::PeerWatch {
 public:
  using Reports = std::function<void(std::vector<msg::Report>&)>;
  /// @brief Starts the deliveries: @p reports gets the samples of @p report_reader, @p deaths runs
  /// from handleDeaths(); both under @p link's lock. Until then the reports wait in the reader.
  void open(RobotLink& link, eprosima::fastdds::dds::DataReader* report_reader, Reports reports,
            std::function<void()> deaths);
  /// @brief No delivery runs after this returns (waits for a running one). Call without the lock.
  void close();
  /// @brief With the link's lock held: the convoy acts on the clock of @p tick; reports outside
  /// [tick - kReportsBehind, tick + kReportsAhead] are rejected from now on.
  void advance(std::uint64_t tick) { window_.advance(tick); }
  static constexpr std::uint64_t kReportsBehind = 64, kReportsAhead = 64;
  /// @brief With the link's lock held: the reports counted so far (issue 14).
  PatchCounter& patches() { return patches_; }
  /// @brief With the link's lock held (the main thread): rethrows a failed take of escort/pose,
  /// then handles the deaths seen since the last call.
  void handleDeaths();

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader* reader,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& status) override;

 private:
  void takePoses(eprosima::fastdds::dds::DataReader* reader);
  void takeReports(eprosima::fastdds::dds::DataReader* reader);

  /// @brief Under the link's lock: OK when the valid report @p m of @p writer may be fused.
  wire::Reason admit(const msg::Report& m, const eprosima::fastrtps::rtps::GUID_t& writer);

  RobotLink* link_ = nullptr;
  wire::IdentityTable identity_;
  wire::TickWindow window_{kReportsBehind, kReportsAhead};  // under the link's lock
  PatchCounter patches_;                                    // under the link's lock
  eprosima::fastdds::dds::DataReader* report_reader_ = nullptr;
  Reports reports_;
  std::function<void()> deaths_;
  std::atomic<bool> deaths_pending_{false};
  bool closed_ = false;  // under the link's lock
  std::mutex pose_error_mutex_;
  std::exception_ptr pose_error_;  // a failed take of escort/pose, for handleDeaths() to rethrow
};

}  // namespace escort::robots
