#include "spy_topics.hpp"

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
  TypedTap(escort::wire::Participant& p, const std::string& topic, fdds::DataReaderListener* listener,
           fdds::StatusMask mask)
      : topic_(topic), reader_(p.reader(p.topic<PubSubType>(topic), listener, mask)) {}

  std::size_t drain(const SampleSink& sink) override {
    std::size_t n = 0;
    for (escort::wire::TakeStatus s; (s = escort::wire::takeNext(reader_, sample_, info_)) !=
                                     escort::wire::TakeStatus::NONE;) {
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
  std::size_t undecodable() const override { return undecodable_; }

 private:
  std::string topic_;
  fdds::DataReader* reader_;
  PubSubType type_;
  T sample_;
  fdds::SampleInfo info_;
  std::size_t undecodable_ = 0;
};

using Factory = std::unique_ptr<Tap> (*)(escort::wire::Participant&, const std::string&, fdds::DataReaderListener*,
                                         fdds::StatusMask);

template <class PubSubType, class T>
std::unique_ptr<Tap> make(escort::wire::Participant& p, const std::string& topic, fdds::DataReaderListener* l,
                          fdds::StatusMask m) {
  return std::make_unique<TypedTap<PubSubType, T>>(p, topic, l, m);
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

std::unique_ptr<Tap> makeTap(escort::wire::Participant& p, const std::string& topic,
                             fdds::DataReaderListener* listener, fdds::StatusMask mask) {
  for (const auto& r : rows())
    if (r.info.name == topic) return r.factory(p, topic, listener, mask);
  throw UsageError("unknown topic '" + topic + "'");
}

}  // namespace escort::tools::spy
