#pragma once
/// @file spy_record_db.hpp
/// @brief A recording of a mission in SQLite, laid out as rosbag2's sqlite3 storage: a `topics`
/// table (name, type, serialization format, the QoS the writers offered, the IDL) and a `messages`
/// table (topic id, reception time, source time, writer GUID, sequence number, the CDR payload as
/// received, encapsulation header included), plus a `metadata` key/value table.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace escort::tools::rec {

/// @brief Closes an open database; a constructor that throws after opening it closes it too.
struct DbClose {
  void operator()(sqlite3* db) const;
};
using Db = std::unique_ptr<sqlite3, DbClose>;

/// @brief One row of `topics`.
struct TopicRow {
  std::int64_t id = 0;
  std::string name;  ///< "escort/pose"
  std::string type;  ///< "escort::msg::RobotPose"
  std::string qos;   ///< JSON: reliability, durability, history, depth, ... (what the writers offered)
  std::string idl;   ///< the text of idl/escort.idl the recorder was built with
};

/// @brief One row of `messages`.
struct MessageRow {
  std::int64_t topic_id = 0;
  std::int64_t timestamp_ns = 0;   ///< reception time, ns since the epoch (the replay's clock)
  std::int64_t source_ns = 0;      ///< the writer's source timestamp, ns since the epoch
  std::string writer;              ///< writer GUID, "prefix|entity" in hex
  std::uint64_t seq = 0;           ///< the writer's RTPS sequence number
  std::vector<std::uint8_t> data;  ///< CDR payload with its 4-byte encapsulation header
};

/// @brief Writes a recording: WAL journal, each append() one transaction, so that a crash loses
/// at most what was not yet appended.
class RecordingWriter {
 public:
  /// @brief Creates @p file. @throws UsageError naming the file when it exists (and not @p overwrite)
  /// or cannot be created.
  RecordingWriter(const std::string& file, bool overwrite);
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  /// @brief Adds a topic; returns its id.
  std::int64_t addTopic(const TopicRow& t);
  /// @brief Replaces the QoS text of topic @p id (once a writer was discovered).
  void setQos(std::int64_t id, const std::string& qos);
  /// @brief Appends @p rows in one transaction (committed when this returns).
  void append(const std::vector<MessageRow>& rows);
  /// @brief Sets a metadata key.
  void setMetadata(const std::string& key, const std::string& value);

 private:
  void exec(const char* sql);
  std::string file_;
  Db db_;
  sqlite3_stmt* insert_ = nullptr;
};

/// @brief Reads a recording.
class RecordingReader {
 public:
  /// @brief Opens @p file read-only. @throws UsageError naming the file when it is missing or not
  /// an escort recording.
  explicit RecordingReader(const std::string& file);
  ~RecordingReader();
  RecordingReader(const RecordingReader&) = delete;
  RecordingReader& operator=(const RecordingReader&) = delete;

  std::vector<TopicRow> topics() const;
  /// @brief The value of a metadata key, if any.
  std::optional<std::string> metadata(const std::string& key) const;
  /// @brief Messages in reception order (of @p topic_id only, when given); stops when @p use
  /// returns false. Returns the number of messages passed to @p use.
  std::size_t forEach(std::optional<std::int64_t> topic_id, const std::function<bool(const MessageRow&)>& use) const;

 private:
  std::string file_;
  Db db_;
};

}  // namespace escort::tools::rec
