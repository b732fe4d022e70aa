// escort-sim: a whole mission in one process (the MissionRunner), with progress, a summary,
// a JSON report, pictures (Fig. 4, the four panels of Fig. 12) and a video.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "escort/app/cli.hpp"
#include "escort/app/map_png.hpp"
#include "escort/app/report.hpp"
#include "escort/app/video.hpp"
#include "escort/core/error.hpp"
#include "escort/core/mission.hpp"
#include "escort/core/render.hpp"

namespace {

struct SimOptions {
  std::optional<long long> seed;
  std::optional<int> scouts;
  std::string map_file, report_file, picture_file, panels_file, video_file;
  bool quiet = false;
  long picture_at = -1;
  long video_every = 5;
};

void addSimOptions(CLI::App& app, SimOptions& o) {
  app.add_option("--seed", o.seed, "mission seed (mission.seed): map, intruders")->check(CLI::Range(0LL, 4294967295LL));
  app.add_option("--scouts", o.scouts, "number of scouts (mission.scouts)")->check(CLI::Range(0, 64));
  app.add_option("--map", o.map_file, "8-bit terrain PNG instead of a generated map");
  app.add_option("--report", o.report_file, "write the JSON report here");
  app.add_option("--picture", o.picture_file, "write a picture of the finished mission (PNG; paper Fig. 4)");
  app.add_option("--panels", o.panels_file,
                 "write the four panels of the paper's Fig. 12 side by side (PNG): true map, known map, distance "
                 "transform of the intruders in view, the one in the convoy's memory");
  app.add_option("--picture-at", o.picture_at, "take --picture and --panels at this tick instead of at the end");
  app.add_option("--video", o.video_file, "write the mission as a video of the panels (.avi: Motion JPEG; .mp4)");
  app.add_option("--video-every", o.video_every, "a video frame every this many ticks (default 5)")
      ->check(CLI::Range(1L, 1000000L));
  app.add_flag("-q,--quiet", o.quiet, "no progress lines");
}

// The pictures of tick @p tick that were asked for.
void takePictures(const SimOptions& o, const escort::MissionRunner& mission) {
  if (o.picture_file.empty() && o.panels_file.empty()) return;
  const auto pic = escort::pictureOf(mission);
  if (!o.picture_file.empty()) escort::app::savePicturePng(escort::renderMission(pic), o.picture_file, 1);
  if (!o.panels_file.empty()) escort::app::savePicturePng(escort::renderPanels(pic), o.panels_file, 1);
}

void printProgress(const escort::TickInfo& t, bool tty) {
  if (t.tick % (tty ? 10 : 200) != 0) return;
  std::fprintf(stderr,
               "%stick %5ld  to goal %7.1f cells  convoy contacts %3ld  scout contacts %4ld  scouts %2d  plan %s%s",
               tty ? "\r" : "", t.tick, t.distance_to_goal, t.convoy_contacts, t.scout_contacts, t.scouts_alive,
               escort::toString(t.plan), tty ? "   " : "\n");
}

void writeReport(const std::string& path, const std::string& report) {
  if (path.empty()) return;
  std::ofstream out(path);
  if (!out) throw escort::UsageError("cannot write report " + path);
  out << report << "\n";
}

int runSim(const escort::Config& config, const SimOptions& o) {
  std::optional<escort::TerrainMap> map;
  if (!o.map_file.empty()) map = escort::app::loadMapPng(o.map_file);
  escort::MissionRunner mission(config, std::move(map));
  std::unique_ptr<escort::app::VideoFile> video;
  if (!o.video_file.empty()) {  // opened first: a bad name or codec is exit 2 before the mission runs
    const escort::PanelLayout l{mission.world().map().width(), mission.world().map().height()};
    video = std::make_unique<escort::app::VideoFile>(o.video_file, l.width(), l.height(), 25.0);
  }
  auto frame = [&] { video->write(escort::renderPanels(escort::pictureOf(mission))); };
  const bool tty = isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  const auto& m = mission.run([&](const escort::TickInfo& t) {
    if (t.tick == o.picture_at) takePictures(o, mission);
    if (video && t.tick % o.video_every == 0) frame();
    if (!o.quiet) printProgress(t, tty);
  });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.quiet && tty) std::fprintf(stderr, "\n");
  if (video) frame(), video->close();  // the last tick, which run() reports to no callback
  writeReport(o.report_file, escort::app::reportJson(mission));
  if (o.picture_at < 0 || o.picture_at >= m.ticks - 1) takePictures(o, mission);
  std::printf(
      "outcome %s after %ld ticks (%.2f s): path %.1f cells, %ld street deviations, convoy exposure %ld "
      "(%ld contacts), scout exposure %ld (%ld contacts), formation radial error %.2f cells\n",
      escort::toString(m.outcome), m.ticks, wall, m.convoy_path_length, m.street_deviations, m.convoy_exposure,
      m.convoy_contacts, m.scout_exposure, m.scout_contacts, m.formation.radial_error_mean);
  for (const auto* f : {&o.report_file, &o.picture_file, &o.panels_file})
    if (!f->empty()) std::printf("%s: %s\n", f == &o.report_file ? "report" : "picture", f->c_str());
  if (video) std::printf("video: %s (%d frames, %s)\n", o.video_file.c_str(), video->frames(), video->codec().c_str());
  return m.outcome == escort::Outcome::GOAL_REACHED ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return escort::app::runMain("escort-sim", [&] {
    CLI::App app{
        "escort-sim: run one convoy-escort mission in one process (lockstep, deterministic).\n"
        "Exit 0 when the convoy reaches the goal, 1 when the mission ends otherwise, 2 on bad input."};
    escort::app::ConfigOptions cfg;
    escort::app::addConfigOptions(app, cfg);
    SimOptions o;
    addSimOptions(app, o);
    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;
    auto config = cfg.load();
    if (o.seed) config.set("mission.seed", std::to_string(*o.seed));
    if (o.scouts) config.set("mission.scouts", std::to_string(*o.scouts));
    return runSim(config, o);
  });
}
