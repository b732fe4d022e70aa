// escort-spy: watch a live escort mission from a terminal, on any host of the mission (like
// `ros2 topic` / `ros2 node`, rtiddsspy, Fast DDS Spy). It never writes to a mission topic: a
// mission runs the same with or without it (operator commands are escort-ctl's).
//   escort-spy list [--qos] [--watch]        participants (host, pid) and topics (type, writers, readers)
//   escort-spy echo TOPIC [--json] [--field F] [--filter EXPR] [--info] [--count N]
//   escort-spy hz|bw [TOPIC... | --all]      sample rate / bandwidth, refreshed in place
//   escort-spy robots                        every robot: state (ALIVE/STALE/DEAD and why), lag, losses
//   escort-spy map [--follow ID]             a live top-down view of the convoy's knowledge
//   escort-spy qos-check                     writer/reader pairs whose QoS cannot match, and why
//   escort-spy wait TICK                     wait until the mission reaches a tick (escort/status)
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <thread>

#include "escort/app/cli.hpp"
#include "escort/core/error.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/dds.hpp"
#include "escort/wire/security.hpp"
#include "escort/wire/take.hpp"
#include "escort/wire/timing.hpp"
#include "escort/wire/watch.hpp"
#include "spy_command.hpp"
#include "spy_echo.hpp"
#include "spy_list.hpp"
#include "spy_map.hpp"
#include "spy_rate.hpp"
#include "spy_robots.hpp"
#include "spy_record_hook.hpp"
#include "topic_table.hpp"

namespace spy = escort::tools::spy;
namespace fdds = eprosima::fastdds::dds;

namespace {

struct WaitOptions {
  long tick = 0;
  double timeout = 60;
};

int runWait(const WaitOptions& o, const spy::Globals& g) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.timeout);
  for (int join = 1;; ++join) {
    auto p = spy::joinDomain(g);
    auto* r = p->reader(p->topic<escort::msg::StatusPubSubType>(escort::wire::topic::kStatus));
    escort::msg::Status st;
    fdds::SampleInfo info;
    bool stuck = false;
    for (int turn = 1; std::chrono::steady_clock::now() < until && !escort::wire::stopRequested(); ++turn) {
      r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000));
      for (auto s = escort::wire::takeNext(r, st, info); s != escort::wire::TakeStatus::NONE;
           s = escort::wire::takeNext(r, st, info))
        if (s == escort::wire::TakeStatus::OK &&
            (static_cast<long>(st.tick()) >= o.tick || st.phase() == escort::msg::FINISHED)) {
          std::printf("tick %llu\n", static_cast<unsigned long long>(st.tick()));
          return static_cast<long>(st.tick()) >= o.tick ? 0 : 1;
        }
      // Fast DDS 2.9 can leave a handshake stuck for good: nothing of the world ever arrives then.
      if (turn % 10 == 0 && join < escort::wire::timing::kMaxJoins &&
          p->handshakeStalled(escort::wire::kWorldParticipantName, escort::wire::timing::kHandshakeStall)) {
        stuck = true;
        break;
      }
    }
    if (!stuck) break;
    std::fprintf(stderr,
                 "escort-spy: security: the handshake with escort-world has not completed in %lld s; joining again "
                 "with a new participant (attempt %d of %d)\n",
                 static_cast<long long>(escort::wire::timing::kHandshakeStall.count() / 1000), join + 1,
                 escort::wire::timing::kMaxJoins);
  }
  std::fprintf(stderr, "escort-spy: tick %ld not reached in %.0f s\n", o.tick, o.timeout);
  return 1;
}

spy::Run setupWait(CLI::App& cmd) {
  auto o = std::make_shared<WaitOptions>();
  cmd.add_option("tick", o->tick, "the tick to wait for")->required();
  cmd.add_option("--timeout", o->timeout, "give up after this many seconds")->capture_default_str();
  return [o](const spy::Globals& g) { return runWait(*o, g); };
}

// The subcommands: a new one is one line here.
const spy::Command kCommands[] = {
    {"list", "participants (name, host, pid) and topics (type, writers, readers); --qos, --watch", spy::setupList},
    {"echo", "print the samples of a topic (human-readable, or --json lines)", spy::setupEcho},
    {"hz", "sample rate of topics: mean, min, max, std over a window", spy::setupHz},
    {"bw", "bandwidth of topics: bytes/s and mean sample size", spy::setupBw},
    {"robots", "one row per robot: state ALIVE/STALE/DEAD and why, position, lag, samples lost", spy::setupRobots},
    {"map", "a live top-down terminal view of the convoy's knowledge", spy::setupMap},
    {"qos-check", "writer/reader pairs on a topic whose QoS cannot match, and why", spy::setupQosCheck},
    {"wait", "wait until the mission reaches a tick (escort/status); exit 1 on timeout", setupWait},
    {"record", "record the mission's samples into an SQLite file", spy::setupRecord},
    {"play", "republish a recording on a domain", spy::setupPlay},
};

}  // namespace

int main(int argc, char** argv) {
  return escort::app::runMain("escort-spy", [&] {
    CLI::App app{"escort-spy: watch a live escort mission (it never writes to a mission topic).\nTopics: " +
                 escort::tools::topicShortNames() +
                 " (the escort/ prefix is optional).\nEnvironment: ESCORT_DOMAIN, ESCORT_TRANSPORT (udp: no shared "
                 "memory), ROS_DISCOVERY_SERVER."};
    app.require_subcommand(1);
    std::optional<int> domain;
    spy::Globals g;
    app.add_option("--domain", domain, "DDS domain id (default: $ESCORT_DOMAIN, else 0)");
    app.add_option("--profile", g.profile,
                   "a Fast DDS XML file whose participant profile the spy uses (e.g. a discovery-server super "
                   "client)")
        ->check(CLI::ExistingFile);
    std::optional<std::string> security;
    escort::app::addSecurityOption(app, security);  // as the monitor: reads every topic, writes none
    std::vector<std::pair<CLI::App*, spy::Run>> runs;
    for (const auto& c : kCommands) {
      auto* sub = app.add_subcommand(c.name, c.help);
      runs.emplace_back(sub, c.setup(*sub));
    }
    for (int i = 1; i < argc; ++i)  // the old subcommand: say where it went
      if (std::string(argv[i]) == "pub")
        throw escort::UsageError("`escort-spy pub` is `escort-ctl pub` now: the spy never writes to a mission topic");
    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;
    escort::wire::installStopSignals();
    // UDP unless told otherwise (ESCORT_TRANSPORT=shm: shared memory too): Fast DDS 2.9 keeps open
    // every shared-memory port it sent to until it exits, so a spy attached across missions would
    // keep each mission's port files in /dev/shm.
    ::setenv("ESCORT_TRANSPORT", "udp", 0);
    escort::wire::enableSecurity(security, "monitor");
    g.domain = escort::wire::resolveDomain(domain);
    for (auto& [sub, run] : runs)
      if (*sub) return run(g);
    return static_cast<int>(escort::app::kExitBadInput);
  });
}
