#pragma once
/// @file fault_log.hpp
/// @brief The world's record of failed Fast DDS calls: each logged once, when it first fails (a
/// write failing every tick would otherwise flood the log).
#include <fastrtps/types/TypesBase.h>

#include <mutex>
#include <set>
#include <string>

namespace escort::world {

/// @brief Logs "escort-world: error: WHAT failed (...)" on stderr the first time WHAT fails.
/// Thread-safe: Fast DDS's receive threads report through it too.
class FaultLog {
 public:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

  /// @brief Returns @p ok (a DataWriter::write() result); logs @p what the first time it is false.
  bool check(bool ok, const std::string& what);
  /// @brief Returns whether @p rc is RETCODE_OK; logs @p what with the code's name otherwise.
  bool check(ReturnCode rc, const std::string& what);
  /// @brief The end of a take loop: RETCODE_NO_DATA is its normal end, anything else lost samples.
  void checkTake(ReturnCode rc, const std::string& what);

 private:
  void logOnce(const std::string& what, const std::string& detail);

  std::mutex mutex_;
  std::set<std::string> logged_;
};

/// @brief "TIMEOUT", "OUT_OF_RESOURCES", ...: the name of @p rc without its RETCODE_ prefix.
std::string returnCodeName(FaultLog::ReturnCode rc);

}  // namespace escort::world
