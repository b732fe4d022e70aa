// escort-convoy: the convoy as its own process, calling core's ConvoyBrain and nothing else.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "escort/app/cli.hpp"
#include "escort/core/convoy.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/watch.hpp"
#include "robot_link.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;

// The scouts' reports, buffered by (scout, tick) until the convoy fuses them. Filled by the report
// reader's listener (in Fast DDS's receive thread), read by the convoy's step: both under the
// RobotLink's lock.
class ReportInbox {
 public:
  void add(escort::msg::Report&& m) {
    auto& r = inbox_[{m.robot_id(), m.tick()}];
    r.patch.cells = std::move(m.cell_index());
    r.patch.values = std::move(m.value());
    r.sightings = escort::wire::sightingsOf(m);
  }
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
  std::map<std::pair<int, std::uint64_t>, Slot> inbox_;
};

// Hands the scouts' reports (and, as their pose reader's PeerWatch, their deaths) to the convoy as
// they come, in Fast DDS's threads. Declared before the RobotLink, so that it outlives the
// participant that calls it; close() (under the link's lock) ends the deliveries before the
// convoy's locals go.
class TeamListener : public escort::wire::PeerWatch {
 public:
  // `reports` and `deaths` run under the link's lock.
  void open(escort::robots::RobotLink& link, fdds::DataReader* report_reader,
            std::function<void(std::vector<escort::msg::Report>&)> reports, std::function<void()> deaths) {
    link_ = &link;
    report_reader_ = report_reader;
    reports_ = std::move(reports);
    deaths_ = std::move(deaths);
  }
  void close() {
    if (!link_) return;
    auto held = link_->lock();
    closed_ = true;
  }

  void on_data_available(fdds::DataReader* reader) override {
    if (!link_) return;  // before open(): the samples wait in the reader
    fdds::SampleInfo info;
    if (reader != report_reader_) {  // escort/pose: learn which writer is which robot
      escort::msg::RobotPose pose;
      while (reader->take_next_sample(&pose, &info) == ReturnCode_t::RETCODE_OK)
        if (info.valid_data) bind(info.publication_handle, pose.robot_id());
      return;
    }
    std::vector<escort::msg::Report> got;
    escort::msg::Report m;
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data) got.push_back(std::move(m));
    if (got.empty()) return;
    auto held = link_->lock();
    if (!closed_) reports_(got);
  }
  // A death is handed to the main thread: Fast DDS calls this holding locks that the main thread's
  // own pose writes need (the convoy reads escort/pose too), so taking the link's lock here could
  // deadlock against keepAlive().
  void on_liveliness_changed(fdds::DataReader* reader, const fdds::LivelinessChangedStatus& status) override {
    PeerWatch::on_liveliness_changed(reader, status);
    if (status.not_alive_count_change <= 0 || !link_) return;
    deaths_pending_ = true;
    link_->notify();
  }
  // With the link's lock held (the main thread): handles the deaths seen since the last call.
  void handleDeaths() {
    if (deaths_pending_.exchange(false) && !closed_) deaths_();
  }

 private:
  escort::robots::RobotLink* link_ = nullptr;
  fdds::DataReader* report_reader_ = nullptr;
  std::function<void(std::vector<escort::msg::Report>&)> reports_;
  std::function<void()> deaths_;
  std::atomic<bool> deaths_pending_{false};
  bool closed_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  return escort::app::runMain("escort-convoy", [&] {
    CLI::App app{
        "escort-convoy: the convoy of a distributed escort mission (paper IV.C): fuses its own and the\n"
        "scouts' reports, repairs its D* Lite plan and follows it, over DDS."};
    escort::app::ConfigOptions cfg;
    escort::app::addConfigOptions(app, cfg);
    std::optional<int> domain;
    double wait_s = 30, report_wait_s = 5;
    app.add_option("--domain", domain, "DDS domain id (default: $ESCORT_DOMAIN, else 0)");
    app.add_option("--wait", wait_s, "seconds to wait for the world")->capture_default_str();
    app.add_option("--report-wait", report_wait_s, "seconds to wait for a scout's reports of a tick")
        ->capture_default_str();
    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;
    const auto config = cfg.load();
    const auto params = escort::missionParams(config);
    escort::wire::installStopSignals();
    try {
      TeamListener team;
      escort::robots::RobotLink link(escort::wire::resolveDomain(domain), escort::kConvoyId, wait_s, false);
      auto& p = link.participant();
      // The report reader comes first, so that the scouts' report writers have matched it when the
      // world starts the mission (reports are volatile). Until open() it leaves samples in the reader.
      auto* report_r = p.reader(p.topic<escort::msg::ReportPubSubType>(escort::wire::topic::kReport), &team,
                                fdds::StatusMask::data_available());
      p.reader(p.topic<escort::msg::RobotPosePubSubType>(escort::wire::topic::kPose), &team,
               fdds::StatusMask::data_available() << fdds::StatusMask::liveliness_changed());
      auto* team_w = p.writer(p.topic<escort::msg::TeamPosesPubSubType>(escort::wire::topic::kTeam));
      auto* params_topic = p.topic<escort::msg::ParamsPubSubType>(escort::wire::topic::kParams);
      auto* params_r = p.reader(params_topic);
      // The convoy echoes the weights in force (transient local), so that escort-ctl get/set see
      // them for as long as the convoy lives, whoever set them.
      auto* params_w = p.writer(params_topic);
      auto echo = escort::wire::toMsg(0, params.belief.weights);
      params_w->write(&echo);
      auto* plan_w = p.writer(p.topic<escort::msg::PlanPubSubType>(escort::wire::topic::kPlan));
      const auto map = link.waitTerrain();
      escort::ConvoyBrain brain(map, params);
      escort::RobotState state{escort::kConvoyId, brain.pose(), escort::Behaviour::NONE};
      // Hello once the world hears the convoy's team poses and the expected scouts' report writers
      // have matched the convoy's reader (bounded: scouts may come later, and then wait for it).
      link.waitMatched(team_w, 1, 3.0);
      link.waitMatched(report_r, params.scouts, 3.0);
      link.hello(state);
      std::fprintf(stderr, "escort-convoy: terrain %d x %d received, announced\n", map.width(), map.height());

      // Tick k, as DESIGN.md's lockstep: the convoy acts on tick k once it holds the clock of k and
      // the reports of k-1 of every scout the clock names; then it relays to the world (escort/team)
      // its own pose of tick k with those of the roster scouts, once their reports of tick k came
      // (or their liveliness was lost). Both happen in the thread that brought the last sample
      // needed (the clock's, a report's or a death's), so that no thread hand-off sits on the tick's
      // critical path; the main thread only gives up on samples that never come (--report-wait).
      ReportInbox inbox;
      std::map<int, escort::msg::RobotPose> latest;  // each scout's newest reported pose
      std::set<int> dead;                            // scouts whose liveliness was lost
      std::set<int> last_roster;                     // the scouts of the last clock acted on
      std::optional<escort::msg::Clock> pending;     // the clock the convoy has not acted on yet
      struct TeamTick {
        std::uint64_t tick;
        std::vector<int> scouts;  // the roster's scouts of that tick
        bool lockstep;
        std::chrono::steady_clock::time_point since;
      };
      std::optional<TeamTick> relay;  // the team poses not relayed yet
      auto pending_since = std::chrono::steady_clock::now();
      std::uint64_t last_tick = escort::msg::HELLO_TICK, params_revision = 0;
      std::chrono::steady_clock::time_point last_plan_time{};
      auto last_plan_status = escort::PlanStatus::NO_PATH;
      bool finished = false;
      // Operator weights (escort/params): the newest revision, if it is new.
      auto takeWeights = [&](std::uint64_t k) {
        std::optional<escort::CostWeights> weights;
        escort::msg::Params pm;
        fdds::SampleInfo info;
        while (params_r->take_next_sample(&pm, &info) == ReturnCode_t::RETCODE_OK)
          if (info.valid_data && pm.revision() > params_revision) {
            params_revision = pm.revision();
            weights = escort::wire::fromMsg(pm);
            params_w->write(&pm);
            std::fprintf(stderr, "escort-convoy: new weights (revision %llu) at tick %llu\n",
                         static_cast<unsigned long long>(pm.revision()), static_cast<unsigned long long>(k));
          }
        return weights;
      };
      // Lockstep: once the team poses of tick k are relayed, the convoy holds every report of tick
      // k the world will name in the clock of k+1 (the world drops a roster scout the relay does not
      // name), so it fuses them and repairs its plan now, while the world steps: the clock of k+1
      // then only adds the intruders the convoy itself sees (ConvoyBrain::prepare). The
      // scouts whose reports it fused count as complete for tick k+1.
      std::set<int> prepared_with;
      auto prepare = [&](std::uint64_t k, const std::vector<int>& scouts) {
        escort::ConvoyInputs in;
        in.tick = static_cast<long>(k + 1);
        in.terrain = &map.cells;
        in.reports = inbox.take(scouts, k, false);
        in.weights = takeWeights(k + 1);
        prepared_with.clear();
        for (const auto& r : in.reports) prepared_with.insert(r.scout_id);
        brain.prepare(in);
      };
      auto try_relay = [&](bool give_up) {
        if (!relay) return;
        for (int id : team.takeDead()) dead.insert(id);
        escort::msg::TeamPoses m;
        m.tick(relay->tick);
        m.poses().push_back(escort::wire::toMsg(state, relay->tick));
        for (int id : relay->scouts) {
          const auto it = latest.find(id);
          if (it != latest.end() && (it->second.tick() == relay->tick || !relay->lockstep))
            m.poses().push_back(it->second);
          else if (relay->lockstep && !give_up && !dead.count(id))
            return;  // its report's arrival (or its death) calls again
        }
        if (give_up)
          std::fprintf(stderr, "escort-convoy: tick %llu: reports missing from some scouts; relaying what came\n",
                       static_cast<unsigned long long>(relay->tick));
        const auto done = std::move(*relay);
        relay.reset();
        if (!team_w->write(&m)) throw escort::Error("DDS: write on escort/team failed");
        if (done.lockstep && !finished) {
          std::vector<int> relayed;
          for (std::size_t i = 1; i < m.poses().size(); ++i) relayed.push_back(m.poses()[i].robot_id());
          prepare(done.tick, relayed);
        }
      };
      auto act = [&](bool give_up) {
        const auto& clock = *pending;
        const std::uint64_t k = clock.tick();
        // The reports of tick k-1 from every reporter (lockstep), or whatever came (free-running).
        const std::vector<int> reporters(clock.reporters().begin(), clock.reporters().end());
        if (clock.lockstep() && k > 0 && !give_up)
          for (int id : reporters)
            if (!inbox.complete(id, k - 1) &&
                !(brain.preparedTick() == static_cast<long>(k) && prepared_with.count(id)))
              return;  // a report's arrival calls again
        if (give_up)
          std::fprintf(stderr, "escort-convoy: tick %llu: reports of tick %llu missing from some scouts; going on\n",
                       static_cast<unsigned long long>(k), static_cast<unsigned long long>(k - 1));
        last_tick = k;
        escort::ConvoyInputs in;
        in.tick = static_cast<long>(k);
        in.terrain = &map.cells;
        const auto intruders = escort::wire::fromMsg(clock.intruders());
        in.intruders = &intruders;
        // What prepare() did not fuse (all of it, unless the convoy prepared this tick).
        in.reports = k == 0 ? std::vector<escort::ScoutReport>{} : inbox.take(reporters, k - 1, !clock.lockstep());
        in.weights = takeWeights(k);
        TeamTick next{k, {}, clock.lockstep(), std::chrono::steady_clock::now()};
        std::set<int> roster;
        for (auto id : clock.roster())
          if (id != escort::kConvoyId) {
            next.scouts.push_back(id);
            roster.insert(id);
            // The world took it (back) in on a hello: a death seen before is a former incarnation's.
            if (!last_roster.count(id)) dead.erase(id);
          }
        last_roster = std::move(roster);
        pending.reset();
        const auto out = brain.step(in);
        state = out.state;
        link.setPose(state, k);
        // escort/plan is for monitors and the world's picture: 10 times a second and whenever the
        // plan's status changes, while anyone listens (and the final plan, below). Walking the whole
        // path is the costly part: every 10 lockstep ticks it took 22 % of the convoy's CPU on an
        // 8000-row map (perf), for 200 plans a second that no monitor needs.
        const auto now = std::chrono::steady_clock::now();
        if ((out.plan.status != last_plan_status || now - last_plan_time >= std::chrono::milliseconds(100) || k == 0) &&
            escort::wire::matchedReaders(plan_w) > 0) {
          auto plan = escort::wire::toMsg(k, brain.fullPlan());
          plan_w->write(&plan);
          last_plan_status = out.plan.status;
          last_plan_time = now;
        }
        relay = std::move(next);
        try_relay(false);
      };
      team.open(
          link, report_r,
          [&](std::vector<escort::msg::Report>& got) {
            for (auto& m : got) {
              const int id = m.robot_id();
              dead.erase(id);  // alive after all (or restarted)
              latest[id] = m.pose();
              inbox.add(std::move(m));
            }
            if (pending) act(false);
            try_relay(false);
          },
          [&] { try_relay(false); });
      team.on_data_available(report_r);  // what came before open()
      link.onClock([&](const escort::msg::Clock& clock) {
        if (finished) return true;
        if (clock.finished()) {
          std::fprintf(stderr, "escort-convoy: mission finished\n");
          auto plan = escort::wire::toMsg(last_tick, brain.fullPlan());  // the final plan, for the monitors
          plan_w->write(&plan);
          return finished = true;
        }
        if (last_tick != escort::msg::HELLO_TICK && clock.tick() <= last_tick) return false;
        if (!escort::robots::RobotLink::inRoster(clock, escort::kConvoyId)) {
          link.hello(state);
          return false;
        }
        if (pending)  // free-running: a newer clock replaces one still waiting
          std::fprintf(stderr, "escort-convoy: tick %llu skipped\n", static_cast<unsigned long long>(pending->tick()));
        if (relay) try_relay(true);  // free-running: the world moved on
        pending = clock;
        pending_since = std::chrono::steady_clock::now();
        act(false);
        return false;
      });
      struct StopHandlers {  // no handler runs once the locals it uses start to go
        escort::robots::RobotLink& link;
        TeamListener& team;
        ~StopHandlers() {
          link.stopClock();
          team.close();
        }
      } stop_handlers{link, team};
      const auto patience = std::chrono::duration<double>(report_wait_s);
      while (!escort::wire::stopRequested()) {
        {
          auto held = link.lock();
          link.waitEvent(held, 0.1);
          if (finished) break;
          link.keepAlive();
          team.handleDeaths();
          if (pending && std::chrono::steady_clock::now() - pending_since > patience) act(true);
          if (relay && std::chrono::steady_clock::now() - relay->since > patience) try_relay(true);
        }
        link.checkWorld();
      }
      return 0;
    } catch (const escort::robots::WorldLost& e) {
      std::fprintf(stderr, "escort-convoy: %s\n", e.what());
      return 1;
    }
  });
}
