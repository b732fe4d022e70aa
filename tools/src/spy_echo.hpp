#pragma once
/// @file spy_echo.hpp
/// @brief How `escort-spy echo` prints one sample (human-readable, --json, --field, --filter,
/// --info), reusable by any source of samples: the live reader and `echo --from FILE` (spy_record).
#include <fastdds/rtps/common/Guid.h>

#include <CLI/CLI.hpp>
#include <cstdint>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <iosfwd>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "spy_command.hpp"

namespace escort::tools::spy {

class Filter;  // spy_filter.hpp

/// @brief Where a sample came from (the SampleInfo's parts that --info prints).
struct SampleMeta {
  std::string topic;                        ///< full topic name, e.g. "escort/pose"
  std::int64_t source_timestamp_ns = 0;     ///< writer's source timestamp, ns since the epoch
  std::string writer_guid;                  ///< e.g. "01.0f.3c.5a.10.27.00.00.01.00.00.00|0.0.1.3"
  std::uint64_t sequence_number = 0;        ///< the writer's RTPS sequence number of the sample
  std::int64_t reception_timestamp_ns = 0;  ///< when this process received it (0: unknown)
};

/// @brief @p guid as "prefix|entity" in hex, e.g. "01.0f.3c.5a.10.27.00.00.01.00.00.00|0.0.1.3".
std::string guidString(const eprosima::fastrtps::rtps::GUID_t& guid);

/// @brief The SampleMeta of a sample of @p topic taken with @p info.
SampleMeta sampleMeta(const std::string& topic, const eprosima::fastdds::dds::SampleInfo& info);

/// @brief The sample-printing options of `echo` (and of `echo --from`).
struct EchoPrintOptions {
  bool json = false;   ///< one JSON object per line instead of the human-readable form
  std::string field;   ///< a dotted path ("pose.x", "poses.0.robot_id"): print only that field
  std::string filter;  ///< a filter expression (spy_filter.hpp); empty: every sample
  bool info = false;   ///< add source timestamp, writer GUID and sequence number
};

/// @brief Everything `escort-spy echo` was given.
struct EchoCommandOptions {
  std::string topic;      ///< as given: "pose" or "escort/pose"
  std::size_t count = 0;  ///< stop after this many printed samples (0: never)
  double timeout = 0;     ///< give up after this many seconds (0: never); exit 1 if none printed
  std::string from;       ///< --from FILE: read a recording instead of the domain (spy_record)
  EchoPrintOptions print;
};

/// @brief Adds --json, --field, --filter and --info to @p cmd, stored in @p o.
void addEchoPrintOptions(CLI::App& cmd, EchoPrintOptions& o);

/// @brief Prints samples as EchoPrintOptions say. Build one per command run.
class EchoPrinter {
 public:
  /// @throws escort::UsageError (exit 2) when the filter does not parse (with the position).
  explicit EchoPrinter(EchoPrintOptions o);
  ~EchoPrinter();
  EchoPrinter(EchoPrinter&&) noexcept;
  EchoPrinter& operator=(EchoPrinter&&) noexcept;

  /// @brief Prints @p sample (the JSON of convert.hpp's toJson) with @p meta to @p out and flushes.
  /// @returns false when the sample did not pass the filter or lacks --field (nothing printed):
  /// --count counts the printed samples only.
  bool print(const nlohmann::ordered_json& sample, const SampleMeta& meta, std::ostream& out);

 private:
  EchoPrintOptions options_;
  std::unique_ptr<Filter> filter_;
};

/// @brief `echo TOPIC [--count N] [--timeout S] [--from FILE] [--json] [--field F] [--filter E] [--info]`.
Run setupEcho(CLI::App& cmd);

}  // namespace escort::tools::spy
