// escort-outsider: a participant that does not belong to a mission (issue 17): it joins the domain
// with no certificate, with another CA's or with a mission certificate whose permissions deny the
// topics, reads every mission topic and writes forged samples on the topics it is asked to; then
// prints as JSON what it received, which endpoints its own access control refused and how many of
// the mission's endpoints matched its writers. For tests/security only.
#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "escort/app/cli.hpp"
#include "escort/core/error.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/dds.hpp"
#include "escort/wire/security.hpp"
#include "escort/wire/take.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace msg = escort::msg;
namespace wire = escort::wire;
using SteadyClock = std::chrono::steady_clock;

struct Options {
  std::optional<int> domain;
  std::optional<std::string> security;
  std::string identity = "intruder";
  std::string governance;  // another governance document than DIR/governance.p7s
  double seconds = 10;
  std::vector<std::string> writes;
  std::string out;
};

// One mission topic: a reader made on request, counting what it takes, and a forged-sample writer.
struct Endpoint {
  std::function<fdds::Topic*(wire::Participant&)> topic;
  std::function<long(fdds::DataReader*, const eprosima::fastrtps::rtps::GuidPrefix_t&)> take;
  std::function<bool(fdds::DataWriter*, long)> forge;
};

template <typename PubSubType, typename T>
Endpoint endpoint(const char* name, std::function<void(T&, long)> fill) {
  return {[name](wire::Participant& p) { return p.topic<PubSubType>(name); },
          [](fdds::DataReader* r, const eprosima::fastrtps::rtps::GuidPrefix_t& own) {
            long n = 0;  // the mission's samples: not this participant's own forgeries
            const auto count = [&](const fdds::SampleInfo& info) {
              n += info.sample_identity.writer_guid().guidPrefix != own;
            };
            wire::takeEach<T>(
                r, [&](const T&, const fdds::SampleInfo& info) { count(info); }, count);
            return n;
          },
          [fill](fdds::DataWriter* w, long i) {
            T sample;
            fill(sample, i);
            return w->write(&sample);
          }};
}

// Forged samples that the mission would act on if it took them: weights that change the route,
// a clock far ahead, a plan to nowhere, a scout's pose off its track.
const std::map<std::string, Endpoint>& endpoints() {
  namespace t = wire::topic;
  static const std::map<std::string, Endpoint> e = {
      {t::kClock,
       endpoint<msg::ClockPubSubType, msg::Clock>(t::kClock, [](msg::Clock& c, long i) { c.tick(1000 + i); })},
      {t::kTerrain, endpoint<msg::TerrainTilePubSubType, msg::TerrainTile>(t::kTerrain, [](auto&, long) {})},
      {t::kIntruders, endpoint<msg::IntrudersPubSubType, msg::Intruders>(t::kIntruders, [](auto&, long) {})},
      {t::kPose, endpoint<msg::RobotPosePubSubType, msg::RobotPose>(t::kPose,
                                                                    [](msg::RobotPose& p, long i) {
                                                                      p.robot_id(2);  // a scout's hello
                                                                      p.role(msg::SCOUT);
                                                                      p.tick(msg::HELLO_TICK);
                                                                      (void)i;
                                                                      p.x(10);
                                                                      p.y(10);
                                                                    })},
      {t::kReport, endpoint<msg::ReportPubSubType, msg::Report>(t::kReport, [](auto&, long) {})},
      {t::kTeam, endpoint<msg::TeamPosesPubSubType, msg::TeamPoses>(t::kTeam, [](auto&, long) {})},
      {t::kPlan, endpoint<msg::PlanPubSubType, msg::Plan>(t::kPlan, [](auto&, long) {})},
      {t::kParams, endpoint<msg::ParamsPubSubType, msg::Params>(t::kParams,
                                                                [](msg::Params& p, long i) {
                                                                  p.revision(static_cast<unsigned long long>(1 + i));
                                                                  p.w_distance(1);
                                                                  p.w_gradient(0);
                                                                  p.w_distance_transform(0);
                                                                  p.w_traversability(900);
                                                                })},
      {t::kStatus, endpoint<msg::StatusPubSubType, msg::Status>(t::kStatus, [](auto&, long) {})},
  };
  return e;
}

void addOptions(CLI::App& app, Options& o) {
  app.add_option("--domain", o.domain, "DDS domain id (default: $ESCORT_DOMAIN, else 0)");
  app.add_option("--security", o.security, "join with DDS Security, with this key directory");
  app.add_option("--identity", o.identity, "the identity in the key directory")->capture_default_str();
  app.add_option("--governance", o.governance, "a governance document instead of DIR/governance.p7s");
  app.add_option("--seconds", o.seconds, "how long to stay")->capture_default_str();
  app.add_option("--write", o.writes, "forge samples on this topic, e.g. escort/params (repeatable)")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--out", o.out, "write the JSON here (default: stdout)");
}

void joinSecurely(const Options& o) {
  if (!o.security) return;
  auto files = wire::securityFiles(*o.security, o.identity);
  if (!o.governance.empty()) files.governance = o.governance;
  wire::useSecurityFiles(files);
}

template <typename Make>
auto* tryCreate(Make make, nlohmann::ordered_json& record, const std::string& name) {
  try {
    auto* e = make();
    record[name] = "created";
    return e;
  } catch (const escort::Error&) {  // refused by its own access control
    record[name] = "refused";
    return static_cast<decltype(make())>(nullptr);
  }
}

nlohmann::ordered_json run(const Options& o) {
  wire::Participant p(wire::resolveDomain(o.domain), "escort-outsider");
  nlohmann::ordered_json j{{"readers", nlohmann::ordered_json::object()},
                           {"writers", nlohmann::ordered_json::object()}};
  std::map<std::string, fdds::DataReader*> readers;
  for (const auto& [name, e] : endpoints())
    readers[name] = tryCreate([&] { return p.reader(e.topic(p)); }, j["readers"], name);
  std::map<std::string, fdds::DataWriter*> writers;
  for (const auto& name : o.writes) {
    if (!endpoints().count(name)) throw escort::UsageError("--write " + name + ": not a mission topic");
    writers[name] = tryCreate([&] { return p.writer(endpoints().at(name).topic(p)); }, j["writers"], name);
  }
  std::map<std::string, long> received, written, matched;
  const auto until = SteadyClock::now() + std::chrono::duration<double>(o.seconds);
  for (long i = 0; SteadyClock::now() < until && !wire::stopRequested(); ++i) {
    for (const auto& [name, r] : readers)
      if (r) received[name] += endpoints().at(name).take(r, p.get()->guid().guidPrefix);
    for (const auto& [name, w] : writers) {
      if (!w) continue;
      matched[name] = std::max<long>(matched[name], wire::matchedReaders(w) - (readers.at(name) ? 1 : 0));
      if (endpoints().at(name).forge(w, i)) ++written[name];
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  j["received"] = received;
  j["written"] = written;
  j["matched_readers"] = matched;  // the mission's readers that matched a forged-sample writer
  long total = 0;
  for (const auto& [name, n] : received) total += n;
  j["received_total"] = total;
  std::ostringstream guid;  // as the mission's processes log it
  guid << p.get()->guid().guidPrefix;
  j["guid"] = guid.str();
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  return escort::app::runMain("escort-outsider", [&] {
    CLI::App app{
        "escort-outsider: an outsider on a mission's domain (tests/security): reads every topic, forges samples."};
    Options o;
    addOptions(app, o);
    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;
    wire::installStopSignals();
    joinSecurely(o);
    const auto j = run(o);
    if (o.out.empty()) {
      std::printf("%s\n", j.dump().c_str());
    } else {
      std::FILE* f = std::fopen(o.out.c_str(), "w");
      if (!f) throw escort::ConfigError("--out " + o.out + ": cannot write");
      std::fprintf(f, "%s\n", j.dump().c_str());
      std::fclose(f);
    }
    return 0;
  });
}
