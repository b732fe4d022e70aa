// escort-rogue: an outsider participant on a mission's DDS domain that sends one named attack of
// issue 14 (forged, malformed or hostile samples), with escort's own IDL types and raw CDR
// payloads, then stays until the mission ends. For tests/chaos only: it proves that every process
// validates what it receives.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "escort/app/cli.hpp"
#include "escort/core/error.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/dds.hpp"
#include "escort/wire/mission.hpp"
#include "escort/wire/timing.hpp"
#include "escort/wire/validate.hpp"
#include "raw_payload.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace msg = escort::msg;
namespace wire = escort::wire;
using SteadyClock = std::chrono::steady_clock;
using namespace std::chrono_literals;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double since(SteadyClock::time_point t) { return std::chrono::duration<double>(SteadyClock::now() - t).count(); }

// The rogue's view of the mission (from the world's own samples) and its writers. Two participants:
// one with escort's types (Participant registers them Guarded), one for raw payloads, whose
// types have the same names and so cannot be registered beside them.
class Rogue {
 public:
  Rogue(int domain, double wait_s) : wait_s_(wait_s), p_(domain, "escort-rogue") {
    clock_r_ = p_.reader(p_.topic<msg::ClockPubSubType>(wire::topic::kClock));
    terrain_r_ = p_.reader(p_.topic<msg::TerrainTilePubSubType>(wire::topic::kTerrain));
    status_r_ = p_.reader(p_.topic<msg::StatusPubSubType>(wire::topic::kStatus));
    params_r_ = p_.reader(p_.topic<msg::ParamsPubSubType>(wire::topic::kParams));
  }

  template <class PubSubType>
  fdds::DataWriter* writer(const char* topic, int readers) {
    auto* w = p_.writer(p_.topic<PubSubType>(topic));
    matched(w, readers);
    return w;
  }
  /// A writer of raw payloads under @p type_name on @p topic (QoS profile of the topic).
  fdds::DataWriter* rawWriter(const char* topic, const std::string& type_name, bool keyed, int readers) {
    if (!raw_) raw_ = std::make_unique<wire::Participant>(p_.domain(), "escort-rogue-raw");
    fdds::TypeSupport type(new escort::chaos::RawPayloadType(type_name, keyed));
    wire::check(type.register_type(raw_->get()), "register_type " + type_name);
    auto* t = raw_->get()->create_topic(topic, type_name, fdds::TOPIC_QOS_DEFAULT);
    if (!t) throw escort::Error(std::string("cannot create topic ") + topic);
    auto* w = raw_->writer(t);
    matched(w, readers);
    return w;
  }
  fdds::DataReader* reportReader() {
    if (!report_r_) report_r_ = p_.reader(p_.topic<msg::ReportPubSubType>(wire::topic::kReport));
    return report_r_;
  }

  /// The newest clock of the world with a tick above @p after (waits at most wait_s).
  msg::Clock clockAfter(std::uint64_t after) {
    const auto t0 = SteadyClock::now();
    while (!wire::stopRequested() && since(t0) < wait_s_) {
      drainClock();
      if (clock_ && clock_->tick() > after) return *clock_;
      clock_r_->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 50'000'000));
    }
    throw escort::Error("no clock after tick " + std::to_string(after) + " within " + std::to_string(wait_s_) + " s");
  }
  /// The next clock after the last one returned.
  msg::Clock nextClock() { return clockAfter(clock_ ? clock_->tick() : 0); }
  /// Waits for the mission to run at tick @p tick or later.
  msg::Clock running(std::uint64_t tick) { return clockAfter(tick == 0 ? 0 : tick - 1); }

  /// One of the world's terrain tiles, if any comes within @p max_s.
  std::optional<msg::TerrainTile> tile(double max_s) {
    msg::TerrainTile t;
    fdds::SampleInfo info;
    const auto t0 = SteadyClock::now();
    do {
      for (auto st = wire::takeNext(terrain_r_, t, info); st != wire::TakeStatus::NONE;
           st = wire::takeNext(terrain_r_, t, info))
        if (st == wire::TakeStatus::OK && !own(info)) return t;
      terrain_r_->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 50'000'000));
    } while (since(t0) < max_s && !wire::stopRequested());
    return std::nullopt;
  }

  /// The weights in force (the convoy's transient-local echo), if any comes within 3 s.
  std::optional<msg::Params> params() {
    msg::Params m;
    fdds::SampleInfo info;
    std::optional<msg::Params> best;
    const auto t0 = SteadyClock::now();
    while (!best && since(t0) < 3 && !wire::stopRequested()) {
      params_r_->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 50'000'000));
      for (auto st = wire::takeNext(params_r_, m, info); st != wire::TakeStatus::NONE;
           st = wire::takeNext(params_r_, m, info))
        if (st == wire::TakeStatus::OK && !own(info) && (!best || m.revision() > best->revision())) best = m;
    }
    return best;
  }

  /// Stays on the domain until the world has finished or gone, a stop signal, or @p max_s seconds;
  /// calls @p each (if any) about every 50 ms meanwhile.
  void linger(double max_s, const std::function<void()>& each = {}) {
    const auto t0 = SteadyClock::now();
    bool seen = false, gone = false;  // the world's status writer matched, then unmatched
    auto gone_at = SteadyClock::now();
    msg::Status st;
    fdds::SampleInfo info;
    while (!wire::stopRequested() && since(t0) < max_s) {
      status_r_->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 50'000'000));
      for (auto s = wire::takeNext(status_r_, st, info); s != wire::TakeStatus::NONE;
           s = wire::takeNext(status_r_, st, info))
        if (s == wire::TakeStatus::OK && st.phase() == msg::FINISHED) return;
      if (each) each();
      if (wire::matchedWriters(status_r_) > 0) {
        seen = true;
        gone = false;
      } else if (seen && !gone) {
        gone = true;
        gone_at = SteadyClock::now();
      }
      if (gone && since(gone_at) > 1.5) return;
    }
  }

  /// True for a sample that this process wrote (Fast DDS delivers it to our own readers too).
  bool own(const fdds::SampleInfo& info) const {
    const auto& prefix = info.sample_identity.writer_guid().guidPrefix;
    return prefix == p_.get()->guid().guidPrefix || (raw_ && prefix == raw_->get()->guid().guidPrefix);
  }
  /// The world's clocks that came since the last call, oldest first (without waiting).
  std::vector<msg::Clock> newClocks() {
    drainClock();
    return std::exchange(fresh_, {});
  }
  double waitSeconds() const { return wait_s_; }

 private:
  void drainClock() {
    msg::Clock c;
    fdds::SampleInfo info;
    for (auto st = wire::takeNext(clock_r_, c, info); st != wire::TakeStatus::NONE;
         st = wire::takeNext(clock_r_, c, info))
      if (st == wire::TakeStatus::OK && !own(info) && (!clock_ || c.tick() > clock_->tick())) {
        clock_ = c;
        fresh_.push_back(c);
        if (fresh_.size() > 100) fresh_.erase(fresh_.begin());
      }
  }
  void matched(fdds::DataWriter* w, int readers) {
    if (readers > 0 && wire::waitMatched(w, readers, wait_s_) < readers)
      std::fprintf(stderr, "escort-rogue: only %d of %d readers matched; sending anyway\n", wire::matchedReaders(w),
                   readers);
  }

  double wait_s_;
  wire::Participant p_;
  std::unique_ptr<wire::Participant> raw_;
  std::optional<msg::Clock> clock_;
  std::vector<msg::Clock> fresh_;
  fdds::DataReader *clock_r_ = nullptr, *terrain_r_ = nullptr, *status_r_ = nullptr, *params_r_ = nullptr,
                   *report_r_ = nullptr;
};

// ---- helpers ------------------------------------------------------------------------------------

void sent(const char* attack, long n, const std::string& what) {
  std::printf("escort-rogue: %s: sent %ld sample%s (%s)\n", attack, n, n == 1 ? "" : "s", what.c_str());
  std::fflush(stdout);
}

void write(fdds::DataWriter* w, void* sample) {
  if (!w->write(sample)) throw escort::Error("escort-rogue: write failed on " + w->get_topic()->get_name());
}

const msg::RobotPose* poseOf(const msg::Clock& c, int id) {
  for (const auto& p : c.poses())
    if (p.robot_id() == id) return &p;
  return nullptr;
}

// The team poses of the clock's tick as the convoy would relay them: everyone where the clock put them.
msg::TeamPoses teamOf(const msg::Clock& c) {
  msg::TeamPoses m;
  m.tick(c.tick());
  for (auto p : c.poses()) {
    p.tick(c.tick());
    m.poses().push_back(p);
  }
  return m;
}

std::vector<int> rosterScouts(const msg::Clock& c) {
  std::vector<int> ids;
  for (int id : c.roster())
    if (id != escort::kConvoyId) ids.push_back(id);
  return ids;
}

// A terrain tile in the shape of the world's (its map, if one came), for the tile attacks: one more
// tile than the world's map has, so that its key is new and no world tile replaces it.
msg::TerrainTile tileLike(Rogue& r) {
  msg::TerrainTile t;
  if (auto real = r.tile(2.0)) {
    t = *real;
  } else {  // the default map: 250 x 1000, 2 x 8 tiles
    t.map_width(250);
    t.map_height(1000);
    t.tile_count(16);
    t.start_x(125);
    t.start_y(1);
    t.goal_x(125);
    t.goal_y(998);
  }
  t.tile_id(t.tile_count());
  t.tile_count(t.tile_count() + 1);
  t.x0(0);
  t.y0(0);
  t.width(msg::TILE_SIZE);
  t.height(msg::TILE_SIZE);
  t.cells(std::vector<std::uint8_t>(msg::TILE_SIZE * msg::TILE_SIZE, 200));
  return t;
}

// ---- the attacks: one case each (issue 14) ------------------------------------------------------

void badBoolClock(Rogue& r, const char* name, long count) {
  auto* w = r.rawWriter(wire::topic::kClock, "escort::msg::Clock", false, 2);
  const auto c = r.running(20);
  for (long i = 0; i < count; ++i) {
    auto raw = escort::chaos::cdrPayload([&](eprosima::fastcdr::Cdr& cdr) {
      cdr << std::uint64_t{c.tick() + 1 + static_cast<std::uint64_t>(i)};
      cdr << std::uint32_t{0} << std::uint32_t{0} << std::uint32_t{0} << std::uint32_t{0};  // empty sequences
      cdr << std::uint8_t{0x7F} << std::uint8_t{0};                                         // lockstep: neither 0 nor 1
    });
    write(w, &raw);
  }
  sent(name, count, "26-byte clock, boolean byte 0x7F");
}

void hugeTickClock(Rogue& r, const char* name, long count) {
  auto* w = r.writer<msg::ClockPubSubType>(wire::topic::kClock, 2);
  auto c = r.running(20);
  c.tick(std::uint64_t{1} << 62);
  for (long i = 0; i < count; ++i) write(w, &c);
  sent(name, count, "clock of tick 2^62");
}

void nanPoseClock(Rogue& r, const char* name, long count) {
  auto* w = r.writer<msg::ClockPubSubType>(wire::topic::kClock, 2);
  auto c = r.running(20);
  for (long i = 0; i < count; ++i, c = r.nextClock()) {
    c.tick(c.tick() + 1);  // ahead of the world: the robots act on it first
    for (auto& p : c.poses())
      if (p.robot_id() == escort::kConvoyId) {
        p.x(kNaN);
        p.y(kNaN);
      }
    write(w, &c);
  }
  sent(name, count, "clock with a NaN convoy pose");
}

void forgedTeam(Rogue& r, const char* name, long count, bool at_goal) {
  std::optional<msg::TerrainTile> tile;
  if (at_goal && !(tile = r.tile(r.waitSeconds()))) throw escort::Error("no terrain: the goal is unknown");
  auto* w = r.writer<msg::TeamPosesPubSubType>(wire::topic::kTeam, 1);
  auto c = r.running(20);
  for (long i = 0; i < count; ++i, c = r.nextClock()) {
    auto team = teamOf(c);  // the world waits for the team poses of the clock's tick: be first
    auto& convoy = team.poses().front();
    convoy.x(at_goal ? tile->goal_x() + 0.5 : kNaN);
    convoy.y(at_goal ? tile->goal_y() + 0.5 : kNaN);
    write(w, &team);
  }
  sent(name, count, at_goal ? "team poses with the convoy at the goal" : "team poses with a NaN convoy");
}

void nanTeam(Rogue& r, const char* name, long count) { forgedTeam(r, name, count, false); }
void teamAtGoal(Rogue& r, const char* name, long count) { forgedTeam(r, name, count, true); }

void tileWrap(Rogue& r, const char* name, long count) {
  auto* w = r.writer<msg::TerrainTilePubSubType>(wire::topic::kTerrain, 0);
  auto t = tileLike(r);
  t.x0(0xFFFFFF80u);  // + width wraps to 0 in 32 bits: "inside" the map
  t.y0(0xFFFFFF80u);
  for (long i = 0; i < count; ++i) write(w, &t);
  sent(name, count, "terrain tile with x0 = y0 = 0xFFFFFF80 (transient local)");
}

void tileHugeMap(Rogue& r, const char* name, long count) {
  auto* w = r.writer<msg::TerrainTilePubSubType>(wire::topic::kTerrain, 0);
  auto t = tileLike(r);
  t.map_width(1u << 31);
  for (long i = 0; i < count; ++i) write(w, &t);
  sent(name, count, "terrain tile of a 2^31-wide map (transient local)");
}

// Reports for the roster's scouts, each sent right after the real one of the same scout and tick
// (the convoy keeps the last one per scout and tick) with a wall of obstacles across the map.
void forgedReports(Rogue& r, const char* name, long count) {
  auto* reports = r.reportReader();
  auto* w = r.writer<msg::ReportPubSubType>(wire::topic::kReport, 1);
  const auto tile = r.tile(r.waitSeconds());
  if (!tile) throw escort::Error("no terrain: the map is unknown");
  const std::uint32_t W = tile->map_width(), H = tile->map_height(), y_wall = H / 2;
  r.running(20);
  long n = 0;
  msg::Report m;
  fdds::SampleInfo info;
  while (n < count && !wire::stopRequested()) {
    reports->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000));
    while (n < count && wire::takeNext(reports, m, info) == wire::TakeStatus::OK) {
      if (r.own(info)) continue;
      for (std::uint32_t y = y_wall; y < y_wall + 3; ++y)
        for (std::uint32_t x = 0; x < W; ++x) m.cell_index().push_back(y * W + x), m.value().push_back(0);
      write(w, &m);
      ++n;
    }
  }
  sent(name, n, "reports of roster scouts with a wall of obstacles at row " + std::to_string(y_wall));
}

void futureReports(Rogue& r, const char* name, long count) {
  auto* w = r.writer<msg::ReportPubSubType>(wire::topic::kReport, 1);
  const auto c = r.running(20);
  const auto scouts = rosterScouts(c);
  if (scouts.empty()) throw escort::Error("no scouts in the roster");
  for (long i = 0; i < count && !wire::stopRequested(); ++i) {
    const int id = scouts[static_cast<std::size_t>(i) % scouts.size()];
    msg::Report m;
    m.robot_id(id);
    m.tick(c.tick() + 1000 + static_cast<std::uint64_t>(i));
    m.seq(static_cast<std::uint64_t>(i));
    m.pose(*poseOf(c, id));
    m.pose().tick(m.tick());
    for (std::uint32_t k = 0; k < 2000; ++k) m.cell_index().push_back(k), m.value().push_back(200);
    write(w, &m);
  }
  sent(name, count, "reports of future ticks, 2000 cells each");
}

void longPlan(Rogue& r, const char* name, long count) {
  auto* w = r.rawWriter(wire::topic::kPlan, "escort::msg::Plan", false, 0);
  const auto c = r.running(20);
  constexpr std::uint32_t kWaypoints = 100000;  // the IDL bound is 4096
  auto raw = escort::chaos::cdrPayload([&](eprosima::fastcdr::Cdr& cdr) {
    cdr << std::uint64_t{c.tick()} << std::uint32_t{msg::OK} << 1.0 << kWaypoints << kWaypoints;
    for (std::uint32_t i = 0; i < kWaypoints; ++i) cdr << std::int32_t(i % 200) << std::int32_t(i % 900);
  });
  for (long i = 0; i < count; ++i) write(w, &raw);
  sent(name, count, "plan of 100000 waypoints (transient local), rewritten every 50 ms");
  r.linger(600, [&] { write(w, &raw); });  // the newest plan when the world draws its picture
}

void paramsAttack(Rogue& r, const char* name, bool max_revision) {
  auto* w = r.writer<msg::ParamsPubSubType>(wire::topic::kParams, 1);
  r.running(20);
  const auto now = r.params();
  msg::Params m = now.value_or(msg::Params{});
  if (max_revision) {  // valid weights, other than those in force, under the largest revision
    m.revision(std::numeric_limits<std::uint64_t>::max());
    m.w_distance_transform(m.w_distance_transform() + 3);
  } else {
    m.revision(m.revision() + 1);
    m.w_distance(kNaN);
    m.w_gradient(-1);
    m.w_distance_transform(1e308);
  }
  write(w, &m);
  sent(name, 1, max_revision ? "params of revision 2^64-1" : "params with NaN, negative and 1e308 weights");
}

void badParams(Rogue& r, const char* name, long) { paramsAttack(r, name, false); }
void maxRevision(Rogue& r, const char* name, long) { paramsAttack(r, name, true); }

// The pose of a live scout, a few times within 100 ms (a reader keeps one pose per robot: the
// scout's own next pose may replace one before it is taken), then silence.
void stolenPose(Rogue& r, const char* name, long count) {
  auto* w = r.writer<msg::RobotPosePubSubType>(wire::topic::kPose, 2);
  auto c = r.running(20);
  const auto scouts = rosterScouts(c);
  if (scouts.empty()) throw escort::Error("no scouts in the roster");
  const int id = scouts.front();
  for (long i = 0; i < count; ++i, c = r.nextClock()) {
    auto pose = *poseOf(c, id);
    pose.tick(c.tick());
    write(w, &pose);  // then silence: this writer's liveliness lapses in a second
    std::this_thread::sleep_for(20ms);
  }
  sent(name, count, "poses of scout " + std::to_string(id) + ", then silence");
}

// A second scout with a live scout's id: it says hello where the convoy is, then keeps its pose
// alive and reports from there at every tick it finds the id in the roster.
void duplicateScoutHello(Rogue& r, const char* name, long) {
  auto* pose_w = r.writer<msg::RobotPosePubSubType>(wire::topic::kPose, 2);
  auto* report_w = r.writer<msg::ReportPubSubType>(wire::topic::kReport, 1);
  const auto c = r.running(20);
  const auto scouts = rosterScouts(c);
  if (scouts.empty()) throw escort::Error("no scouts in the roster");
  auto hello = *poseOf(c, escort::kConvoyId);
  hello.robot_id(scouts.front());
  hello.role(msg::SCOUT);
  hello.tick(msg::HELLO_TICK);
  write(pose_w, &hello);
  sent(name, 1, "hello of scout " + std::to_string(hello.robot_id()) + " (a second one)");
  std::uint64_t seq = 0;
  auto last_pose = SteadyClock::now();
  r.newClocks();
  r.linger(600, [&] {
    if (since(last_pose) * 1000 > wire::timing::kKeepAlive.count()) {
      write(pose_w, &hello);
      last_pose = SteadyClock::now();
    }
    for (const auto& next : r.newClocks()) {
      if (next.finished() ||
          std::find(next.roster().begin(), next.roster().end(), hello.robot_id()) == next.roster().end())
        continue;
      msg::Report m;
      m.robot_id(hello.robot_id());
      m.tick(next.tick());
      m.seq(seq++);
      m.pose(hello);
      m.pose().tick(next.tick());
      write(report_w, &m);
    }
  });
}

void fakeHellos(Rogue& r, const char* name, long count) {
  auto* w = r.writer<msg::RobotPosePubSubType>(wire::topic::kPose, 1);
  const auto c = r.running(20);
  auto hello = *poseOf(c, escort::kConvoyId);
  hello.role(msg::SCOUT);
  hello.tick(msg::HELLO_TICK);
  for (long i = 0; i < count; ++i) {
    hello.robot_id(static_cast<std::int32_t>(40 + i));  // ids no mission of these tests uses
    write(w, &hello);
  }
  sent(name, count, "hellos of scouts that never act");
}

// A mission configuration as the world's would be, but with another planner weight and seed: valid
// in every field (digest included), so only its writer gives it away. Transient local, written
// before the world and the robots start.
void forgedMission(Rogue& r, const char* name, long count) {
  auto* w = r.writer<msg::MissionConfigPubSubType>(wire::topic::kMission, 0);
  escort::Config c;
  c.set("weights.distance_transform", "7");
  c.set("mission.seed", "99");
  auto m = wire::toMissionMsg(c);
  for (long i = 0; i < count; ++i) write(w, &m);
  sent(name, count, "mission configuration with weights.distance_transform=7, mission.seed=99 (transient local)");
}

// A roster scout's rejection counts from an outsider: the world must count it and keep them out.
void forgedRejections(Rogue& r, const char* name, long count) {
  auto* w = r.writer<msg::RobotRejectionsPubSubType>(wire::topic::kRejections, 0);
  const auto scouts = rosterScouts(r.running(20));
  if (scouts.empty()) throw escort::Error("no scouts in the roster");
  msg::RobotRejections m;
  m.robot_id(scouts.front());
  msg::Rejection e;
  e.topic("escort/clock");
  e.reason("wrong_writer");
  e.count(999);
  m.rejected().push_back(e);
  for (long i = 0; i < count; ++i) {
    write(w, &m);
    std::this_thread::sleep_for(200ms);  // past the world's 100 ms status cadence: each one taken
  }
  sent(name, count, "rejection counts of scout " + std::to_string(scouts.front()) + " (999 forged clocks)");
}

struct Attack {
  const char* name;
  const char* what;
  long count;  // default --count
  bool early;  // sent before the mission starts (transient local), for the robots that join it
  void (*run)(Rogue&, const char*, long);
};

const std::vector<Attack>& attacks() {
  static const std::vector<Attack> all = {
      {"bad_bool_clock", "a 26-byte clock whose boolean byte is 0x7F (raw CDR)", 1, false, badBoolClock},
      {"huge_tick_clock", "a clock of tick 2^62", 1, false, hugeTickClock},
      {"nan_pose_clock", "clocks with a NaN convoy pose, one tick ahead", 1, false, nanPoseClock},
      {"nan_team", "team poses with a NaN convoy, before the convoy's", 1, false, nanTeam},
      {"team_at_goal", "team poses with the convoy at the goal", 1, false, teamAtGoal},
      {"tile_wrap", "a terrain tile at x0 = y0 = 0xFFFFFF80", 1, true, tileWrap},
      {"tile_huge_map", "a terrain tile of a 2^31-wide map", 1, true, tileHugeMap},
      {"forged_reports", "reports for roster scouts with a wall of obstacles", 200, false, forgedReports},
      {"future_reports", "a flood of reports with future ticks", 5000, false, futureReports},
      {"long_plan", "a plan of 100000 waypoints (raw CDR)", 1, false, longPlan},
      {"bad_params", "params with NaN, negative and 1e308 weights", 1, false, badParams},
      {"max_revision", "params of revision 2^64-1", 1, false, maxRevision},
      {"stolen_pose", "a pose claiming a live scout's id, then silence", 5, false, stolenPose},
      {"duplicate_scout_hello", "a second scout with a live scout's id", 1, false, duplicateScoutHello},
      {"fake_hellos", "hellos of scouts that never act", 3, false, fakeHellos},
      {"forged_mission", "a valid-looking mission configuration from an outsider", 1, true, forgedMission},
      {"forged_rejections", "a roster scout's rejection counts from an outsider", 3, false, forgedRejections},
  };
  return all;
}

}  // namespace

int main(int argc, char** argv) {
  return escort::app::runMain("escort-rogue", [&] {
    CLI::App app{
        "escort-rogue: an outsider on a mission's DDS domain that sends one attack (issue 14) and stays\n"
        "until the mission ends. Exit 0 once sent, 1 when the mission never showed up, 2 on bad usage."};
    std::optional<int> domain;
    std::string attack;
    long count = -1;
    double wait_s = 60, linger_s = 300;
    bool list = false;
    app.add_option("--domain", domain, "DDS domain id (default: $ESCORT_DOMAIN, else 0)");
    app.add_option("attack", attack, "the attack to send (--list)");
    app.add_option("--count", count, "samples (or repetitions) to send (default: the attack's)");
    app.add_option("--wait", wait_s, "seconds to wait for the mission")->capture_default_str();
    app.add_option("--linger", linger_s, "seconds to stay at most after the attack")->capture_default_str();
    app.add_flag("--list", list, "list the attacks and exit");
    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;
    if (list) {
      for (const auto& a : attacks()) std::printf("%-22s %s%s\n", a.name, a.what, a.early ? " [early]" : "");
      return 0;
    }
    const auto it = std::find_if(attacks().begin(), attacks().end(), [&](const Attack& a) { return attack == a.name; });
    if (it == attacks().end()) throw escort::UsageError("unknown attack '" + attack + "' (see --list)");
    escort::wire::installStopSignals();
    try {
      Rogue rogue(escort::wire::resolveDomain(domain), wait_s);
      it->run(rogue, it->name, count > 0 ? count : it->count);
      rogue.linger(linger_s);
    } catch (const escort::UsageError&) {
      throw;
    } catch (const escort::Error& e) {
      std::fprintf(stderr, "escort-rogue: %s: %s\n", it->name, e.what());
      return 1;
    }
    return 0;
  });
}
