// escort-world: the world authority of a distributed escort mission.
#include <cstdio>

#include "escort/app/cli.hpp"
#include "escort/app/map_png.hpp"
#include "escort/core/map_generator.hpp"
#include "escort/core/render.hpp"
#include "escort/wire/dds.hpp"
#include "escort/wire/security.hpp"
#include "world_app.hpp"

int main(int argc, char** argv) {
  return escort::app::runMain("escort-world", [&] {
    CLI::App app{
        "escort-world: the world authority of a distributed escort mission. Publishes the terrain\n"
        "(tiles), the clock and the intruders over DDS, scores the mission and writes the report."};
    escort::app::ConfigOptions cfg;
    escort::app::addConfigOptions(app, cfg);
    std::optional<long long> seed;
    std::optional<int> domain, scouts;
    std::optional<double> rate;
    std::string map_file;
    escort::world::WorldOptions opt;
    bool lockstep = false;
    std::optional<std::string> security;
    escort::app::addSecurityOption(app, security);
    app.add_option("--seed", seed, "mission seed (mission.seed)")->check(CLI::Range(0LL, 4294967295LL));
    app.add_option("--map", map_file, "8-bit terrain PNG instead of a generated map")->excludes("--seed");
    app.add_option("--domain", domain, "DDS domain id (default: $ESCORT_DOMAIN, else 0)");
    app.add_option("--scouts", scouts, "scouts to wait for before tick 0 (default: mission.scouts)")
        ->check(CLI::Range(0, 64));
    app.add_option("--wait", opt.wait_s, "seconds to wait for the team before tick 0")->capture_default_str();
    auto* lk = app.add_flag("--lockstep", lockstep, "lockstep ticks: deterministic (the default)");
    app.add_option("--rate", rate, "free-running at this many ticks per second")
        ->excludes(lk)
        ->check(CLI::PositiveNumber);
    app.add_option("--report", opt.report_file, "write the JSON report here");
    app.add_option("--picture", opt.picture_file, "write a picture of the finished mission (PNG)");
    app.add_option("--stats", opt.stats_file, "write tick round-trip statistics (JSON) here");
    app.add_option("--status-every", opt.status_every,
                   "publish escort/status every this many ticks (default: ten times a second)")
        ->check(CLI::Range(1, 1000000));
    app.add_flag("-q,--quiet", opt.quiet, "no progress lines");
    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;

    auto config = cfg.load();
    if (seed) config.set("mission.seed", std::to_string(*seed));
    if (scouts) config.set("mission.scouts", std::to_string(*scouts));
    opt.domain = escort::wire::resolveDomain(domain);
    escort::wire::enableSecurity(security, "world");
    opt.scouts = static_cast<int>(config.getInt("mission.scouts"));
    opt.rate_hz = rate;
    auto map =
        map_file.empty() ? escort::generateMap(escort::mapGeneratorParams(config)) : escort::app::loadMapPng(map_file);
    escort::wire::installStopSignals();
    escort::world::WorldApp world(config, std::move(map), opt);
    return world.run();
  });
}
