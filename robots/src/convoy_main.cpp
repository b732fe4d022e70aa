// escort-convoy: the convoy as its own process, calling core's ConvoyBrain and nothing else.
#include <optional>

#include "convoy_app.hpp"
#include "escort/app/cli.hpp"
#include "escort/wire/dds.hpp"
#include "escort/wire/security.hpp"

int main(int argc, char** argv) {
  return escort::app::runMain("escort-convoy", [&] {
    CLI::App app{
        "escort-convoy: the convoy of a distributed escort mission (paper IV.C): fuses its own and the\n"
        "scouts' reports, repairs its D* Lite plan and follows it, over DDS."};
    escort::app::ConfigOptions cfg;
    escort::app::addConfigOptions(app, cfg);
    std::optional<int> domain;
    escort::robots::ConvoyOptions opt;
    std::optional<std::string> security;
    escort::app::addSecurityOption(app, security);
    app.add_option("--domain", domain, "DDS domain id (default: $ESCORT_DOMAIN, else 0)");
    app.add_option("--wait", opt.wait_s, "seconds to wait for the world")->capture_default_str();
    app.add_option("--report-wait", opt.report_wait_s, "seconds to wait for a scout's reports of a tick")
        ->capture_default_str();
    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;
    escort::app::ConfigOrigins origins;
    const auto config = cfg.load(&origins);
    (void)escort::missionParams(config);  // bad own values: exit 2 before joining
    opt.clock_timeout_s = config.getDouble("mission.clock_timeout");
    escort::wire::installStopSignals();
    opt.domain = escort::wire::resolveDomain(domain);
    escort::wire::enableSecurity(security, "convoy");
    return escort::robots::runJoining("escort-convoy", [&] {
      escort::robots::ConvoyApp convoy(config, origins, opt);
      return convoy.run();
    });
  });
}
