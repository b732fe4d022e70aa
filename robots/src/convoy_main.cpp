// escort-convoy: the convoy as its own process, calling core's ConvoyBrain and nothing else.
#include <chrono>
#include <cstdio>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <map>
#include <set>

#include "escort/core/cli.hpp"
#include "escort/core/convoy.hpp"
#include "escort/idl/escortPubSubTypes.h"
#include "robot_link.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;

// The scouts' reports, buffered by (scout, tick) until the convoy fuses them.
class ReportInbox {
 public:
  explicit ReportInbox(fdds::DataReader* reports) : reports_(reports) {}

  void drain() {
    escort::msg::Report m;
    fdds::SampleInfo info;
    while (reports_->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data) {
        auto& r = inbox_[{m.robot_id(), m.tick()}];
        r.patch.cells = std::move(m.cell_index());
        r.patch.values = std::move(m.value());
        r.sightings = escort::dds::sightingsOf(m);
      }
  }
  void wait(double seconds) { reports_->wait_for_unread_message(eprosima::fastrtps::Duration_t(seconds)); }
  bool complete(int id, std::uint64_t tick) const { return inbox_.count({id, tick}) > 0; }
  // Takes the reports of `ids` at `tick` (what is there), and every report of any tick <= `upto`.
  std::vector<escort::ScoutReport> take(const std::vector<int>& ids, std::uint64_t tick, bool everything) {
    std::vector<escort::ScoutReport> out;
    for (auto it = inbox_.begin(); it != inbox_.end();) {
      const auto [id, t] = it->first;
      const bool wanted = everything || (t == tick && std::find(ids.begin(), ids.end(), id) != ids.end());
      if (wanted)
        out.push_back({id, static_cast<long>(t), std::move(it->second.patch), std::move(it->second.sightings)});
      if (wanted || t <= tick)
        it = inbox_.erase(it);
      else
        ++it;
    }
    std::sort(out.begin(), out.end(),
              [](const auto& a, const auto& b) { return std::tie(a.tick, a.scout_id) < std::tie(b.tick, b.scout_id); });
    return out;
  }

 private:
  struct Slot {
    escort::MapPatch patch;
    std::vector<escort::IntruderSighting> sightings;
  };
  fdds::DataReader* reports_;
  std::map<std::pair<int, std::uint64_t>, Slot> inbox_;
};

}  // namespace

int main(int argc, char** argv) {
  return escort::runMain("escort-convoy", [&] {
    CLI::App app{
        "escort-convoy: the convoy of a distributed escort mission (paper IV.C): fuses its own and the\n"
        "scouts' reports, repairs its D* Lite plan and follows it, over DDS."};
    escort::ConfigOptions cfg;
    escort::addConfigOptions(app, cfg);
    std::optional<int> domain;
    double wait_s = 30, report_wait_s = 5;
    app.add_option("--domain", domain, "DDS domain id (default: $ESCORT_DOMAIN, else 0)");
    app.add_option("--wait", wait_s, "seconds to wait for the world")->capture_default_str();
    app.add_option("--report-wait", report_wait_s, "seconds to wait for a scout's reports of a tick")
        ->capture_default_str();
    if (auto code = escort::parseArgs(app, argc, argv)) return *code;
    const auto config = cfg.load();
    const auto params = escort::missionParams(config);
    escort::dds::installStopSignals();
    try {
      escort::robots::RobotLink link(escort::dds::resolveDomain(domain), escort::kConvoyId, wait_s);
      auto& p = link.participant();
      ReportInbox inbox(p.reader(p.topic<escort::msg::ReportPubSubType>(escort::dds::topic::kReport)));
      auto* params_topic = p.topic<escort::msg::ParamsPubSubType>(escort::dds::topic::kParams);
      auto* params_r = p.reader(params_topic);
      // The convoy echoes the weights in force (transient local), so that escort-ctl get/set see
      // them for as long as the convoy lives, whoever set them.
      auto* params_w = p.writer(params_topic);
      auto echo = escort::dds::toMsg(0, params.belief.weights);
      params_w->write(&echo);
      auto* plan_w = p.writer(p.topic<escort::msg::PlanPubSubType>(escort::dds::topic::kPlan));
      const auto map = link.waitTerrain();
      escort::ConvoyBrain brain(map, params);
      escort::RobotState state{escort::kConvoyId, brain.pose(), escort::Behaviour::NONE};
      link.hello(state);
      std::fprintf(stderr, "escort-convoy: terrain %d x %d received, announced\n", map.width(), map.height());
      std::uint64_t last_tick = escort::msg::HELLO_TICK, params_revision = 0;
      escort::Cost last_cost = -1;
      bool joined = false;
      while (!escort::dds::stopRequested()) {
        auto clock = link.nextClock(0.5);
        if (!clock) {
          if (!joined) link.hello(state);
          continue;
        }
        if (clock->finished()) {
          std::fprintf(stderr, "escort-convoy: mission finished\n");
          return 0;
        }
        if (last_tick != escort::msg::HELLO_TICK && clock->tick() <= last_tick) continue;
        if (!escort::robots::RobotLink::inRoster(*clock, escort::kConvoyId)) {
          link.hello(state);
          continue;
        }
        joined = true;
        last_tick = clock->tick();
        const std::uint64_t k = clock->tick();
        // The reports of tick k-1 from every reporter (lockstep), or whatever came (free-running).
        const std::vector<int> reporters(clock->reporters().begin(), clock->reporters().end());
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(report_wait_s);
        inbox.drain();
        if (clock->lockstep() && k > 0) {
          for (;;) {
            bool all = true;
            for (int id : reporters) all = all && inbox.complete(id, k - 1);
            if (all || escort::dds::stopRequested()) break;
            if (std::chrono::steady_clock::now() > deadline) {
              std::fprintf(stderr,
                           "escort-convoy: tick %llu: reports of tick %llu missing from some scouts; going on\n",
                           static_cast<unsigned long long>(k), static_cast<unsigned long long>(k - 1));
              break;
            }
            link.idle();
            inbox.wait(0.005);
            inbox.drain();
          }
        }
        escort::ConvoyInputs in;
        in.tick = static_cast<long>(k);
        in.terrain = &map.cells;
        const auto intruders = escort::dds::fromMsg(clock->intruders());
        in.intruders = &intruders;
        in.reports = k == 0 ? std::vector<escort::ScoutReport>{} : inbox.take(reporters, k - 1, !clock->lockstep());
        // Operator weights (escort/params): the newest revision.
        escort::msg::Params pm;
        fdds::SampleInfo info;
        while (params_r->take_next_sample(&pm, &info) == ReturnCode_t::RETCODE_OK)
          if (info.valid_data && pm.revision() > params_revision) {
            params_revision = pm.revision();
            in.weights = escort::dds::fromMsg(pm);
            params_w->write(&pm);
            std::fprintf(stderr, "escort-convoy: new weights (revision %llu) at tick %llu\n",
                         static_cast<unsigned long long>(pm.revision()), static_cast<unsigned long long>(k));
          }
        const auto out = brain.step(in);
        state = out.state;
        if (out.plan.cost != last_cost || k % 20 == 0) {
          auto plan = escort::dds::toMsg(k, brain.fullPlan());
          plan_w->write(&plan);
          last_cost = out.plan.cost;
        }
        link.publishPose(state, k);
      }
      return 0;
    } catch (const escort::robots::WorldLost& e) {
      std::fprintf(stderr, "escort-convoy: %s\n", e.what());
      return 1;
    }
  });
}
