#pragma once
/// @file spy_topics.hpp
/// @brief The mission's topics as escort-spy sees them: names, types, and a typed reader ("tap")
/// that hands each sample on as JSON with its metadata and serialized size.
#include <cstddef>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "escort/wire/dds.hpp"
#include "spy_echo.hpp"

namespace escort::tools::spy {

/// @brief The full name of a topic given as "pose" or "escort/pose" (topic_table.hpp's table).
/// @throws escort::UsageError (exit 2) listing the topics when there is no such topic.
std::string resolveTopic(const std::string& given);

/// @brief Called for each sample: its JSON (convert.hpp), metadata, serialized size in bytes.
using SampleSink = std::function<void(const nlohmann::ordered_json&, const SampleMeta&, std::size_t bytes)>;

/// @brief A reader on one topic (its QoS profile) that takes the CDR bytes and decodes them with the
/// table's converter: one code path for every topic of the table.
class Tap {
 public:
  virtual ~Tap() = default;
  /// @brief Takes every sample the reader holds now, calling @p sink on each valid one.
  /// @returns how many were taken (undecodable ones are dropped and counted in undecodable()).
  virtual std::size_t drain(const SampleSink& sink) = 0;
  /// @brief The DDS reader (for waits and statuses).
  virtual eprosima::fastdds::dds::DataReader* reader() const = 0;
  /// @brief Samples dropped because they did not decode.
  virtual std::size_t undecodable() const = 0;
};

/// @brief A tap on @p topic (a full name of topicTable()) of @p p, with the topic's reader
/// profile; a KEEP_LAST history of at least @p min_depth samples when that is more than the
/// profile's (a monitor that polls must not lose the clock's samples to a depth of 16).
std::unique_ptr<Tap> makeTap(escort::wire::Participant& p, const std::string& topic, int min_depth = 0);

}  // namespace escort::tools::spy
