#include "fault_log.hpp"

#include <array>
#include <cstdio>

namespace escort::world {

bool FaultLog::check(bool ok, const std::string& what) {
  if (!ok) logOnce(what, "");
  return ok;
}

bool FaultLog::check(ReturnCode rc, const std::string& what) {
  if (rc == ReturnCode::RETCODE_OK) return true;
  logOnce(what, " (" + returnCodeName(rc) + ")");
  return false;
}

void FaultLog::checkTake(ReturnCode rc, const std::string& what) {
  if (rc != ReturnCode::RETCODE_NO_DATA) check(rc, what);
}

void FaultLog::logOnce(const std::string& what, const std::string& detail) {
  std::lock_guard lock(mutex_);
  if (!logged_.insert(what).second) return;
  std::fprintf(stderr, "escort-world: error: %s failed%s (logged once)\n", what.c_str(), detail.c_str());
}

std::string returnCodeName(FaultLog::ReturnCode rc) {
  static constexpr std::array<const char*, 14> kNames = {"OK",
                                                         "ERROR",
                                                         "UNSUPPORTED",
                                                         "BAD_PARAMETER",
                                                         "PRECONDITION_NOT_MET",
                                                         "OUT_OF_RESOURCES",
                                                         "NOT_ENABLED",
                                                         "IMMUTABLE_POLICY",
                                                         "INCONSISTENT_POLICY",
                                                         "ALREADY_DELETED",
                                                         "TIMEOUT",
                                                         "NO_DATA",
                                                         "ILLEGAL_OPERATION",
                                                         "NOT_ALLOWED_BY_SECURITY"};
  const auto v = rc();
  return v < kNames.size() ? kNames[v] : "return code " + std::to_string(v);
}

}  // namespace escort::world
