#include "topic_table.hpp"

#include "convert.hpp"
#include "escort/core/error.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "spy_record_raw.hpp"

namespace escort::tools {

namespace {

template <class PST>
std::optional<nlohmann::ordered_json> jsonOf(const CdrBytes& b) {
  thread_local PST type;
  typename PST::type sample;
  if (!rec::decodeCdr(type, b, sample)) return std::nullopt;
  return toJson(sample);
}

template <class PST>
bool decodesAs(const CdrBytes& b) {
  thread_local PST type;
  thread_local typename PST::type sample;
  return rec::decodeCdr(type, b, sample);
}

template <class PST>
eprosima::fastdds::dds::Topic* rawTopic(escort::wire::Participant& p, const std::string& name) {
  return p.topic<rec::RawType<PST>>(name);
}

template <class PST>
TopicEntry entry(const char* name, const char* idl_type, bool by_default = true) {
  PST type;
  TopicEntry e;
  e.name = name;
  e.short_name = std::string(name).substr(std::string("escort/").size());
  e.type_name = type.getName();
  e.idl_type = idl_type;
  e.qos_profile = name;  // escort_qos.xml names each topic's profiles after the topic
  e.recorded_by_default = by_default;
  e.to_json = &jsonOf<PST>;
  e.decodes = &decodesAs<PST>;
  e.raw_topic = &rawTopic<PST>;
  return e;
}

}  // namespace

const std::vector<TopicEntry>& topicTable() {
  namespace m = escort::msg;
  namespace t = escort::wire::topic;
  static const std::vector<TopicEntry> table = {
      entry<m::ClockPubSubType>(t::kClock, "Clock"),
      entry<m::TerrainTilePubSubType>(t::kTerrain, "TerrainTile"),
      entry<m::IntrudersPubSubType>(t::kIntruders, "Intruders", false),
      entry<m::RobotPosePubSubType>(t::kPose, "RobotPose"),
      entry<m::ReportPubSubType>(t::kReport, "Report"),
      entry<m::TeamPosesPubSubType>(t::kTeam, "TeamPoses"),
      entry<m::PlanPubSubType>(t::kPlan, "Plan"),
      entry<m::ParamsPubSubType>(t::kParams, "Params"),
      entry<m::StatusPubSubType>(t::kStatus, "Status"),
      entry<m::MissionConfigPubSubType>(t::kMission, "MissionConfig"),
      entry<m::BeliefTilePubSubType>(t::kBelief, "BeliefTile"),
      entry<m::BeliefTilePubSubType>(t::kBeliefRecord, "BeliefTile"),
      entry<m::RobotRejectionsPubSubType>(t::kRejections, "RobotRejections"),
  };
  return table;
}

const TopicEntry* findTopic(const std::string& given) {
  for (const auto& e : topicTable())
    if (given == e.name || given == e.short_name) return &e;
  return nullptr;
}

const TopicEntry& topicEntry(const std::string& given) {
  if (const auto* e = findTopic(given)) return *e;
  throw UsageError("unknown topic '" + given + "'; topics: " + topicShortNames() + " (the escort/ prefix is optional)");
}

std::string topicShortNames() {
  std::string all;
  for (const auto& e : topicTable()) all += (all.empty() ? "" : " ") + e.short_name;
  return all;
}

}  // namespace escort::tools
