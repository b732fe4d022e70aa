#pragma once
/// @file spy_record.hpp
/// @brief `escort-spy record`, `play` and the reading behind `echo --from`: a mission's samples
/// into an SQLite recording (spy_record_db.hpp) and back onto a domain, as rosbag2 does for ROS 2.
/// Independent of the rest of the spy: spy_record_hook.hpp binds it to the spy's command table.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "escort/wire/dds.hpp"

namespace escort::tools::rec {

/// @brief Joins @p domain as the spy does (escort-spy's --profile and all), with @p listener.
using Join = std::function<std::unique_ptr<escort::wire::Participant>(
    int domain, eprosima::fastdds::dds::DomainParticipantListener* listener)>;

/// @brief What `record` was given.
struct RecordOptions {
  std::string file;
  /// "pose" or "escort/pose"; empty: every mission topic but escort/intruders, whose states the
  /// clock carries too (the world writes it only while someone reads it; play makes it from the clock)
  std::vector<std::string> topics;
  bool force = false;       ///< overwrite an existing file
  double duration = 0;      ///< stop after this many seconds (0: at the mission's end or a signal)
  bool keep_going = false;  ///< do not stop at the mission's end
  /// "other": as started (the default: every sample); "low": SCHED_BATCH at nice 19, never preempting
  /// the mission, but on a busy machine it falls behind and loses what the writers' histories drop
  /// (16 clocks); "idle": SCHED_IDLE, which starves outright on a busy machine
  std::string sched = "other";
};

/// @brief What `play` was given.
struct PlayOptions {
  std::string file;
  double rate = 1;            ///< time scale: 2 plays twice as fast; 0 as fast as possible
  std::optional<int> domain;  ///< overrides the global --domain
  bool loop = false;          ///< start again at the end, until a signal
  double start_delay = 1.0;   ///< seconds for discovery before the first sample
  double linger = 1.0;        ///< seconds to stay (transient-local state for late joiners) after the last
};

/// @brief Adds record's arguments and options to @p cmd.
void addRecordOptions(CLI::App& cmd, RecordOptions& o);
/// @brief Adds play's arguments and options to @p cmd.
void addPlayOptions(CLI::App& cmd, PlayOptions& o);

/// @brief Records the mission on @p domain into o.file until a stop signal, o.duration or the final
/// escort/status (phase FINISHED). Returns the exit code. @throws UsageError on bad options.
int runRecord(int domain, const Join& join, const RecordOptions& o);
/// @brief Replays o.file on o.domain (else @p domain). Returns the exit code.
int runPlay(int domain, const Join& join, const PlayOptions& o);

/// @brief The full name of a mission topic given as "pose" or "escort/pose".
/// @throws UsageError listing the topics when there is no such topic.
std::string missionTopic(const std::string& given);

/// @brief One recorded sample, decoded.
struct RecordedSample {
  std::string topic;              ///< "escort/status"
  nlohmann::ordered_json json;    ///< the sample as escort-spy prints it (tools/src/convert.hpp)
  std::int64_t source_ns = 0;     ///< the writer's source timestamp, ns since the epoch
  std::int64_t reception_ns = 0;  ///< when the recorder received it, ns since the epoch
  std::string writer;             ///< writer GUID, "prefix|entity"
  std::uint64_t seq = 0;          ///< the writer's sequence number
};

/// @brief Calls @p use for each sample of @p topic (a full name) in @p file in reception order,
/// until it returns false; undecodable samples are skipped. Returns the samples passed to @p use.
/// @throws UsageError when @p file is not a recording or does not hold @p topic.
std::size_t readRecording(const std::string& file, const std::string& topic,
                          const std::function<bool(const RecordedSample&)>& use);

}  // namespace escort::tools::rec
