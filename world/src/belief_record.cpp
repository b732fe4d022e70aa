#include "belief_record.hpp"

#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/take.hpp"
#include "world_app.hpp"

namespace escort::world {

namespace fdds = eprosima::fastdds::dds;

namespace {
const std::string kBeliefTopic = wire::topic::kBelief;
}

BeliefRecord::BeliefRecord(wire::Participant& p) {
  belief_r_ = p.reader(p.topic<msg::BeliefTilePubSubType>(wire::topic::kBelief));
  record_w_ = p.writer(p.topic<msg::BeliefTilePubSubType>(wire::topic::kBeliefRecord));
}

std::size_t BeliefRecord::drain(PoseInbox& watch, const wire::Limits& limits) {
  std::size_t taken = 0;
  wire::takeEach<msg::BeliefTile>(
      belief_r_,
      [&](msg::BeliefTile& t, const fdds::SampleInfo& info) {
        const auto& writer = info.sample_identity.writer_guid();
        auto r = wire::validate(t, limits);
        if (r == wire::Reason::OK && !watch.fromConvoy(writer)) r = wire::Reason::WRONG_WRITER;
        if (r != wire::Reason::OK) return watch.reject(kBeliefTopic, r, writer);
        held_.insert(t.tile_id());
        t.tiles_known(static_cast<std::uint32_t>(held_.size()));  // a reader knows when it has them all
        if (!record_w_->write(&t)) wire::okOrWarn(ReturnCode_t::RETCODE_ERROR, "write on escort/belief_record");
        ++taken;
      },
      [&](const fdds::SampleInfo& info) {
        watch.reject(kBeliefTopic, wire::Reason::UNDECODABLE, info.sample_identity.writer_guid());
      });
  return taken;
}

}  // namespace escort::world
