#include "spy_topics.hpp"

#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "escort/core/error.hpp"
#include "escort/wire/take.hpp"
#include "spy_record_raw.hpp"
#include "topic_table.hpp"

namespace escort::tools::spy {

namespace fdds = eprosima::fastdds::dds;

namespace {

class RawTap : public Tap {
 public:
  RawTap(escort::wire::Participant& p, const TopicEntry& e, int min_depth) : entry_(e), reader_(create(p, min_depth)) {}

  std::size_t drain(const SampleSink& sink) override {
    std::size_t n = 0;
    for (escort::wire::TakeStatus s;
         (s = escort::wire::takeNext(reader_, sample_, info_)) != escort::wire::TakeStatus::NONE;) {
      ++n;
      auto j = s == escort::wire::TakeStatus::OK ? entry_.to_json(sample_.bytes) : std::nullopt;
      if (!j) {
        ++undecodable_;
        continue;
      }
      // The CDR size of this very sample (encapsulation included), as the writer sent it.
      sink(*j, sampleMeta(entry_.name, info_), sample_.bytes.size());
    }
    return n;
  }
  fdds::DataReader* reader() const override { return reader_; }
  std::size_t undecodable() const override { return undecodable_; }

 private:
  fdds::DataReader* create(escort::wire::Participant& p, int min_depth) {
    auto* t = entry_.raw_topic(p, entry_.name);
    // Its own subscriber, deleted with the participant's other entities (delete_contained_entities).
    auto* sub = p.get()->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (!sub) throw Error("DDS: cannot create a subscriber for " + entry_.name);
    fdds::DataReaderQos q;
    escort::wire::check(sub->get_datareader_qos_from_profile(entry_.qos_profile, q),
                        "reading the reader profile " + entry_.qos_profile);
    if (q.history().kind == fdds::KEEP_LAST_HISTORY_QOS && q.history().depth < min_depth) {
      q.history().depth = min_depth;
      auto& rl = q.resource_limits();
      if (rl.max_samples_per_instance > 0 && rl.max_samples_per_instance < min_depth)
        rl.max_samples_per_instance = min_depth;
      if (rl.max_samples > 0 && rl.max_samples < min_depth) rl.max_samples = min_depth;
    }
    auto* r = sub->create_datareader(t, q);
    if (!r) throw Error("DDS: cannot create a reader on " + entry_.name);
    return r;
  }

  const TopicEntry& entry_;
  fdds::DataReader* reader_;
  rec::RawSample sample_;
  fdds::SampleInfo info_;
  std::size_t undecodable_ = 0;
};

}  // namespace

std::string resolveTopic(const std::string& given) { return topicEntry(given).name; }

std::unique_ptr<Tap> makeTap(escort::wire::Participant& p, const std::string& topic, int min_depth) {
  return std::make_unique<RawTap>(p, topicEntry(topic), min_depth);
}

}  // namespace escort::tools::spy
