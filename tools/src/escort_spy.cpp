// escort-spy: watch and poke escort's DDS topics from a terminal (like `ros2 topic`).
//   escort-spy list                      participants and endpoints seen on the domain
//   escort-spy echo TOPIC [--count N]    print every sample of a topic as one JSON line
//   escort-spy hz TOPIC                  sample rate of a topic
//   escort-spy wait TICK                 wait until the mission reaches a tick (escort/status)
//   escort-spy pub pose --id N --x X --y Y   publish robot poses (tests, manual pokes)
#include <fastrtps/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastrtps/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastrtps/rtps/writer/WriterDiscoveryInfo.h>

#include <chrono>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "convert.hpp"
#include "escort/app/cli.hpp"
#include "escort/core/error.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/dds.hpp"
#include "escort/wire/take.hpp"
#include "spy_record.hpp"

using namespace std::chrono_literals;
namespace fdds = eprosima::fastdds::dds;
using SteadyClock = std::chrono::steady_clock;

namespace {

// Reads one topic, calling on_sample(json) for each sample, until count samples, the timeout or a
// stop signal. Returns the number of samples seen.
template <typename PubSubType, typename T>
std::size_t readTopic(escort::wire::Participant& p, const std::string& name, std::size_t count, double timeout_s,
                      const std::function<void(const nlohmann::ordered_json&)>& on_sample) {
  auto* reader = p.reader(p.topic<PubSubType>(name));
  const auto deadline = SteadyClock::now() + std::chrono::duration<double>(timeout_s);
  std::size_t seen = 0;
  T sample;
  fdds::SampleInfo info;
  while (!escort::wire::stopRequested() && (count == 0 || seen < count) &&
         (timeout_s <= 0 || SteadyClock::now() < deadline)) {
    if (!reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 200'000'000))) continue;
    while (count == 0 || seen < count) {
      const auto s = escort::wire::takeNext(reader, sample, info);
      if (s == escort::wire::TakeStatus::NONE) break;
      if (s == escort::wire::TakeStatus::UNDECODABLE) continue;  // an outsider's malformed sample
      on_sample(escort::tools::toJson(sample));
      ++seen;
    }
  }
  return seen;
}

using Reader = std::function<std::size_t(escort::wire::Participant&, std::size_t, double,
                                         const std::function<void(const nlohmann::ordered_json&)>&)>;

template <typename PubSubType, typename T>
Reader makeReader(const char* name) {
  return [name](escort::wire::Participant& p, std::size_t n, double secs,
                const std::function<void(const nlohmann::ordered_json&)>& f) {
    return readTopic<PubSubType, T>(p, name, n, secs, f);
  };
}

const std::map<std::string, Reader>& readers() {
  namespace m = escort::msg;
  namespace t = escort::wire::topic;
  static const std::map<std::string, Reader> r = {
      {"clock", makeReader<m::ClockPubSubType, m::Clock>(t::kClock)},
      {"terrain", makeReader<m::TerrainTilePubSubType, m::TerrainTile>(t::kTerrain)},
      {"intruders", makeReader<m::IntrudersPubSubType, m::Intruders>(t::kIntruders)},
      {"pose", makeReader<m::RobotPosePubSubType, m::RobotPose>(t::kPose)},
      {"report", makeReader<m::ReportPubSubType, m::Report>(t::kReport)},
      {"team", makeReader<m::TeamPosesPubSubType, m::TeamPoses>(t::kTeam)},
      {"plan", makeReader<m::PlanPubSubType, m::Plan>(t::kPlan)},
      {"params", makeReader<m::ParamsPubSubType, m::Params>(t::kParams)},
      {"status", makeReader<m::StatusPubSubType, m::Status>(t::kStatus)},
  };
  return r;
}

std::string topicKey(std::string name) {
  if (name.rfind("escort/", 0) == 0) name = name.substr(7);
  if (!readers().count(name)) {
    std::string all;
    for (const auto& [k, v] : readers()) all += " " + k;
    throw escort::UsageError("unknown topic '" + name + "'; topics:" + all);
  }
  return name;
}

// Collects what discovery reports, for `list`.
class DiscoveryLog : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(fdds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    std::lock_guard lock(mutex_);
    const std::string name = info.info.m_participantName.to_string();
    if (info.status == S::DISCOVERED_PARTICIPANT)
      participants_.insert(name);
    else if (info.status == S::REMOVED_PARTICIPANT || info.status == S::DROPPED_PARTICIPANT)
      participants_.erase(name);
  }
  void on_publisher_discovery(fdds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    std::lock_guard lock(mutex_);
    if (info.status == eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERED_WRITER)
      ++writers_[info.info.topicName().to_string() + " [" + info.info.typeName().to_string() + "]"];
  }
  void on_subscriber_discovery(fdds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    std::lock_guard lock(mutex_);
    if (info.status == eprosima::fastrtps::rtps::ReaderDiscoveryInfo::DISCOVERED_READER)
      ++readers_[info.info.topicName().to_string() + " [" + info.info.typeName().to_string() + "]"];
  }
  nlohmann::ordered_json json() {
    std::lock_guard lock(mutex_);
    nlohmann::ordered_json j;
    j["participants"] = participants_;
    std::set<std::string> topics;
    for (auto& [k, v] : writers_) topics.insert(k);
    for (auto& [k, v] : readers_) topics.insert(k);
    j["topics"] = nlohmann::ordered_json::array();
    for (const auto& t : topics)
      j["topics"].push_back({{"topic", t}, {"writers", writers_[t]}, {"readers", readers_[t]}});
    return j;
  }

 private:
  std::mutex mutex_;
  std::set<std::string> participants_;
  std::map<std::string, int> writers_, readers_;
};

// The command line: one struct of options per subcommand.
struct ListOptions {
  double seconds = 2.0;
};
struct EchoOptions {
  std::string topic;
  std::size_t count = 0;
  double timeout = 0;
  std::string from;  // a recording instead of the domain
  bool json = false;
};
struct HzOptions {
  std::string topic;
  double window = 5.0;
};
struct WaitOptions {
  long tick = 0;
  double timeout = 60;
};
struct PubOptions {
  std::string topic;
  int id = 1, count = 1;
  double x = 0, y = 0, interval = 0.1;
};
struct Options {
  std::optional<int> domain;
  ListOptions list;
  EchoOptions echo;
  HzOptions hz;
  WaitOptions wait;
  PubOptions pub;
  escort::tools::rec::RecordOptions record;
  escort::tools::rec::PlayOptions play;
};
struct Subcommands {
  CLI::App *list, *echo, *hz, *wait, *pub, *record, *play;
};

Subcommands addOptions(CLI::App& app, Options& o) {
  app.require_subcommand(1);
  app.add_option("--domain", o.domain, "DDS domain id (default: $ESCORT_DOMAIN, else 0)");
  Subcommands sub{};
  sub.list = app.add_subcommand("list", "list the participants and topics seen on the domain");
  sub.list->add_option("--seconds", o.list.seconds, "how long to listen")->capture_default_str();

  sub.echo = app.add_subcommand("echo", "print every sample of a topic as one JSON line");
  sub.echo->add_option("topic", o.echo.topic, "topic to read")->required();
  sub.echo->add_option("-n,--count", o.echo.count, "stop after this many samples (0: never)")->capture_default_str();
  sub.echo->add_option("--timeout", o.echo.timeout,
                       "give up after this many seconds; exit 1 if nothing came (0: never)");
  sub.echo->add_option("--from", o.echo.from, "read a recording (escort-spy record) instead of the domain");
  sub.echo->add_flag("--json", o.echo.json, "one JSON object per line (what echo prints anyway)");
  sub.record = app.add_subcommand("record", "record the mission's samples into an SQLite file");
  escort::tools::rec::addRecordOptions(*sub.record, o.record);
  sub.play = app.add_subcommand("play", "republish a recording on a domain");
  escort::tools::rec::addPlayOptions(*sub.play, o.play);

  sub.hz = app.add_subcommand("hz", "measure the sample rate of a topic");
  sub.hz->add_option("topic", o.hz.topic, "topic to read")->required();
  sub.hz->add_option("--seconds", o.hz.window, "measuring window")->capture_default_str();

  sub.wait = app.add_subcommand("wait", "wait until the mission reaches a tick (escort/status); exit 1 on timeout");
  sub.wait->add_option("tick", o.wait.tick, "the tick to wait for")->required();
  sub.wait->add_option("--timeout", o.wait.timeout, "give up after this many seconds")->capture_default_str();

  sub.pub = app.add_subcommand("pub", "publish samples (pose only for now)");
  sub.pub->add_option("topic", o.pub.topic, "pose")->required()->check(CLI::IsMember({"pose", "escort/pose"}));
  sub.pub->add_option("--id", o.pub.id, "robot id (0 convoy, 1.. scouts)")->capture_default_str();
  sub.pub->add_option("--x", o.pub.x, "x, cells");
  sub.pub->add_option("--y", o.pub.y, "y, cells");
  sub.pub->add_option("-n,--count", o.pub.count, "samples to send")->capture_default_str();
  sub.pub->add_option("--interval", o.pub.interval, "seconds between samples")->capture_default_str();
  return sub;
}

int runList(int domain, const ListOptions& o) {
  DiscoveryLog log;
  escort::wire::Participant p(domain, "escort-spy", &log);
  const auto until = SteadyClock::now() + std::chrono::duration<double>(o.seconds);
  while (SteadyClock::now() < until && !escort::wire::stopRequested()) std::this_thread::sleep_for(50ms);
  std::cout << log.json().dump(2) << "\n";
  return 0;
}

int runEcho(int domain, const EchoOptions& o) {
  if (!o.from.empty()) {
    std::size_t n = 0;
    escort::tools::rec::readRecording(o.from, escort::tools::rec::missionTopic(o.topic), [&](const auto& s) {
      std::cout << s.json.dump() << "\n";
      return o.count == 0 || ++n < o.count;
    });
    return 0;
  }
  escort::wire::Participant p(domain, "escort-spy");
  const auto n =
      readers().at(topicKey(o.topic))(p, o.count, o.timeout, [](const auto& j) { std::cout << j.dump() << std::endl; });
  return (o.timeout > 0 && n == 0) ? 1 : 0;
}

int runWait(int domain, const WaitOptions& o) {
  escort::wire::Participant p(domain, "escort-spy");
  auto* r = p.reader(p.topic<escort::msg::StatusPubSubType>(escort::wire::topic::kStatus));
  const auto until = SteadyClock::now() + std::chrono::duration<double>(o.timeout);
  escort::msg::Status st;
  fdds::SampleInfo info;
  while (SteadyClock::now() < until && !escort::wire::stopRequested()) {
    r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000));
    for (auto s = escort::wire::takeNext(r, st, info); s != escort::wire::TakeStatus::NONE;
         s = escort::wire::takeNext(r, st, info))
      if (s == escort::wire::TakeStatus::OK &&
          (static_cast<long>(st.tick()) >= o.tick || st.phase() == escort::msg::FINISHED)) {
        std::printf("tick %llu\n", static_cast<unsigned long long>(st.tick()));
        return static_cast<long>(st.tick()) >= o.tick ? 0 : 1;
      }
  }
  std::fprintf(stderr, "escort-spy: tick %ld not reached in %.0f s\n", o.tick, o.timeout);
  return 1;
}

int runHz(int domain, const HzOptions& o) {
  escort::wire::Participant p(domain, "escort-spy");
  std::vector<SteadyClock::time_point> stamps;
  readers().at(topicKey(o.topic))(p, 0, o.window, [&](const auto&) { stamps.push_back(SteadyClock::now()); });
  nlohmann::ordered_json j{{"topic", o.topic}, {"samples", stamps.size()}, {"window_s", o.window}};
  j["rate_hz"] = stamps.size() > 1
                     ? (stamps.size() - 1) / std::chrono::duration<double>(stamps.back() - stamps.front()).count()
                     : 0.0;
  std::cout << j.dump() << "\n";
  return 0;
}

int runPub(int domain, const PubOptions& o) {
  escort::wire::Participant p(domain, "escort-spy");
  auto* writer = p.writer(p.topic<escort::msg::RobotPosePubSubType>(escort::wire::topic::kPose));
  escort::wire::waitMatched(writer, 1, 5.0);  // bounded: so that the first sample is not lost to discovery
  for (int i = 0; i < o.count && !escort::wire::stopRequested(); ++i) {
    escort::msg::RobotPose pose;
    pose.robot_id(o.id);
    pose.role(o.id == 0 ? escort::msg::CONVOY : escort::msg::SCOUT);
    pose.tick(static_cast<unsigned long long>(i));
    pose.x(o.x);
    pose.y(o.y);
    pose.behaviour(escort::msg::NONE);
    if (!writer->write(&pose)) throw escort::Error("DDS: write on escort/pose failed");
    std::this_thread::sleep_for(std::chrono::duration<double>(o.interval));
  }
  // Reliable delivery must finish before the participant goes: a reader that misses a sample is a failure.
  escort::wire::check(writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0)),
                      "waiting for the readers of escort/pose to acknowledge every sample");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return escort::app::runMain("escort-spy", [&] {
    CLI::App app{
        "escort-spy: watch and poke escort's DDS topics.\nTopics: clock terrain intruders pose report team "
        "plan params status (the escort/ prefix is optional)."};
    Options o;
    const auto sub = addOptions(app, o);
    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;
    escort::wire::installStopSignals();
    const int d = escort::wire::resolveDomain(o.domain);
    if (*sub.list) return runList(d, o.list);
    if (*sub.echo) return runEcho(d, o.echo);
    if (*sub.wait) return runWait(d, o.wait);
    if (*sub.hz) return runHz(d, o.hz);
    if (*sub.pub) return runPub(d, o.pub);
    const escort::tools::rec::Join join = [](int domain, fdds::DomainParticipantListener* l) {
      return std::make_unique<escort::wire::Participant>(domain, "escort-spy", l);
    };
    if (*sub.record) return escort::tools::rec::runRecord(d, join, o.record);
    if (*sub.play) return escort::tools::rec::runPlay(d, join, o.play);
    return 0;
  });
}
