#include "robot_rejections.hpp"

#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/take.hpp"
#include "world_app.hpp"

namespace escort::world {

namespace fdds = eprosima::fastdds::dds;

namespace {
const std::string kTopic = wire::topic::kRejections;
}

std::string robotLabel(int robot_id) { return robot_id == 0 ? "convoy" : "scout-" + std::to_string(robot_id); }

RobotRejections::RobotRejections(wire::Participant& p) {
  reader_ = p.reader(p.topic<msg::RobotRejectionsPubSubType>(wire::topic::kRejections));
}

void RobotRejections::drain(PoseInbox& watch, const wire::Limits& limits) {
  wire::takeEach<msg::RobotRejections>(
      reader_,
      [&](const msg::RobotRejections& m, const fdds::SampleInfo& info) {
        const auto& writer = info.sample_identity.writer_guid();
        auto r = wire::validate(m, limits);
        if (r == wire::Reason::OK) {
          const auto holder = watch.holder(m.robot_id());
          if (!holder) return;  // nobody to forge against, nobody to vouch for it
          if (*holder != writer.guidPrefix) r = wire::Reason::WRONG_WRITER;
        }
        if (r != wire::Reason::OK) return watch.reject(kTopic, r, writer);
        auto& counts = latest_[m.robot_id()];
        counts.clear();  // cumulative: the latest sample is the whole story
        for (const auto& e : m.rejected())
          counts[e.topic().to_string()][e.reason().to_string()] = static_cast<long>(e.count());
      },
      [&](const fdds::SampleInfo& info) {
        watch.reject(kTopic, wire::Reason::UNDECODABLE, info.sample_identity.writer_guid());
      });
}

wire::Rejections::Snapshot RobotRejections::merged(wire::Rejections::Snapshot own) const {
  for (const auto& [id, topics] : latest_)
    for (const auto& [topic, reasons] : topics)
      for (const auto& [reason, n] : reasons) own[topic + "@" + robotLabel(id)][reason] = n;
  return own;
}

}  // namespace escort::world
