// escort-scout: one scout robot as its own process, calling core's ScoutBrain and nothing else.
#include <optional>

#include "escort/app/cli.hpp"
#include "escort/wire/dds.hpp"
#include "escort/wire/security.hpp"
#include "escort/wire/watch.hpp"
#include "scout_app.hpp"

int main(int argc, char** argv) {
  return escort::app::runMain("escort-scout", [&] {
    CLI::App app{
        "escort-scout: one scout of a distributed escort mission (paper IV.B): senses, keeps the\n"
        "formation around the convoy and reports map patches and intruder sightings over DDS."};
    escort::app::ConfigOptions cfg;
    escort::app::addConfigOptions(app, cfg);
    std::optional<int> domain;
    escort::robots::ScoutOptions opt;
    std::optional<std::string> security;
    escort::app::addSecurityOption(app, security);
    app.add_option("--id", opt.id, "scout id, 1..64")->required()->check(CLI::Range(1, 64));
    app.add_option("--domain", domain, "DDS domain id (default: $ESCORT_DOMAIN, else 0)");
    app.add_option("--wait", opt.wait_s, "seconds to wait for the world")->capture_default_str();
    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;
    escort::app::ConfigOrigins origins;
    const auto config = cfg.load(&origins);
    (void)escort::missionParams(config);  // bad own values: exit 2 before joining
    opt.clock_timeout_s = config.getDouble("mission.clock_timeout");
    escort::wire::installStopSignals();
    opt.domain = escort::wire::resolveDomain(domain);
    escort::wire::enableSecurity(security, escort::wire::robotIdentity(opt.id));
    const auto me = escort::wire::robotParticipantName(opt.id);
    return escort::robots::runJoining(me.c_str(), [&] {
      escort::robots::ScoutApp scout(config, origins, opt);
      return scout.run();
    });
  });
}
