#include "belief_share.hpp"

#include <algorithm>
#include <map>
#include <thread>

#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/take.hpp"

namespace escort::robots {

namespace fdds = eprosima::fastdds::dds;
using SteadyClock = std::chrono::steady_clock;

BeliefShare::BeliefShare(RobotLink& link) : link_(link) {
  auto& p = link_.participant();
  belief_w_ = p.writer(p.topic<msg::BeliefTilePubSubType>(wire::topic::kBelief));
  record_r_ = p.reader(p.topic<msg::BeliefTilePubSubType>(wire::topic::kBeliefRecord));
}

MapPatch BeliefShare::restore(double max_s) {
  // A new mission's record is empty: a short settle after the match tells it from one in flight.
  constexpr auto kSettle = std::chrono::milliseconds(300);
  std::map<std::uint32_t, msg::BeliefTile> tiles;
  std::uint32_t expected = 0;
  const auto use = [&](msg::BeliefTile& t, const fdds::SampleInfo& info) {
    const auto& writer = info.sample_identity.writer_guid();
    auto r = wire::validate(t, link_.limits());
    if (r == wire::Reason::OK && !link_.fromWorld(writer)) r = wire::Reason::WRONG_WRITER;
    if (r != wire::Reason::OK) return link_.reject(wire::topic::kBeliefRecord, r, writer);
    expected = std::max(expected, t.tiles_known());
    tiles[t.tile_id()] = std::move(t);
  };
  const auto bad = [&](const fdds::SampleInfo& info) {
    link_.reject(wire::topic::kBeliefRecord, wire::Reason::UNDECODABLE, info.sample_identity.writer_guid());
  };
  link_.waitMatched(record_r_, 1, max_s);
  const auto until =
      SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(max_s));
  auto quiet_since = SteadyClock::now();
  while (SteadyClock::now() < until && !wire::stopRequested()) {
    link_.keepAlive();
    const auto before = tiles.size();
    if (record_r_->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 50'000'000)))
      wire::takeEach<msg::BeliefTile>(record_r_, use, bad);
    if (tiles.size() != before) quiet_since = SteadyClock::now();
    if (expected > 0 && tiles.size() >= expected) break;
    if (expected == 0 && SteadyClock::now() - quiet_since > kSettle) break;
  }
  MapPatch patch;
  for (const auto& [id, t] : tiles) wire::addKnownCells(t, patch);
  return patch;
}

std::size_t BeliefShare::share(const BeliefMap& belief, std::uint64_t tick) {
  const auto now = SteadyClock::now();
  if (now - last_share_ < kPeriod) return 0;
  last_share_ = now;
  const auto changed = diff_.takeChanged(belief);
  for (auto id : changed) {
    auto t = wire::toBeliefTile(belief, id, tick);
    publish(belief_w_, &t);
  }
  return changed.size();
}

}  // namespace escort::robots
