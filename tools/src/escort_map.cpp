// escort-map: generate, inspect and render terrain maps (paper Fig. 1-2).
#include <iostream>
#include <nlohmann/json.hpp>

#include "escort/app/cli.hpp"
#include "escort/app/map_png.hpp"
#include "escort/core/map_generator.hpp"
#include "escort/core/render.hpp"
#include "escort/core/terrain.hpp"

int main(int argc, char** argv) {
  return escort::app::runMain("escort-map", [&] {
    CLI::App app{
        "escort-map: generate, inspect and render escort terrain maps (8-bit PNG, paper encoding:\n"
        "0 obstacle, 1-127 off-street height, 128-255 street height)"};
    app.require_subcommand(1);
    escort::app::ConfigOptions cfg;

    auto* gen = app.add_subcommand("generate", "generate a seeded map like the paper's Fig. 2");
    std::uint64_t seed = 1;
    int width = 0, height = 0;
    std::string out;
    gen->add_option("--seed", seed, "seed; same seed, same bytes")->capture_default_str();
    gen->add_option("--width", width, "width in cells (default: map.width, 250)")->check(CLI::Range(16, 8000));
    gen->add_option("--height", height, "height in cells (default: map.height, 1000)")->check(CLI::Range(16, 8000));
    gen->add_option("-o,--output", out, "output PNG")->required();
    escort::app::addConfigOptions(*gen, cfg);

    auto* info = app.add_subcommand("info", "print sizes, class shares, start and goal as JSON");
    std::string in;
    info->add_option("map", in, "map PNG")->required();

    auto* render = app.add_subcommand("render", "render a colour picture like the paper's Fig. 1");
    int scale = 1;
    render->add_option("map", in, "map PNG")->required();
    render->add_option("-o,--output", out, "output PNG")->required();
    render->add_option("--scale", scale, "integer zoom")->check(CLI::Range(1, 16))->capture_default_str();

    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;

    if (*gen) {
      auto p = escort::mapGeneratorParams(cfg.load());
      p.seed = seed;
      if (width) p.width = width;
      if (height) p.height = height;
      const auto map = escort::generateMap(p);
      escort::app::saveMapPng(map, out);
      std::cout << "wrote " << out << " (" << map.width() << " x " << map.height() << ", seed " << seed << ")\n";
    } else if (*info) {
      const auto map = escort::app::loadMapPng(in);
      const auto s = escort::terrainStats(map.cells);
      nlohmann::ordered_json j;
      j["file"] = in;
      j["width"] = map.width();
      j["height"] = map.height();
      j["obstacle_share"] = s.obstacle;
      j["street_share"] = s.street;
      j["off_street_share"] = s.off_street;
      j["start"] = {map.start.x, map.start.y};
      j["goal"] = {map.goal.x, map.goal.y};
      char hex[17];
      std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(escort::digest(map.cells)));
      j["digest"] = hex;
      std::cout << j.dump(2) << "\n";
    } else if (*render) {
      const auto map = escort::app::loadMapPng(in);
      escort::app::savePicturePng(escort::renderMap(map), out, scale);
      std::cout << "wrote " << out << "\n";
    }
    return 0;
  });
}
