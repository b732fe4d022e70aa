#pragma once
/// @file escort_experiment_csv.hpp
/// @brief missions.csv: its columns (config keys and the report's field names), one row per
/// finished mission, and the append-only file that a resumed run reads back.
///
/// Columns: the swept keys, the linked keys, mission.scouts (together: the cell), repeat, seed,
/// every field of the mission report (escort::app::reportJson; "formation.*" flattened, the
/// per-scout maps as "id:value;id:value"), then the timings wall_s and time.* (seconds), which are
/// the only columns that differ between two runs of the same spec.
#include <cstddef>
#include <string>
#include <vector>

#include "escort/core/mission.hpp"
#include "escort_experiment_spec.hpp"

namespace escort::experiment {

/// @brief The columns of a study's missions.csv.
struct Columns {
  std::vector<std::string> names;
  std::size_t cell_columns = 0;  ///< the leading columns that name the cell
  std::string header() const;
};

/// @brief The columns of @p spec's missions.csv.
Columns missionColumns(const ExperimentSpec& spec);

/// @brief The report's fields as columns (seed, scouts and config aside), in report order.
std::vector<std::string> reportColumns();
/// @brief The report columns that hold one number a mission (the summary's metrics).
std::vector<std::string> numericReportColumns();
/// @brief The columns that hold timings, not results (they differ from run to run).
bool isTimingColumn(const std::string& name);

/// @brief The row of a finished @p mission of @p cell at @p repeat, without the newline.
std::string missionRow(const ExperimentSpec& spec, const Cell& cell, int repeat, const MissionRunner& mission,
                       double wall_s);

/// @brief Splits one CSV line (RFC 4180 quotes).
std::vector<std::string> splitCsv(const std::string& line);
/// @brief Joins fields into one CSV line, quoting where needed.
std::string joinCsv(const std::vector<std::string>& fields);

/// @brief A CSV file read back: the header and the complete rows (a torn last line is left out).
struct Table {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// @brief The index of column @p name. @throws UsageError naming the file.
  std::size_t column(const std::string& name) const;
};

/// @brief Reads @p path. @throws UsageError when missing or without a header.
Table readTable(const std::string& path);

/// @brief The (cell, repeat) of a row: the cell columns and the repeat, as one text.
std::string missionKey(const std::vector<std::string>& row, std::size_t cell_columns);

/// @brief missions.csv opened for appending: created with its header, or read back for a resume
/// (a torn last line is cut off, to be rewritten by the mission that finishes it).
class MissionsFile {
 public:
  /// @throws UsageError when the file has other columns or cannot be written.
  MissionsFile(const std::string& path, const Columns& columns);
  ~MissionsFile();
  MissionsFile(const MissionsFile&) = delete;
  MissionsFile& operator=(const MissionsFile&) = delete;

  /// @brief The rows finished before this run.
  const std::vector<std::vector<std::string>>& previousRows() const { return previous_; }
  /// @brief True when a torn last line was cut off.
  bool hadTornLine() const { return torn_; }
  /// @brief Appends @p line and its newline in one write() (a kill never leaves half a row).
  void append(const std::string& line);

 private:
  std::string path_;
  int fd_ = -1;
  std::vector<std::vector<std::string>> previous_;
  bool torn_ = false;
};

/// @brief Writes @p text to @p path through a temporary file and a rename (never half a file).
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace escort::experiment
