#include "team_listener.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>

#include "escort/wire/dds.hpp"
#include "escort/wire/take.hpp"

namespace escort::robots {

namespace fdds = eprosima::fastdds::dds;

void TeamListener::open(RobotLink& link, fdds::DataReader* report_reader, Reports reports,
                        std::function<void()> deaths) {
  link_ = &link;
  report_reader_ = report_reader;
  window_ = wire::TickWindow(kReportsBehind, kReportsAhead, link.limits().max_tick);
  reports_ = std::move(reports);
  deaths_ = std::move(deaths);
}

void TeamListener::close() {
  if (!link_) return;
  auto held = link_->lock();
  closed_ = true;
}

void TeamListener::on_data_available(fdds::DataReader* reader) {
  if (!link_) return;  // before open(): the samples wait in the reader
  if (reader == report_reader_)
    takeReports(reader);
  else
    takePoses(reader);
}

// escort/pose: learns which writer is which robot, if that robot's id is its participant's.
// Without the link's lock (see on_liveliness_changed).
void TeamListener::takePoses(fdds::DataReader* reader) {
  const auto bad = [this](const fdds::SampleInfo& info) {
    link_->reject(wire::topic::kPose, wire::Reason::UNDECODABLE, info.sample_identity.writer_guid());
  };
  try {
    wire::takeEach<msg::RobotPose>(
        reader,
        [this](msg::RobotPose& pose, const fdds::SampleInfo& info) {
          const auto& writer = info.sample_identity.writer_guid();
          auto r = wire::validate(pose, link_->limits());
          if (r == wire::Reason::OK) r = identity_.claim(pose.robot_id(), writer);
          if (r != wire::Reason::OK) return link_->reject(wire::topic::kPose, r, writer);
          bind(info.publication_handle, pose.robot_id());
        },
        bad);
  } catch (...) {  // a death could go unseen: the main thread ends the convoy
    {
      std::lock_guard<std::mutex> held(pose_error_mutex_);
      if (!pose_error_) pose_error_ = std::current_exception();
    }
    link_->notify();
  }
}

// Counted when it comes from the writer holding its id, stale or not: a report outside the tick
// window (a stalled scout's) arrived all the same.
wire::Reason TeamListener::admit(const msg::Report& m, const eprosima::fastrtps::rtps::GUID_t& writer) {
  if (auto r = window_.check(m.tick()); r != wire::Reason::OK) {
    if (identity_.check(m.robot_id(), writer) == wire::Reason::OK) patches_.count(writer, m.robot_id(), m.seq());
    return r;
  }
  auto r = identity_.claim(m.robot_id(), writer);
  if (r == wire::Reason::OK) patches_.count(writer, m.robot_id(), m.seq());
  return r;
}

// Nothing may escape into Fast DDS's thread: a failure goes to the main thread through the link.
// Validated here, outside the lock; the tick window and the identity under it.
void TeamListener::takeReports(fdds::DataReader* reader) {
  std::vector<msg::Report> got;
  std::vector<eprosima::fastrtps::rtps::GUID_t> writers;
  std::exception_ptr error;
  try {
    wire::takeEach<msg::Report>(
        reader,
        [&](msg::Report& m, const fdds::SampleInfo& info) {
          const auto& writer = info.sample_identity.writer_guid();
          if (auto r = wire::validate(m, link_->limits()); r != wire::Reason::OK)
            return link_->reject(wire::topic::kReport, r, writer);
          got.push_back(std::move(m));
          writers.push_back(writer);
        },
        [&](const fdds::SampleInfo& info) {
          link_->reject(wire::topic::kReport, wire::Reason::UNDECODABLE, info.sample_identity.writer_guid());
        });
  } catch (...) {
    error = std::current_exception();
  }
  if (got.empty() && !error) return;
  auto held = link_->lock();
  if (closed_) return;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (auto r = admit(got[i], writers[i]); r != wire::Reason::OK) {
      link_->reject(wire::topic::kReport, r, writers[i]);
      continue;
    }
    if (kept != i) got[kept] = std::move(got[i]);
    ++kept;
  }
  got.resize(kept);
  try {
    if (!got.empty()) reports_(got);
    if (error) std::rethrow_exception(error);
  } catch (...) {
    closed_ = true;
    link_->fail(std::current_exception());
  }
}

// A death is handed to the main thread: Fast DDS calls this holding locks that the main thread's
// own pose writes need (the convoy reads escort/pose too), so taking the link's lock here could
// deadlock against keepAlive().
void TeamListener::on_liveliness_changed(fdds::DataReader* reader, const fdds::LivelinessChangedStatus& status) {
  PeerWatch::on_liveliness_changed(reader, status);
  // The ids of a participant whose pose writer is lost or gone are free again (a restart, a rejoin).
  const bool dead = status.not_alive_count_change > 0 || status.alive_count_change < 0;
  if (dead) identity_.release(eprosima::fastrtps::rtps::iHandle2GUID(status.last_publication_handle));
  // A writer gone while alive (its participant dropped first) is a death too: else the relay would
  // wait report_wait_s for a scout that cannot report.
  if (!dead || !link_) return;
  deaths_pending_ = true;
  link_->notify();
}

void TeamListener::handleDeaths() {
  {
    std::lock_guard<std::mutex> held(pose_error_mutex_);
    if (pose_error_) std::rethrow_exception(pose_error_);
  }
  if (deaths_pending_.exchange(false) && !closed_) deaths_();
}

}  // namespace escort::robots
