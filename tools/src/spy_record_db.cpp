#include "spy_record_db.hpp"

#include <sqlite3.h>

#include <filesystem>

#include "escort/core/error.hpp"

namespace escort::tools::rec {

namespace {

constexpr const char* kFormat = "escort-recording-1";

constexpr const char* kSchema = R"sql(
CREATE TABLE metadata(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, type TEXT NOT NULL,
                    serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL,
                    type_description TEXT NOT NULL, type_description_encoding TEXT NOT NULL);
CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL REFERENCES topics(id),
                      timestamp INTEGER NOT NULL, source_timestamp INTEGER NOT NULL,
                      writer TEXT NOT NULL, seq INTEGER NOT NULL, data BLOB NOT NULL);
CREATE INDEX timestamp_idx ON messages(timestamp ASC);
)sql";

// A prepared statement, finalized on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::string& file) {
    if (sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) != SQLITE_OK)
      throw UsageError("recording " + file + ": " + sqlite3_errmsg(db) + " (not an escort recording?)");
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() const { return s_; }

 private:
  sqlite3_stmt* s_ = nullptr;
};

std::string text(sqlite3_stmt* s, int col) {
  const auto* p = sqlite3_column_text(s, col);
  return p ? reinterpret_cast<const char*>(p) : "";
}

// Opens @p file; sqlite hands out a handle even when the open fails: it is closed with the error.
Db openDb(const std::string& file, int flags, const char* what) {
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(file.c_str(), &raw, flags, nullptr);
  Db db(raw);
  if (rc != SQLITE_OK) throw UsageError(what + file + ": " + (raw ? sqlite3_errmsg(raw) : "out of memory"));
  return db;
}

}  // namespace

void DbClose::operator()(sqlite3* db) const { sqlite3_close(db); }

RecordingWriter::RecordingWriter(const std::string& file, bool overwrite) : file_(file) {
  namespace fs = std::filesystem;
  if (fs::exists(file)) {
    if (!overwrite) throw UsageError("recording " + file + " exists (remove it, or --force)");
    for (const auto* suffix : {"", "-wal", "-shm"}) fs::remove(file + suffix);
  }
  db_ = openDb(file, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, "cannot create recording ");
  // WAL with synchronous NORMAL: a committed transaction survives a crash of this process.
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=NORMAL");
  exec(kSchema);
  setMetadata("format", kFormat);
  if (sqlite3_prepare_v2(db_.get(),
                         "INSERT INTO messages(topic_id, timestamp, source_timestamp, writer, seq, data) "
                         "VALUES(?, ?, ?, ?, ?, ?)",
                         -1, &insert_, nullptr) != SQLITE_OK)
    throw Error("recording " + file_ + ": " + sqlite3_errmsg(db_.get()));
}

RecordingWriter::~RecordingWriter() {
  sqlite3_finalize(insert_);  // db_ closes after it
}

void RecordingWriter::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_.get(), sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : "unknown error";
    sqlite3_free(err);
    throw Error("recording " + file_ + ": " + why);
  }
}

std::int64_t RecordingWriter::addTopic(const TopicRow& t) {
  Statement s(db_.get(),
              "INSERT INTO topics(name, type, serialization_format, offered_qos_profiles, type_description, "
              "type_description_encoding) VALUES(?, ?, 'cdr', ?, ?, 'idl')",
              file_);
  sqlite3_bind_text(s.get(), 1, t.name.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.get(), 2, t.type.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.get(), 3, t.qos.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.get(), 4, t.idl.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(s.get()) != SQLITE_DONE) throw Error("recording " + file_ + ": " + sqlite3_errmsg(db_.get()));
  return sqlite3_last_insert_rowid(db_.get());
}

void RecordingWriter::setQos(std::int64_t id, const std::string& qos) {
  Statement s(db_.get(), "UPDATE topics SET offered_qos_profiles = ? WHERE id = ?", file_);
  sqlite3_bind_text(s.get(), 1, qos.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(s.get(), 2, id);
  if (sqlite3_step(s.get()) != SQLITE_DONE) throw Error("recording " + file_ + ": " + sqlite3_errmsg(db_.get()));
}

void RecordingWriter::setMetadata(const std::string& key, const std::string& value) {
  Statement s(db_.get(), "INSERT OR REPLACE INTO metadata(key, value) VALUES(?, ?)", file_);
  sqlite3_bind_text(s.get(), 1, key.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.get(), 2, value.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(s.get()) != SQLITE_DONE) throw Error("recording " + file_ + ": " + sqlite3_errmsg(db_.get()));
}

void RecordingWriter::append(const std::vector<MessageRow>& rows) {
  if (rows.empty()) return;
  exec("BEGIN");
  for (const auto& r : rows) {
    sqlite3_reset(insert_);
    sqlite3_bind_int64(insert_, 1, r.topic_id);
    sqlite3_bind_int64(insert_, 2, r.timestamp_ns);
    sqlite3_bind_int64(insert_, 3, r.source_ns);
    sqlite3_bind_text(insert_, 4, r.writer.c_str(), -1, SQLITE_STATIC);
    sqlite3_bind_int64(insert_, 5, static_cast<sqlite3_int64>(r.seq));
    sqlite3_bind_blob(insert_, 6, r.data.data(), static_cast<int>(r.data.size()), SQLITE_STATIC);
    if (sqlite3_step(insert_) != SQLITE_DONE) {
      const std::string why = sqlite3_errmsg(db_.get());
      sqlite3_exec(db_.get(), "ROLLBACK", nullptr, nullptr, nullptr);
      throw Error("recording " + file_ + ": " + why);
    }
  }
  exec("COMMIT");
}

RecordingReader::RecordingReader(const std::string& file) : file_(file) {
  if (!std::filesystem::is_regular_file(file)) throw UsageError("recording " + file + " not found");
  db_ = openDb(file, SQLITE_OPEN_READONLY, "cannot open recording ");
  sqlite3_busy_timeout(db_.get(), 2000);  // a recorder may be committing right now
  if (metadata("format") != std::optional<std::string>(kFormat))
    throw UsageError("recording " + file + ": not an escort recording (no metadata format " + kFormat + ")");
}

RecordingReader::~RecordingReader() = default;

std::optional<std::string> RecordingReader::metadata(const std::string& key) const {
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db_.get(), "SELECT value FROM metadata WHERE key = ?", -1, &raw, nullptr) != SQLITE_OK) {
    sqlite3_finalize(raw);
    return std::nullopt;  // no metadata table: not ours (the constructor says so)
  }
  std::optional<std::string> v;
  sqlite3_bind_text(raw, 1, key.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(raw) == SQLITE_ROW) v = text(raw, 0);
  sqlite3_finalize(raw);
  return v;
}

std::vector<TopicRow> RecordingReader::topics() const {
  Statement s(db_.get(), "SELECT id, name, type, offered_qos_profiles, type_description FROM topics ORDER BY id", file_);
  std::vector<TopicRow> out;
  while (sqlite3_step(s.get()) == SQLITE_ROW)
    out.push_back(
        {sqlite3_column_int64(s.get(), 0), text(s.get(), 1), text(s.get(), 2), text(s.get(), 3), text(s.get(), 4)});
  return out;
}

std::size_t RecordingReader::forEach(std::optional<std::int64_t> topic_id,
                                     const std::function<bool(const MessageRow&)>& use) const {
  Statement s(db_.get(),
              topic_id ? "SELECT topic_id, timestamp, source_timestamp, writer, seq, data FROM messages "
                         "WHERE topic_id = ? ORDER BY timestamp, id"
                       : "SELECT topic_id, timestamp, source_timestamp, writer, seq, data FROM messages "
                         "ORDER BY timestamp, id",
              file_);
  if (topic_id) sqlite3_bind_int64(s.get(), 1, *topic_id);
  std::size_t n = 0;
  MessageRow r;
  int rc;
  while ((rc = sqlite3_step(s.get())) == SQLITE_ROW) {
    r.topic_id = sqlite3_column_int64(s.get(), 0);
    r.timestamp_ns = sqlite3_column_int64(s.get(), 1);
    r.source_ns = sqlite3_column_int64(s.get(), 2);
    r.writer = text(s.get(), 3);
    r.seq = static_cast<std::uint64_t>(sqlite3_column_int64(s.get(), 4));
    const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(s.get(), 5));
    r.data.assign(blob, blob + sqlite3_column_bytes(s.get(), 5));
    ++n;
    if (!use(r)) return n;
  }
  if (rc != SQLITE_DONE) throw Error("recording " + file_ + ": " + sqlite3_errmsg(db_.get()));
  return n;
}

}  // namespace escort::tools::rec
