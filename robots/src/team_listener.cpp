#include "team_listener.hpp"

namespace escort::robots {

namespace fdds = eprosima::fastdds::dds;

void TeamListener::open(RobotLink& link, fdds::DataReader* report_reader, Reports reports,
                        std::function<void()> deaths) {
  link_ = &link;
  report_reader_ = report_reader;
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

// escort/pose: learns which writer is which robot. Without the link's lock (see on_liveliness_changed).
void TeamListener::takePoses(fdds::DataReader* reader) {
  try {
    takeEach<msg::RobotPose>(reader, [this](const msg::RobotPose& pose, const fdds::SampleInfo& info) {
      bind(info.publication_handle, pose.robot_id());
    });
  } catch (...) {  // a death could go unseen: the main thread ends the convoy
    {
      std::lock_guard<std::mutex> held(pose_error_mutex_);
      if (!pose_error_) pose_error_ = std::current_exception();
    }
    link_->notify();
  }
}

// Nothing may escape into Fast DDS's thread: a failure goes to the main thread through the link.
void TeamListener::takeReports(fdds::DataReader* reader) {
  std::vector<msg::Report> got;
  std::exception_ptr error;
  try {
    takeEach<msg::Report>(reader, [&](msg::Report& m, const fdds::SampleInfo&) { got.push_back(std::move(m)); });
  } catch (...) {
    error = std::current_exception();
  }
  if (got.empty() && !error) return;
  auto held = link_->lock();
  if (closed_) return;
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
  if (status.not_alive_count_change <= 0 || !link_) return;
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
