#pragma once
/// @file topic_table.hpp
/// @brief escort's topics as the tools know them, in one table: spy list/echo/hz/bw, record, play
/// and echo --from all read it, so that a topic the mission writes cannot be missing from one of
/// them (tests/unit/tools/test_topic_table.cpp checks it against wire::topic's names).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "escort/wire/dds.hpp"

namespace escort::tools {

/// @brief One sample's serialized CDR, its 4-byte encapsulation header included.
using CdrBytes = std::vector<std::uint8_t>;

/// @brief One of escort's topics.
struct TopicEntry {
  std::string name;         ///< "escort/pose"
  std::string short_name;   ///< "pose"
  std::string type_name;    ///< the registered type, "escort::msg::RobotPose"
  std::string idl_type;     ///< the struct of idl/escort.idl, "RobotPose"
  std::string qos_profile;  ///< the data_writer / data_reader profile of config/escort_qos.xml
  /// recorded when `record` is given no topics (escort/intruders is not: the clock carries the same
  /// states, and the world writes the topic only while someone reads it; play makes it from the clock)
  bool recorded_by_default = true;
  /// @brief The sample as the tools print it (convert.hpp); nullopt when @p cdr does not decode.
  std::optional<nlohmann::ordered_json> (*to_json)(const CdrBytes& cdr) = nullptr;
  /// @brief Whether @p cdr decodes into the topic's type.
  bool (*decodes)(const CdrBytes& cdr) = nullptr;
  /// @brief The topic @p name on @p p with a type that passes the CDR bytes untouched
  /// (spy_record_raw.hpp's RawType): read and written without decoding.
  eprosima::fastdds::dds::Topic* (*raw_topic)(escort::wire::Participant& p, const std::string& name) = nullptr;
};

/// @brief Every topic of the wire contract (escort::wire::topic), in DESIGN.md's order.
const std::vector<TopicEntry>& topicTable();

/// @brief The entry of @p given ("pose" or "escort/pose"); nullptr when there is none.
const TopicEntry* findTopic(const std::string& given);

/// @brief The entry of @p given ("pose" or "escort/pose").
/// @throws escort::UsageError (exit 2) listing the topics when there is no such topic.
const TopicEntry& topicEntry(const std::string& given);

/// @brief The short names, space-separated: "clock terrain ... belief_record", for --help texts.
std::string topicShortNames();

}  // namespace escort::tools
