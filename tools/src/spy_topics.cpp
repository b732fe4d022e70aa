#include "spy_topics.hpp"

#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "convert.hpp"
#include "escort/core/error.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/take.hpp"

namespace escort::tools::spy {

namespace fdds = eprosima::fastdds::dds;

namespace {

template <class PubSubType, class T>
class TypedTap : public Tap {
 public:
  TypedTap(escort::wire::Participant& p, const std::string& topic, int min_depth)
      : topic_(topic), reader_(create(p, topic, min_depth)) {}

  std::size_t drain(const SampleSink& sink) override {
    std::size_t n = 0;
    for (escort::wire::TakeStatus s;
         (s = escort::wire::takeNext(reader_, sample_, info_)) != escort::wire::TakeStatus::NONE;) {
      ++n;
      if (s == escort::wire::TakeStatus::UNDECODABLE) {
        ++undecodable_;
        continue;
      }
      // The CDR size of this very sample (encapsulation included), as the writer sent it.
      const auto bytes = static_cast<std::size_t>(type_.getSerializedSizeProvider(&sample_)());
      sink(toJson(sample_), sampleMeta(topic_, info_), bytes);
    }
    return n;
  }
  fdds::DataReader* reader() const override { return reader_; }

  static fdds::DataReader* create(escort::wire::Participant& p, const std::string& topic, int min_depth) {
    auto* t = p.topic<PubSubType>(topic);
    if (min_depth <= 0) return p.reader(t);
    // Its own subscriber, deleted with the participant's other entities (delete_contained_entities).
    auto* sub = p.get()->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (!sub) throw Error("DDS: cannot create a subscriber for " + topic);
    fdds::DataReaderQos q;
    escort::wire::check(sub->get_datareader_qos_from_profile(topic, q), "reading the reader profile " + topic);
    if (q.history().kind == fdds::KEEP_LAST_HISTORY_QOS && q.history().depth < min_depth) {
      q.history().depth = min_depth;
      auto& rl = q.resource_limits();
      if (rl.max_samples_per_instance > 0 && rl.max_samples_per_instance < min_depth)
        rl.max_samples_per_instance = min_depth;
      if (rl.max_samples > 0 && rl.max_samples < min_depth) rl.max_samples = min_depth;
    }
    auto* r = sub->create_datareader(t, q);
    if (!r) throw Error("DDS: cannot create a reader on " + topic);
    return r;
  }
  std::size_t undecodable() const override { return undecodable_; }

 private:
  std::string topic_;
  fdds::DataReader* reader_;
  PubSubType type_;
  T sample_;
  fdds::SampleInfo info_;
  std::size_t undecodable_ = 0;
};

using Factory = std::unique_ptr<Tap> (*)(escort::wire::Participant&, const std::string&, int);

template <class PubSubType, class T>
std::unique_ptr<Tap> make(escort::wire::Participant& p, const std::string& topic, int min_depth) {
  return std::make_unique<TypedTap<PubSubType, T>>(p, topic, min_depth);
}

struct Row {
  TopicInfo info;
  Factory factory;
};

const std::vector<Row>& rows() {
  namespace m = escort::msg;
  namespace t = escort::wire::topic;
  auto row = [](const char* name, const char* type, Factory f) {
    return Row{{name, std::string(name).substr(7), type}, f};
  };
  static const std::vector<Row> r = {
      row(t::kClock, "escort::msg::Clock", make<m::ClockPubSubType, m::Clock>),
      row(t::kTerrain, "escort::msg::TerrainTile", make<m::TerrainTilePubSubType, m::TerrainTile>),
      row(t::kIntruders, "escort::msg::Intruders", make<m::IntrudersPubSubType, m::Intruders>),
      row(t::kPose, "escort::msg::RobotPose", make<m::RobotPosePubSubType, m::RobotPose>),
      row(t::kReport, "escort::msg::Report", make<m::ReportPubSubType, m::Report>),
      row(t::kTeam, "escort::msg::TeamPoses", make<m::TeamPosesPubSubType, m::TeamPoses>),
      row(t::kPlan, "escort::msg::Plan", make<m::PlanPubSubType, m::Plan>),
      row(t::kParams, "escort::msg::Params", make<m::ParamsPubSubType, m::Params>),
      row(t::kStatus, "escort::msg::Status", make<m::StatusPubSubType, m::Status>),
  };
  return r;
}

}  // namespace

const std::vector<TopicInfo>& missionTopics() {
  static const std::vector<TopicInfo> t = [] {
    std::vector<TopicInfo> v;
    for (const auto& r : rows()) v.push_back(r.info);
    return v;
  }();
  return t;
}

std::string resolveTopic(const std::string& given) {
  std::string all;
  for (const auto& t : missionTopics()) {
    if (given == t.name || given == t.short_name) return t.name;
    all += " " + t.short_name;
  }
  throw UsageError("unknown topic '" + given + "'; topics:" + all + " (the escort/ prefix is optional)");
}

std::unique_ptr<Tap> makeTap(escort::wire::Participant& p, const std::string& topic, int min_depth) {
  for (const auto& r : rows())
    if (r.info.name == topic) return r.factory(p, topic, min_depth);
  throw UsageError("unknown topic '" + topic + "'");
}

}  // namespace escort::tools::spy
