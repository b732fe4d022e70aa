// The configuration as every program reads it (--config FILE, then each --set key=value): the
// input is the YAML file, a NUL byte, then one assignment a line. Bad input must end as an
// InputError (exit 2, naming the file or key); a configuration that loads must give mission
// parameters, and its YAML (--print-config) must load again to the same values.
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "escort/app/config_file.hpp"
#include "escort/core/error.hpp"
#include "escort/core/mission_params.hpp"
#include "fuzz_common.hpp"

using namespace escort;

namespace {

const std::string& scratch() {
  static const std::string path = "/tmp/escort-fuzz-config-" + std::to_string(::getpid()) + ".yaml";
  return path;
}

void write(const std::string& text) {
  std::ofstream out(scratch(), std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) fuzz::finding("cannot write " + scratch());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto nul = input.find('\0');
  std::vector<std::string> sets;
  if (nul != std::string::npos) {
    for (std::size_t at = nul + 1; at <= input.size();) {
      const auto end = std::min(input.find('\n', at), input.size());
      if (end > at) sets.push_back(input.substr(at, end - at));
      at = end + 1;
    }
  }
  write(input.substr(0, nul));
  Config config;
  try {
    config = app::loadConfig(scratch(), sets);
    (void)missionParams(config);
  } catch (const InputError&) {
    return 0;
  }
  const auto json = app::configJson(config);
  write(app::configYaml(config));
  try {
    if (app::configJson(app::loadConfig(scratch())) != json) fuzz::finding("configYaml does not load back the same");
  } catch (const InputError& e) {
    fuzz::finding(std::string("configYaml does not load again: ") + e.what());
  }
  return 0;
}
