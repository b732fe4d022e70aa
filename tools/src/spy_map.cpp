#include "spy_map.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <thread>

#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/take.hpp"
#include "spy_map_render.hpp"
#include "spy_term.hpp"

namespace escort::tools::spy {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

namespace {

struct MapOptions {
  int follow = -1, scale = 0;
  bool once = false, no_colour = false;
  double wait = 2.0;
};

// What the spy has assembled from the topics (validated for size before use: samples are untrusted).
class MapModel {
 public:
  explicit MapModel(escort::wire::Participant& p) {
    namespace t = escort::wire::topic;
    terrain_ = p.reader(p.topic<msg::TerrainTilePubSubType>(t::kTerrain));
    report_ = p.reader(p.topic<msg::ReportPubSubType>(t::kReport));
    pose_ = p.reader(p.topic<msg::RobotPosePubSubType>(t::kPose));
    team_ = p.reader(p.topic<msg::TeamPosesPubSubType>(t::kTeam));
    plan_ = p.reader(p.topic<msg::PlanPubSubType>(t::kPlan));
  }
  void poll();
  const MapView& view() const { return view_; }
  std::uint64_t tick() const { return tick_; }
  std::size_t knownCells() const { return known_count_; }

 private:
  void onTile(const msg::TerrainTile& t);
  void onReport(const msg::Report& r);
  void setRobot(int id, bool convoy, double x, double y) {
    if (id >= 0 && id <= 1024 && std::isfinite(x) && std::isfinite(y)) robots_[id] = {id, convoy, x, y};  // untrusted
  }

  fdds::DataReader *terrain_, *report_, *pose_, *team_, *plan_;
  MapView view_;
  std::map<int, MapView::Robot> robots_;
  std::map<long, std::pair<std::uint64_t, std::pair<double, double>>> sighted_;  // id -> (tick, x, y)
  std::vector<std::pair<std::uint32_t, std::uint8_t>> early_cells_;              // patches before the terrain
  std::uint64_t tick_ = 0;
  std::size_t known_count_ = 0;
};

void MapModel::onTile(const msg::TerrainTile& t) {
  constexpr std::uint32_t kMaxSide = 1u << 14;
  if (t.map_width() == 0 || t.map_height() == 0 || t.map_width() > kMaxSide || t.map_height() > kMaxSide) return;
  if (view_.width != static_cast<int>(t.map_width()) || view_.height != static_cast<int>(t.map_height())) {
    view_.width = static_cast<int>(t.map_width());
    view_.height = static_cast<int>(t.map_height());
    view_.terrain.assign(static_cast<std::size_t>(view_.width) * view_.height, 255);
    view_.known.assign(view_.terrain.size(), 0);
    known_count_ = 0;
  }
  if (t.cells().size() != static_cast<std::size_t>(t.width()) * t.height() || t.x0() + t.width() > t.map_width() ||
      t.y0() + t.height() > t.map_height())
    return;  // inconsistent tile: dropped
  for (std::uint32_t y = 0; y < t.height(); ++y)
    for (std::uint32_t x = 0; x < t.width(); ++x)
      view_.terrain[static_cast<std::size_t>(t.y0() + y) * view_.width + t.x0() + x] = t.cells()[y * t.width() + x];
  view_.goal = {t.goal_x(), t.goal_y()};
  for (const auto& [i, v] : early_cells_)
    if (i < view_.known.size() && !view_.known[i]) view_.known[i] = 1, ++known_count_;
  early_cells_.clear();
}

void MapModel::onReport(const msg::Report& r) {
  tick_ = std::max<std::uint64_t>(tick_, r.tick());
  setRobot(r.robot_id(), false, r.pose().x(), r.pose().y());
  for (std::size_t k = 0; k < r.cell_index().size(); ++k) {
    const auto i = r.cell_index()[k];
    if (view_.known.empty()) {
      if (early_cells_.size() < (1u << 22)) early_cells_.push_back({i, 0});
    } else if (i < view_.known.size() && !view_.known[i]) {
      view_.known[i] = 1;
      ++known_count_;
    }
  }
  for (const auto& s : r.sightings())
    if (sighted_.size() < 4096 && std::isfinite(s.x()) && std::isfinite(s.y()))
      sighted_[s.intruder_id()] = {r.tick(), {s.x(), s.y()}};
}

void MapModel::poll() {
  const auto skip = [](const fdds::SampleInfo&) {};
  escort::wire::takeEach<msg::TerrainTile>(
      terrain_, [&](const auto& t, const auto&) { onTile(t); }, skip);
  escort::wire::takeEach<msg::Report>(
      report_, [&](const auto& r, const auto&) { onReport(r); }, skip);
  escort::wire::takeEach<msg::RobotPose>(
      pose_, [&](const auto& p, const auto&) { setRobot(p.robot_id(), p.role() == msg::CONVOY, p.x(), p.y()); }, skip);
  escort::wire::takeEach<msg::TeamPoses>(
      team_,
      [&](const msg::TeamPoses& t, const auto&) {
        tick_ = std::max<std::uint64_t>(tick_, t.tick());
        for (const auto& p : t.poses()) setRobot(p.robot_id(), p.role() == msg::CONVOY, p.x(), p.y());
      },
      skip);
  escort::wire::takeEach<msg::Plan>(
      plan_,
      [&](const msg::Plan& p, const auto&) {
        view_.plan.clear();
        for (const auto& w : p.path()) view_.plan.push_back({w.x(), w.y()});
      },
      skip);
  view_.robots.clear();
  for (const auto& [id, r] : robots_) view_.robots.push_back(r);
  view_.intruders.clear();
  for (const auto& [id, s] : sighted_)
    if (s.first + 50 >= tick_) view_.intruders.push_back(s.second);  // seen in the last 50 ticks
}

std::string statusLine(const MapModel& m, const MapCamera& cam, int follow, int cols) {
  const auto& v = m.view();
  const double pct = v.terrain.empty() ? 0 : 100.0 * m.knownCells() / static_cast<double>(v.terrain.size());
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "tick %llu  map %dx%d  known %.1f%%  1 px = %d cell%s  %s  C convoy, N scout, X intruder  [+ - 0 q]",
                static_cast<unsigned long long>(m.tick()), v.width, v.height, pct, cam.scale, cam.scale > 1 ? "s" : "",
                follow >= 0 ? ("follow " + std::to_string(follow)).c_str() : "whole map");
  std::string s = buf;
  if (static_cast<int>(s.size()) > cols) s.resize(static_cast<std::size_t>(cols));
  return s;
}

// Where the camera looks now: the whole map, or the followed robot at the chosen zoom.
MapCamera camera(const MapView& v, int follow, int scale, int cols, int rows) {
  MapCamera c = fitCamera(v, cols, rows);
  if (scale > 0) c.scale = scale;
  for (const auto& r : v.robots)
    if (r.id == follow) c.cx = r.x, c.cy = r.y;
  return c;
}

std::string frame(const MapModel& m, int follow, int scale, int cols, int rows, bool colour) {
  const auto cam = camera(m.view(), follow, scale, cols, rows - 1);
  std::string out;
  for (const auto& line : renderMap(m.view(), cam, cols, rows - 1, colour)) out += line + "\n";
  return out + statusLine(m, cam, follow, cols);
}

int runMap(const MapOptions& o, const Globals& g) {
  auto p = joinDomain(g);
  MapModel model(*p);
  const bool colour = !o.no_colour && terminalHasColour() && stdoutIsTerminal();
  int cols = 0, rows = 0;
  if (o.once || !stdoutIsTerminal()) {  // one frame, e.g. for a log or the README
    const auto until = Clock::now() + std::chrono::duration<double>(o.wait);
    while (Clock::now() < until && !escort::wire::stopRequested()) {
      model.poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    model.poll();
    terminalSize(cols, rows);
    std::cout << frame(model, o.follow, o.scale, cols, rows, colour) << "\n";
    return 0;
  }
  RawTerminal term;
  int scale = o.scale, follow = o.follow;
  while (!escort::wire::stopRequested()) {
    model.poll();
    terminalSize(cols, rows);
    if (scale <= 0 && follow >= 0) scale = 1;  // following: close up, until the user zooms
    std::cout << "\x1b[H" << frame(model, follow, scale, cols, rows, colour) << "\x1b[K" << std::flush;
    const int k = term.key(200);
    if (k == 'q' || k == 'Q' || k == 27) break;
    const int now = scale > 0 ? scale : camera(model.view(), follow, 0, cols, rows - 1).scale;
    if (k == '+' || k == '=') scale = std::max(1, now / 2);
    if (k == '-' || k == '_') scale = now * 2;
    if (k == '0') scale = 0, follow = o.follow;
  }
  return 0;
}

}  // namespace

Run setupMap(CLI::App& cmd) {
  auto o = std::make_shared<MapOptions>();
  cmd.add_option("--follow", o->follow, "keep robot ID in the middle (0 is the convoy)");
  cmd.add_option("--scale", o->scale, "cells per map pixel (default: the whole map fits)")->check(CLI::PositiveNumber);
  cmd.add_flag("--once", o->once, "print one frame after --wait seconds and exit (so does a non-terminal)");
  cmd.add_option("--wait", o->wait, "with --once: seconds to listen before drawing")->capture_default_str();
  cmd.add_flag("--no-colour", o->no_colour, "ASCII only: '#' obstacle, ':' known terrain");
  cmd.footer("Keys: + zoom in, - zoom out, 0 whole map, q quit (the terminal is restored).");
  return [o](const Globals& g) { return runMap(*o, g); };
}

}  // namespace escort::tools::spy
