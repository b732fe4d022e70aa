#include "spy_record.hpp"

#include <fastrtps/rtps/writer/WriterDiscoveryInfo.h>
#include <sched.h>
#include <sys/resource.h>

#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "convert.hpp"
#include "escort/core/error.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/take.hpp"
#include "escort_idl_text.hpp"
#include "spy_record_db.hpp"
#include "spy_record_raw.hpp"
#include "topic_table.hpp"

namespace escort::tools::rec {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using json = nlohmann::ordered_json;
using Bytes = std::vector<std::uint8_t>;
using SystemClock = std::chrono::system_clock;
using SteadyClock = std::chrono::steady_clock;

namespace {

// Every topic of the table is recorded, replayed and printed with its entry (topic_table.hpp).
using Codec = TopicEntry;

const Codec* findCodec(const std::string& name) { return findTopic(name); }

// The phase of a recorded escort/status sample, if it decodes.
std::optional<escort::msg::Status> statusOf(const Bytes& b) {
  thread_local escort::msg::StatusPubSubType type;
  escort::msg::Status s;
  if (!decodeCdr(type, b, s)) return std::nullopt;
  return s;
}

// "01.0f.3c.5a.10.27.00.00.01.00.00.00|0.0.1.3", as escort-spy prints writer GUIDs.
std::string guidText(const rtps::GUID_t& g) {
  char buf[64];
  const auto* p = g.guidPrefix.value;
  const auto* e = g.entityId.value;
  std::snprintf(buf, sizeof buf, "%02x.%02x.%02x.%02x.%02x.%02x.%02x.%02x.%02x.%02x.%02x.%02x|%x.%x.%x.%x", p[0], p[1],
                p[2], p[3], p[4], p[5], p[6], p[7], p[8], p[9], p[10], p[11], e[0], e[1], e[2], e[3]);
  return buf;
}

std::int64_t nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(SystemClock::now().time_since_epoch()).count();
}

std::string isoNow() {
  const std::time_t t = SystemClock::to_time_t(SystemClock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// Sleeps until @p until unless a stop is requested first; false when stopped.
bool sleepUntil(SteadyClock::time_point until);

// Sleeps @p seconds unless a stop is requested first; false when stopped.
bool sleepFor(double seconds) {
  return sleepUntil(SteadyClock::now() +
                    std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(seconds)));
}

bool sleepUntil(SteadyClock::time_point until) {
  while (!wire::stopRequested()) {
    const auto now = SteadyClock::now();
    if (now >= until) return true;
    std::this_thread::sleep_for(std::min<SteadyClock::duration>(until - now, std::chrono::milliseconds(100)));
  }
  return false;
}

// What a discovered writer offers, as stored in topics.offered_qos_profiles.
json offeredQos(const rtps::WriterProxyData& w) {
  const auto& q = w.m_qos;
  const auto durability = q.m_durability.kind == fdds::TRANSIENT_LOCAL_DURABILITY_QOS ? "transient_local"
                          : q.m_durability.kind == fdds::VOLATILE_DURABILITY_QOS      ? "volatile"
                                                                                      : "transient_or_persistent";
  const auto liveliness = q.m_liveliness.kind == fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS         ? "manual_by_topic"
                          : q.m_liveliness.kind == fdds::MANUAL_BY_PARTICIPANT_LIVELINESS_QOS ? "manual_by_participant"
                                                                                              : "automatic";
  auto seconds = [](const eprosima::fastrtps::Duration_t& d) {
    return d == eprosima::fastrtps::c_TimeInfinite ? -1.0 : d.seconds + d.nanosec * 1e-9;
  };
  return {{"writer", guidText(w.guid())},
          {"reliability", q.m_reliability.kind == fdds::RELIABLE_RELIABILITY_QOS ? "reliable" : "best_effort"},
          {"durability", durability},
          {"liveliness", liveliness},
          {"liveliness_lease_s", seconds(q.m_liveliness.lease_duration)},
          {"deadline_s", seconds(q.m_deadline.period)}};
}

// Records the mission: DDS listeners queue each raw sample; the main thread commits the queue to
// SQLite every 200 ms (no thread wake-up per sample: on this VM a wake-up costs ~25 us).
class Recorder : public fdds::DomainParticipantListener {
 public:
  Recorder(int domain, const Join& join, const RecordOptions& o)
      : options_(o), topics_(resolveTopics(o.topics)), db_(o.file, o.force) {
    for (const auto& name : topics_) {
      const Codec* c = findCodec(name);
      if (ids_.count(c->name)) continue;
      ids_[c->name] = db_.addTopic({0, c->name, c->type_name, "[]", kEscortIdl});
      codec_of_[ids_[c->name]] = c;
      offered_[c->name] = json::array();
    }
    db_.setMetadata("domain", std::to_string(domain));
    db_.setMetadata("started", isoNow());
    participant_ = join(domain, this);
    subscriber_ = participant_->get()->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (!subscriber_) throw Error("DDS: cannot create the recorder's subscriber");
    for (const auto& [name, id] : ids_) openReader(*findCodec(name), id);
  }

  int run();

  void on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    const std::string topic = info.info.topicName().to_string();
    std::lock_guard lock(mutex_);
    auto it = offered_.find(topic);
    if (it == offered_.end()) return;
    it->second.push_back(offeredQos(info.info));
    qos_dirty_ = true;
  }

 private:
  // The listener of one topic's reader.
  class Tap : public fdds::DataReaderListener {
   public:
    Tap(Recorder& owner, std::int64_t id) : owner_(owner), id_(id) {}
    void on_data_available(fdds::DataReader* reader) override {
      RawSample s;
      fdds::SampleInfo info;
      for (wire::TakeStatus st; (st = wire::takeNext(reader, s, info)) != wire::TakeStatus::NONE;) {
        if (st != wire::TakeStatus::OK) continue;
        const auto recv = info.reception_timestamp.to_ns();
        owner_.push({id_, recv > 0 ? recv : nowNs(), info.source_timestamp.to_ns(),
                     guidText(info.sample_identity.writer_guid()), info.sample_identity.sequence_number().to64long(),
                     std::move(s.bytes)});
      }
    }

   private:
    Recorder& owner_;
    std::int64_t id_;
  };

  // The full names of @p given (every mission topic when empty); checked before the file is made.
  static std::vector<std::string> resolveTopics(const std::vector<std::string>& given) {
    std::vector<std::string> all;
    for (const auto& c : topicTable())
      if (c.recorded_by_default) all.push_back(c.name);
    if (given.empty()) return all;
    std::vector<std::string> out;
    for (const auto& g : given) out.push_back(missionTopic(g));
    return out;
  }

  void openReader(const Codec& c, std::int64_t id) {
    fdds::DataReaderQos qos;
    wire::check(subscriber_->get_datareader_qos_from_profile(c.qos_profile, qos),
                "reading the reader profile " + c.qos_profile);
    // Every sample: keep all, whatever depth the mission's readers keep.
    qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    qos.resource_limits().max_samples = 0;
    qos.resource_limits().max_instances = 0;
    qos.resource_limits().max_samples_per_instance = 0;
    taps_.push_back(std::make_unique<Tap>(*this, id));
    auto* topic = c.raw_topic(*participant_, c.name);
    if (!subscriber_->create_datareader(topic, qos, taps_.back().get(), fdds::StatusMask::data_available()))
      throw Error("DDS: cannot create the recorder's reader on " + c.name);
  }

  void push(MessageRow&& row) {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(row));
  }

  void flush();

  RecordOptions options_;
  std::vector<std::string> topics_;
  RecordingWriter db_;
  std::map<std::string, std::int64_t> ids_;
  std::map<std::int64_t, const Codec*> codec_of_;
  std::int64_t status_id_ = -1;
  std::mutex mutex_;
  std::vector<MessageRow> queue_;        // guarded by mutex_
  std::map<std::string, json> offered_;  // guarded by mutex_
  bool qos_dirty_ = false;               // guarded by mutex_
  std::size_t samples_ = 0, undecodable_ = 0, lost_ = 0;
  std::map<std::string, std::uint64_t> last_seq_;  // writer GUID -> last sequence number
  std::optional<std::uint64_t> finished_tick_;
  std::vector<std::unique_ptr<Tap>> taps_;
  fdds::Subscriber* subscriber_ = nullptr;          // owned by the participant
  std::unique_ptr<wire::Participant> participant_;  // last: deleted first, before the taps it calls
};

void Recorder::flush() {
  std::vector<MessageRow> rows;
  std::map<std::string, json> offered;
  {
    std::lock_guard lock(mutex_);
    rows.swap(queue_);
    if (qos_dirty_) offered = offered_;
    qos_dirty_ = false;
  }
  for (const auto& [name, qos] : offered) db_.setQos(ids_.at(name), qos.dump());
  if (status_id_ < 0 && ids_.count(wire::topic::kStatus)) status_id_ = ids_.at(wire::topic::kStatus);
  std::vector<MessageRow> kept;
  kept.reserve(rows.size());
  for (auto& r : rows) {
    const auto c = codec_of_.find(r.topic_id);
    if (c == codec_of_.end() || !c->second->decodes(r.data)) {  // an outsider's malformed sample: not worth replaying
      ++undecodable_;
      continue;
    }
    // Sequence gaps per writer: samples the recorder never got (a writer's history dropped them).
    if (auto [it, fresh] = last_seq_.try_emplace(r.writer, r.seq); !fresh) {
      if (r.seq > it->second + 1) lost_ += r.seq - it->second - 1;
      it->second = std::max(it->second, r.seq);
    }
    if (r.topic_id == status_id_)
      if (const auto st = statusOf(r.data); st && st->phase() == escort::msg::FINISHED) finished_tick_ = st->tick();
    kept.push_back(std::move(r));
  }
  db_.append(kept);
  samples_ += kept.size();
}

int Recorder::run() {
  const auto start = SteadyClock::now();
  std::optional<SteadyClock::time_point> finished_at;
  const char* why = "signal";
  while (!wire::stopRequested()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    flush();
    if (options_.duration > 0 && SteadyClock::now() - start >= std::chrono::duration<double>(options_.duration)) {
      why = "duration";
      break;
    }
    if (finished_tick_ && !options_.keep_going) {
      // The last plan and poses follow the final status closely: take them too.
      if (!finished_at) finished_at = SteadyClock::now();
      if (SteadyClock::now() - *finished_at >= std::chrono::milliseconds(500)) {
        why = "finished";
        break;
      }
    }
  }
  flush();
  db_.setMetadata("ended", isoNow());
  db_.setMetadata("end_reason", why);
  db_.setMetadata("samples", std::to_string(samples_));
  db_.setMetadata("lost", std::to_string(lost_));
  const std::string tick = finished_tick_ ? ", tick " + std::to_string(*finished_tick_) : "";
  const std::string bad = undecodable_ ? ", " + std::to_string(undecodable_) + " undecodable dropped" : "";
  const std::string lost = lost_ ? ", " + std::to_string(lost_) + " lost (sequence gaps)" : "";
  std::fprintf(stderr, "escort-spy: recorded %zu samples of %zu topics into %s (%s%s)%s%s\n", samples_, ids_.size(),
               options_.file.c_str(), why, tick.c_str(), bad.c_str(), lost.c_str());
  return 0;
}

// A writer on one recorded topic with the QoS its writers offered (the topic's profile, whose
// reliability and durability the recording's first offered QoS overrides).
fdds::DataWriter* playWriter(wire::Participant& p, fdds::Publisher* pub, const Codec& c, const std::string& qos_text) {
  fdds::DataWriterQos qos;
  wire::check(pub->get_datawriter_qos_from_profile(c.qos_profile, qos), "reading the writer profile " + c.qos_profile);
  const auto offered = json::parse(qos_text, nullptr, false);
  if (offered.is_array() && !offered.empty() && offered[0].is_object()) {
    const auto& q = offered[0];
    const auto rel = q.value("reliability", std::string());
    const auto dur = q.value("durability", std::string());
    if (rel == "reliable") qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    if (rel == "best_effort") qos.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
    if (dur == "transient_local") qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
    if (dur == "volatile") qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  }
  auto* w = pub->create_datawriter(c.raw_topic(p, c.name), qos);
  if (!w) throw Error("DDS: cannot create the player's writer on " + c.name);
  return w;
}

// What play writes: a writer per recorded topic; escort/intruders made from the clock when the
// recording has the clock but not that topic (the recorder's default).
struct PlayWriters {
  std::map<std::int64_t, fdds::DataWriter*> by_topic;
  std::int64_t clock_id = -1;
  fdds::DataWriter* intruders = nullptr;
};

// escort/intruders of the clock @p bytes: the same states, as the world writes them for monitors.
void writeIntrudersOf(const Bytes& bytes, fdds::DataWriter* w) {
  thread_local escort::msg::ClockPubSubType type;
  escort::msg::Clock clock;
  if (!decodeCdr(type, bytes, clock)) return;
  escort::msg::Intruders m;
  m.tick(clock.tick());
  m.intruders(clock.intruders());
  wire::okOrWarn(w->write(&m) ? eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK
                              : eprosima::fastrtps::types::ReturnCode_t::RETCODE_ERROR,
                 "writing escort/intruders made from the recorded clock");
}

// Plays every message of @p db once, timed like the recording scaled by @p rate. False when stopped.
bool playOnce(const RecordingReader& db, const PlayWriters& writers, double rate, std::size_t& written) {
  std::optional<std::int64_t> t0;
  const auto start = SteadyClock::now();
  RawSample s;
  db.forEach(std::nullopt, [&](const MessageRow& r) {
    auto w = writers.by_topic.find(r.topic_id);
    if (w == writers.by_topic.end()) return true;
    if (!t0) t0 = r.timestamp_ns;
    if (rate > 0) {
      const auto offset = std::chrono::nanoseconds(static_cast<std::int64_t>((r.timestamp_ns - *t0) / rate));
      if (!sleepUntil(start + std::chrono::duration_cast<SteadyClock::duration>(offset))) return false;
    } else if (wire::stopRequested()) {
      return false;
    }
    s.bytes = r.data;
    if (wire::okOrWarn(w->second->write(&s) ? eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK
                                            : eprosima::fastrtps::types::ReturnCode_t::RETCODE_ERROR,
                       "writing a recorded sample on " + w->second->get_topic()->get_name()))
      ++written;
    if (r.topic_id == writers.clock_id && writers.intruders) writeIntrudersOf(r.data, writers.intruders);
    return true;
  });
  return !wire::stopRequested();
}

}  // namespace

std::string missionTopic(const std::string& given) { return topicEntry(given).name; }

void addRecordOptions(CLI::App& cmd, RecordOptions& o) {
  cmd.add_option("file", o.file, "the SQLite file to write")->required();
  cmd.add_option("topics", o.topics, "topics to record (default: every escort/ topic)");
  cmd.add_flag("-f,--force", o.force, "overwrite the file if it exists");
  cmd.add_option("--duration", o.duration, "stop after this many seconds (0: at the mission's end)")
      ->check(CLI::NonNegativeNumber);
  cmd.add_flag("--keep-going", o.keep_going, "do not stop when the mission ends (final escort/status)");
  cmd.add_option("--sched", o.sched,
                 "other: as started; low: SCHED_BATCH at nice 19 (never preempts the mission, but under load falls "
                 "behind and loses samples); idle: SCHED_IDLE (starves on a busy machine)")
      ->capture_default_str()
      ->check(CLI::IsMember({"low", "idle", "other"}));
}

void addPlayOptions(CLI::App& cmd, PlayOptions& o) {
  cmd.add_option("file", o.file, "a recording (escort-spy record)")->required();
  cmd.add_option("--rate", o.rate, "time scale: 2 plays twice as fast, 0 as fast as possible")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  cmd.add_option("--domain", o.domain, "DDS domain to play on (default: the global --domain)")
      ->check(CLI::Range(0, wire::kMaxDomain));
  cmd.add_flag("--loop", o.loop, "start again at the end, until Ctrl-C");
  cmd.add_option("--start-delay", o.start_delay, "seconds for discovery before the first sample")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
  cmd.add_option("--linger", o.linger, "seconds to stay after the last sample (for late joiners)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
}

int runRecord(int domain, const Join& join, const RecordOptions& o) {
  if (o.sched != "other") {  // before the participant: its threads inherit the policy
    const sched_param none{};
    if (sched_setscheduler(0, o.sched == "idle" ? SCHED_IDLE : SCHED_BATCH, &none) != 0 ||
        (o.sched == "low" && setpriority(PRIO_PROCESS, 0, 19) != 0))
      std::fprintf(stderr, "escort-spy: --sched %s refused (%s); recording at normal priority\n", o.sched.c_str(),
                   std::strerror(errno));
  }
  Recorder recorder(domain, join, o);
  return recorder.run();
}

int runPlay(int domain, const Join& join, const PlayOptions& o) {
  RecordingReader db(o.file);
  const auto topics = db.topics();
  auto p = join(o.domain.value_or(domain), nullptr);
  auto* pub = p->get()->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  if (!pub) throw Error("DDS: cannot create the player's publisher");
  PlayWriters writers;
  bool has_intruders = false;
  for (const auto& t : topics) {
    const Codec* c = findCodec(t.name);
    if (!c || c->type_name != t.type) {
      std::fprintf(stderr, "escort-spy: %s: skipping topic %s [%s] (not in this build's IDL)\n", o.file.c_str(),
                   t.name.c_str(), t.type.c_str());
      continue;
    }
    writers.by_topic[t.id] = playWriter(*p, pub, *c, t.qos);
    if (t.name == wire::topic::kClock) writers.clock_id = t.id;
    has_intruders = has_intruders || t.name == wire::topic::kIntruders;
  }
  if (writers.clock_id >= 0 && !has_intruders)
    writers.intruders = p->writer(p->topic<escort::msg::IntrudersPubSubType>(wire::topic::kIntruders));
  if (!sleepFor(o.start_delay)) return 0;
  std::size_t written = 0;
  do {
    if (!playOnce(db, writers, o.rate, written)) break;
  } while (o.loop);
  std::fprintf(stderr, "escort-spy: played %zu samples from %s on domain %d\n", written, o.file.c_str(), p->domain());
  sleepFor(o.linger);
  return 0;
}

std::size_t readRecording(const std::string& file, const std::string& topic,
                          const std::function<bool(const RecordedSample&)>& use) {
  RecordingReader db(file);
  std::optional<std::int64_t> id;
  for (const auto& t : db.topics())
    if (t.name == topic) id = t.id;
  if (!id) throw UsageError("recording " + file + " has no topic " + topic);
  const Codec* c = findCodec(topic);
  if (!c) throw UsageError("unknown topic " + topic);
  std::size_t n = 0;
  RecordedSample s;
  s.topic = topic;
  db.forEach(id, [&](const MessageRow& r) {
    auto j = c->to_json(r.data);
    if (!j) return true;  // undecodable: the recorder drops those, a damaged file may not
    s.json = std::move(*j);
    s.source_ns = r.source_ns;
    s.reception_ns = r.timestamp_ns;
    s.writer = r.writer;
    s.seq = r.seq;
    ++n;
    return use(s);
  });
  return n;
}

}  // namespace escort::tools::rec
