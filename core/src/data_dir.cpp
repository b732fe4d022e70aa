#include "escort/core/data_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace escort {

std::string dataDir() {
  if (const char* env = std::getenv("ESCORT_DATA_DIR"); env && *env) return env;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "share/escort";
  return (exe.parent_path().parent_path() / "share" / "escort").string();
}

}  // namespace escort
