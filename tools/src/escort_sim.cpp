// escort-sim: a whole mission in one process (the MissionRunner), with progress, a summary,
// a JSON report and a picture.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "escort/app/cli.hpp"
#include "escort/app/map_png.hpp"
#include "escort/app/report.hpp"
#include "escort/core/error.hpp"
#include "escort/core/mission.hpp"
#include "escort/core/render.hpp"

int main(int argc, char** argv) {
  return escort::app::runMain("escort-sim", [&] {
    CLI::App app{
        "escort-sim: run one convoy-escort mission in one process (lockstep, deterministic).\n"
        "Exit 0 when the convoy reaches the goal, 1 when the mission ends otherwise, 2 on bad input."};
    escort::app::ConfigOptions cfg;
    escort::app::addConfigOptions(app, cfg);
    std::optional<long long> seed;
    std::optional<int> scouts;
    std::string map_file, report_file, picture_file;
    bool quiet = false;
    long picture_at = -1;
    app.add_option("--seed", seed, "mission seed (mission.seed): map, intruders")->check(CLI::Range(0LL, 4294967295LL));
    app.add_option("--scouts", scouts, "number of scouts (mission.scouts)")->check(CLI::Range(0, 64));
    app.add_option("--map", map_file, "8-bit terrain PNG instead of a generated map");
    app.add_option("--report", report_file, "write the JSON report here");
    app.add_option("--picture", picture_file, "write a picture of the finished mission (PNG)");
    app.add_option("--picture-at", picture_at, "take the picture at this tick instead of at the end");
    app.add_flag("-q,--quiet", quiet, "no progress lines");
    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;

    auto config = cfg.load();
    if (seed) config.set("mission.seed", std::to_string(*seed));
    if (scouts) config.set("mission.scouts", std::to_string(*scouts));
    std::optional<escort::TerrainMap> map;
    if (!map_file.empty()) map = escort::app::loadMapPng(map_file);

    escort::MissionRunner mission(config, std::move(map));
    const bool tty = isatty(STDERR_FILENO);
    const auto t0 = std::chrono::steady_clock::now();
    const auto& m = mission.run([&](const escort::TickInfo& t) {
      if (t.tick == picture_at && !picture_file.empty())
        escort::app::savePicturePng(escort::renderMission(escort::pictureOf(mission)), picture_file, 1);
      if (quiet || (t.tick % (tty ? 10 : 200) != 0)) return;
      std::fprintf(stderr,
                   "%stick %5ld  to goal %7.1f cells  convoy contacts %3ld  scout contacts %4ld  scouts %2d  plan %s%s",
                   tty ? "\r" : "", t.tick, t.distance_to_goal, t.convoy_contacts, t.scout_contacts, t.scouts_alive,
                   escort::toString(t.plan), tty ? "   " : "\n");
    });
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!quiet && tty) std::fprintf(stderr, "\n");
    const auto report = escort::app::reportJson(mission);
    if (!report_file.empty()) {
      std::ofstream out(report_file);
      if (!out) throw escort::UsageError("cannot write report " + report_file);
      out << report << "\n";
    }
    if (!picture_file.empty() && (picture_at < 0 || picture_at >= m.ticks))
      escort::app::savePicturePng(escort::renderMission(escort::pictureOf(mission)), picture_file, 1);
    std::printf(
        "outcome %s after %ld ticks (%.2f s): path %.1f cells, %ld street deviations, convoy exposure %ld "
        "(%ld contacts), scout exposure %ld (%ld contacts), formation radial error %.2f cells\n",
        escort::toString(m.outcome), m.ticks, wall, m.convoy_path_length, m.street_deviations, m.convoy_exposure,
        m.convoy_contacts, m.scout_exposure, m.scout_contacts, m.formation.radial_error_mean);
    if (!report_file.empty()) std::printf("report: %s\n", report_file.c_str());
    if (!picture_file.empty()) std::printf("picture: %s\n", picture_file.c_str());
    return m.outcome == escort::Outcome::GOAL_REACHED ? 0 : 1;
  });
}
