// escort-ctl: operator commands to a running mission. `escort-ctl set weights.distance_transform=2`
// publishes new planner weights on escort/params (transient local: a convoy that starts later gets
// them too); `escort-ctl get` prints the weights in force; `escort-ctl pub pose` writes robot poses
// (tests, manual pokes: the only tool that writes a mission topic besides the mission's own).
#include <chrono>
#include <cstdio>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <nlohmann/json.hpp>
#include <thread>

#include "escort/app/cli.hpp"
#include "escort/core/error.hpp"
#include "escort/core/mission_params.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/convert.hpp"
#include "escort/wire/dds.hpp"
#include "escort/wire/security.hpp"
#include "escort/wire/take.hpp"

namespace {

struct PubOptions {
  int id = 1, count = 1;
  double x = 0, y = 0, interval = 0.1;
};

int runPub(int domain, const PubOptions& o) {
  escort::wire::Participant p(domain, "escort-ctl");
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

void addPubOptions(CLI::App& pub, std::string& topic, PubOptions& o) {
  pub.add_option("topic", topic, "pose")->required()->check(CLI::IsMember({"pose", "escort/pose"}));
  pub.add_option("--id", o.id, "robot id (0 convoy, 1.. scouts)")->capture_default_str();
  pub.add_option("--x", o.x, "x, cells");
  pub.add_option("--y", o.y, "y, cells");
  pub.add_option("-n,--count", o.count, "samples to send")->capture_default_str();
  pub.add_option("--interval", o.interval, "seconds between samples")->capture_default_str();
}

// The newest params sample on the domain, waiting up to `secs` for a transient-local one.
std::optional<escort::msg::Params> current(eprosima::fastdds::dds::DataReader* r, double secs) {
  std::optional<escort::msg::Params> out;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(secs);
  while (std::chrono::steady_clock::now() < until) {
    r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000));
    escort::wire::takeEach<escort::msg::Params>(r, [&](const escort::msg::Params& m, const auto&) {
      if (!out || m.revision() > out->revision()) out = m;
    });
    if (out) break;
  }
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  return escort::app::runMain("escort-ctl", [&] {
    CLI::App app{"escort-ctl: operator commands to a running escort mission (escort/params)."};
    app.require_subcommand(1);
    std::optional<int> domain;
    app.add_option("--domain", domain, "DDS domain id (default: $ESCORT_DOMAIN, else 0)");
    std::optional<std::string> security;
    escort::app::addSecurityOption(app, security);
    escort::app::ConfigOptions cfg;
    auto* set = app.add_subcommand("set", "change planner weights mid-mission, e.g. set weights.distance_transform=2");
    std::vector<std::string> assignments;
    set->add_option("assignment", assignments,
                    "weights.KEY=VALUE (distance, gradient, distance_transform, traversability)")
        ->required();
    escort::app::addConfigOptions(*set, cfg);
    auto* get = app.add_subcommand("get", "print the planner weights in force (JSON)");
    auto* pub = app.add_subcommand("pub", "publish robot poses on escort/pose (tests, manual pokes)");
    std::string pub_topic;
    PubOptions pub_options;
    addPubOptions(*pub, pub_topic, pub_options);
    double wait_s = 1.5;
    app.add_option("--wait", wait_s, "seconds to wait for the weights in force")->capture_default_str();
    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;

    escort::wire::installStopSignals();
    escort::wire::enableSecurity(security, "operator");
    if (*pub) return runPub(escort::wire::resolveDomain(domain), pub_options);
    escort::wire::Participant p(escort::wire::resolveDomain(domain), "escort-ctl");
    auto* topic = p.topic<escort::msg::ParamsPubSubType>(escort::wire::topic::kParams);
    auto* reader = p.reader(topic);
    const auto now = current(reader, wait_s);
    if (*get) {
      if (!now) {
        std::fprintf(stderr, "escort-ctl: no weights published on this domain yet (the convoy uses its config)\n");
        return 1;
      }
      std::printf("%s\n", nlohmann::ordered_json{{"revision", now->revision()},
                                                 {"weights.distance", now->w_distance()},
                                                 {"weights.gradient", now->w_gradient()},
                                                 {"weights.distance_transform", now->w_distance_transform()},
                                                 {"weights.traversability", now->w_traversability()}}
                              .dump(2)
                              .c_str());
      return 0;
    }
    // Start from the weights in force (else the configuration), apply the assignments through the
    // schema (so range errors name the key), publish the next revision.
    auto config = cfg.load();
    if (now) {
      config.set("weights.distance", std::to_string(now->w_distance()));
      config.set("weights.gradient", std::to_string(now->w_gradient()));
      config.set("weights.distance_transform", std::to_string(now->w_distance_transform()));
      config.set("weights.traversability", std::to_string(now->w_traversability()));
    }
    for (const auto& a : assignments) {
      if (a.rfind("weights.", 0) != 0)
        throw escort::UsageError("escort-ctl set " + a + ": only weights.* can change mid-mission");
      const auto eq = a.find('=');
      if (eq == std::string::npos) throw escort::UsageError("escort-ctl set " + a + ": expected weights.KEY=VALUE");
      config.set(a.substr(0, eq), a.substr(eq + 1), "escort-ctl set");
    }
    const auto w = escort::missionParams(config).belief.weights;
    auto m = escort::wire::toMsg(now ? now->revision() + 1 : 1, w);
    auto* writer = p.writer(topic);
    // Wait (bounded) for a reader besides our own (which matches at once): the convoy's, so that the
    // sample reaches it before this process, and with it the transient-local copy, goes.
    if (escort::wire::waitMatched(writer, 2, 5.0) < 2)
      std::fprintf(stderr, "escort-ctl: warning: no convoy matched on this domain; publishing anyway\n");
    if (!writer->write(&m)) throw escort::Error("DDS: write on escort/params failed");
    // A reader that has not acknowledged it when this process goes may never get it: a failure.
    escort::wire::check(
        writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0)),
        "waiting for the readers of escort/params to acknowledge revision " + std::to_string(m.revision()));
    std::printf("published weights revision %llu: distance %g, gradient %g, distance_transform %g, traversability %g\n",
                static_cast<unsigned long long>(m.revision()), w.distance, w.gradient, w.distance_transform,
                w.traversability);
    return 0;
  });
}
