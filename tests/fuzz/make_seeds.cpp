// Writes the seed corpora of tests/fuzz/corpus/<target>/: valid samples of every topic, serialized
// by the generated PubSubTypes (records framed as fuzz_common.hpp's records() reads them), a
// configuration and PNG maps. Usage: fuzz_make_seeds <corpus dir> (tests/fuzz/run.sh --seeds).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <tuple>

#include "escort/app/map_png.hpp"
#include "escort/core/scout.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/convert.hpp"
#include "escort/wire/mission.hpp"
#include "fuzz_common.hpp"

using namespace escort;
namespace fs = std::filesystem;
using Blob = std::vector<std::uint8_t>;

namespace {

fs::path g_dir;

template <class PubSubType>
Blob cdr(typename PubSubType::type m) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  if (!type.serialize(&m, &payload)) fuzz::finding("serialize failed");
  return Blob(payload.data, payload.data + payload.length);
}

Blob frame(const std::vector<Blob>& samples) {
  Blob out;
  for (const auto& s : samples) {
    if (s.size() > 0xFFFF) fuzz::finding("a seed sample over 64 KB");
    out.push_back(static_cast<std::uint8_t>(s.size() & 0xFF));
    out.push_back(static_cast<std::uint8_t>(s.size() >> 8));
    out.insert(out.end(), s.begin(), s.end());
  }
  return out;
}

void save(const std::string& target, const std::string& name, const Blob& bytes) {
  fs::create_directories(g_dir / target);
  std::ofstream(g_dir / target / name, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

void saveText(const std::string& target, const std::string& name, const std::string& text) {
  save(target, name, Blob(text.begin(), text.end()));
}

RobotState convoyAt(double dy) {
  const auto& map = fuzz::fixtureMap();
  return {kConvoyId, {map.start.x + 0.5, map.start.y + 0.5 + dy, 1.5708, 1, 0}, Behaviour::FOLLOW_PLAN};
}

RobotState scoutAt(int id, double dy) {
  auto p = initialScoutPose(fuzz::fixtureMap(), id, 2);
  p.y += dy;
  p.v = 1;
  return {id, p, Behaviour::CIRCULAR_FORMATION};
}

IntruderState intruder(int id, double x, double y) { return {id, x, y, 0.5, false, -1}; }

void poses() {
  std::vector<Blob> s{cdr<msg::RobotPosePubSubType>(wire::toMsg(scoutAt(1, 0), msg::HELLO_TICK))};
  for (int t = 0; t < 3; ++t) s.push_back(cdr<msg::RobotPosePubSubType>(wire::toMsg(scoutAt(1, t + 1), t)));
  s.push_back(cdr<msg::RobotPosePubSubType>(wire::toMsg(convoyAt(0), msg::HELLO_TICK)));
  save("pose", "hello_then_ticks", frame(s));
}

msg::Clock clockOf(std::uint64_t tick, bool finished) {
  msg::Clock c;
  c.tick(tick);
  c.roster({0, 1, 2});
  const std::uint64_t prev = tick == 0 ? msg::HELLO_TICK : tick - 1;
  for (const auto& r : {convoyAt(tick), scoutAt(1, tick), scoutAt(2, tick)}) c.poses().push_back(wire::toMsg(r, prev));
  if (tick > 0) c.reporters({1, 2});
  for (const auto& i : {intruder(0, 30.5, 40.5), intruder(1, 10.5, 20.5)}) c.intruders().push_back(wire::toMsg(i));
  c.lockstep(true);
  c.finished(finished);
  return c;
}

void clocks() {
  save("clock", "ticks_0_to_3",
       frame({cdr<msg::ClockPubSubType>(clockOf(0, false)), cdr<msg::ClockPubSubType>(clockOf(1, false)),
              cdr<msg::ClockPubSubType>(clockOf(2, false)), cdr<msg::ClockPubSubType>(clockOf(3, true))}));
  msg::Intruders m;
  m.tick(7);
  m.intruders(clockOf(7, false).intruders());
  save("intruders", "two", cdr<msg::IntrudersPubSubType>(m));
}

TerrainMap wideMap() {  // two tiles across, the second narrower than TILE_SIZE
  TerrainMap m;
  m.cells = Grid<std::uint8_t>(msg::TILE_SIZE + 4, 16, encodeOffStreet(0.1));
  for (int x = 0; x < m.width(); ++x) m.cells(x, 8) = encodeStreet(0.5);
  const auto ends = findEndpoints(m.cells);
  m.start = ends->first;
  m.goal = ends->second;
  return m;
}

void terrain() {
  std::vector<Blob> one;
  for (const auto& t : wire::toTiles(fuzz::fixtureMap())) one.push_back(cdr<msg::TerrainTilePubSubType>(t));
  save("terrain", "fixture_map", frame(one));
  std::vector<Blob> two;
  for (const auto& t : wire::toTiles(wideMap())) two.push_back(cdr<msg::TerrainTilePubSubType>(t));
  save("terrain", "two_tiles", frame(two));
  const auto dir = fs::temp_directory_path() / "escort-fuzz-seeds.png";
  for (const auto& [name, map] : {std::pair{"fixture_map.png", fuzz::fixtureMap()}, std::pair{"wide.png", wideMap()}}) {
    app::saveMapPng(map, dir.string());
    std::ifstream in(dir, std::ios::binary);
    save("map_png", name, Blob(std::istreambuf_iterator<char>(in), {}));
  }
  fs::remove(dir);
}

msg::Report reportOf(int id, std::uint64_t tick) {
  const auto s = scoutAt(id, tick);
  MapPatch patch;
  const auto& cells = fuzz::fixtureMap().cells;
  for (int dy = -4; dy <= 4; ++dy)
    for (int dx = -4; dx <= 4; ++dx) {
      const Cell c{static_cast<int>(s.pose.x) + dx, static_cast<int>(s.pose.y) + dy};
      if (!cells.inside(c)) continue;
      patch.cells.push_back(static_cast<std::uint32_t>(cells.index(c)));
      patch.values.push_back(cells[c]);
    }
  return wire::toMsg(s, tick, tick, patch, {{0, s.pose.x + 5, s.pose.y + 5}});
}

void reports() {
  save("report", "two_scouts_two_ticks",
       frame({cdr<msg::ReportPubSubType>(reportOf(1, 3)), cdr<msg::ReportPubSubType>(reportOf(2, 3)),
              cdr<msg::ReportPubSubType>(reportOf(1, 4)), cdr<msg::ReportPubSubType>(reportOf(2, 4))}));
  std::vector<Blob> team;
  for (std::uint64_t t = 0; t < 3; ++t) {
    msg::TeamPoses m;
    m.tick(t);
    for (const auto& r : {convoyAt(t), scoutAt(1, t), scoutAt(2, t)}) m.poses().push_back(wire::toMsg(r, t));
    team.push_back(cdr<msg::TeamPosesPubSubType>(m));
  }
  save("team", "ticks_0_to_2", frame(team));
}

void planAndParams() {
  PlanResult p;
  p.status = PlanStatus::OK;
  const auto& map = fuzz::fixtureMap();
  for (int y = map.start.y; y <= map.goal.y; ++y) p.path.push_back({map.start.x, y});
  p.cost = 1000 * static_cast<Cost>(p.path.size());
  save("plan", "straight", cdr<msg::PlanPubSubType>(wire::toMsg(5, p)));
  save("plan", "no_path", cdr<msg::PlanPubSubType>(wire::toMsg(5, PlanResult{})));
  save("params", "two_revisions",
       frame({cdr<msg::ParamsPubSubType>(wire::toMsg(1, CostWeights{1, 0, 1, 0})),
              cdr<msg::ParamsPubSubType>(wire::toMsg(2, CostWeights{2, 0.5, 3, 1}))}));
  msg::Status st;
  st.tick(12);
  st.phase(msg::RUNNING);
  st.convoy_x(8.5);
  st.convoy_y(20.5);
  st.distance_to_goal(40);
  save("status", "running", cdr<msg::StatusPubSubType>(st));
  st.phase(msg::FINISHED);
  st.report_json(R"({"outcome": "goal_reached", "ticks": 12})");
  msg::Rejection r;
  r.topic("escort/team");
  r.reason("wrong_writer");
  r.count(3);
  st.rejected().push_back(r);
  save("status", "finished", cdr<msg::StatusPubSubType>(st));
}

void missionBeliefRejections() {
  save("mission", "defaults", cdr<msg::MissionConfigPubSubType>(wire::toMissionMsg(Config())));
  const auto& map = fuzz::fixtureMap();
  BeliefMap belief(fuzz::kWidth, fuzz::kHeight, fuzz::params().belief);
  std::vector<std::uint32_t> cells;
  std::vector<std::uint8_t> values;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < fuzz::kWidth; ++x) {
      cells.push_back(static_cast<std::uint32_t>(y * fuzz::kWidth + x));
      values.push_back(map.cells(x, y));
    }
  belief.applyPatch(cells, values);
  save("belief", "one_tile", frame({cdr<msg::BeliefTilePubSubType>(wire::toBeliefTile(belief, 0, 7))}));
  msg::RobotRejections rj;
  rj.robot_id(2);
  for (const auto& [topic, reason, n] : {std::tuple{"escort/clock", "wrong_writer", 3}, {"escort/team", "non_finite", 1}}) {
    msg::Rejection r;
    r.topic(topic);
    r.reason(reason);
    r.count(n);
    rj.rejected().push_back(r);
  }
  save("rejections", "two", cdr<msg::RobotRejectionsPubSubType>(rj));
}

void configs(const fs::path& source) {
  std::ifstream in(source / "config" / "default.yaml");
  std::stringstream yaml;
  yaml << in.rdbuf();
  saveText("config", "default_yaml", yaml.str());
  saveText("config", "nested_and_sets",
           std::string("mission:\n  seed: 7\n  scouts: 3\nweights: {distance: 2.5, gradient: 0.25}\nplanner:\n  "
                       "unknown: pessimistic\n") +
               '\0' + "map.width=64\nscout.r_scout=12.5\nmission.seed=42");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: fuzz_make_seeds <corpus dir> <source dir>\n";
    return 2;
  }
  g_dir = argv[1];
  poses();
  clocks();
  terrain();
  reports();
  planAndParams();
  missionBeliefRejections();
  configs(argv[2]);
  return 0;
}
