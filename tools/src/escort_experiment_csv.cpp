#include "escort_experiment_csv.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "escort/app/report.hpp"
#include "escort/core/error.hpp"

namespace escort::experiment {
namespace {

using Json = nlohmann::ordered_json;

const std::vector<std::string> kTimingColumns = {"wall_s",        "time.scouts_s",   "time.sensing_s", "time.fusion_s",
                                                 "time.danger_s", "time.planning_s", "time.world_s"};

bool isIdMap(const Json& j) {
  for (const auto& [k, v] : j.items())
    if (k.empty() || k.find_first_not_of("0123456789") != std::string::npos || !v.is_number()) return false;
  return true;
}

std::string scalarText(const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// The report as (column, text) pairs: formation.* flattened, per-scout maps as "1:3;2:0".
std::vector<std::pair<std::string, std::string>> flatReport(const Json& report) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [key, v] : report.items()) {
    if (key == "seed" || key == "scouts" || key == "config") continue;
    if (v.is_object() && isIdMap(v)) {
      std::string text;
      for (const auto& [id, n] : v.items()) text += (text.empty() ? "" : ";") + id + ":" + n.dump();
      out.emplace_back(key, text);
    } else if (v.is_object()) {
      for (const auto& [sub, n] : v.items()) out.emplace_back(key + "." + sub, scalarText(n));
    } else {
      out.emplace_back(key, scalarText(v));
    }
  }
  return out;
}

Json defaultReport() { return Json::parse(app::reportJson(MissionMetrics{}, Config{}, 0, 0)); }

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", s);
  return buf;
}

std::string readWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> completeLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1)
    lines.push_back(text.substr(start, nl - start));
  return lines;  // whatever follows the last newline is a torn line
}

}  // namespace

std::string Columns::header() const { return joinCsv(names); }

std::vector<std::string> reportColumns() {
  std::vector<std::string> names;
  for (const auto& [k, v] : flatReport(defaultReport())) names.push_back(k);
  return names;
}

std::vector<std::string> numericReportColumns() {
  std::vector<std::string> names;
  const auto report = defaultReport();
  for (const auto& [key, v] : report.items()) {
    if (key == "seed" || key == "scouts" || key == "config") continue;
    if (v.is_number()) names.push_back(key);
    if (v.is_object() && !isIdMap(v))
      for (const auto& [sub, n] : v.items())
        if (n.is_number()) names.push_back(key + "." + sub);
  }
  return names;
}

bool isTimingColumn(const std::string& name) {
  for (const auto& t : kTimingColumns)
    if (t == name) return true;
  return false;
}

Columns missionColumns(const ExperimentSpec& spec) {
  Columns c;
  for (const auto& s : spec.sweeps) c.names.push_back(s.key);
  for (const auto& l : spec.links) c.names.push_back(l.key);
  c.names.push_back("mission.scouts");
  c.cell_columns = c.names.size();
  c.names.push_back("repeat");
  c.names.push_back("seed");
  for (const auto& r : reportColumns()) c.names.push_back(r);
  for (const auto& t : kTimingColumns) c.names.push_back(t);
  return c;
}

std::string missionRow(const ExperimentSpec& spec, const Cell& cell, int repeat, const MissionRunner& mission,
                       double wall_s) {
  std::vector<std::string> f = cell.values;
  for (const auto& l : spec.links) f.push_back(valueText(mission.config().value(l.key)));
  f.push_back(std::to_string(cell.scouts));
  f.push_back(std::to_string(repeat));
  f.push_back(std::to_string(mission.params().seed));
  std::map<std::string, std::string> report;
  for (auto& [k, v] : flatReport(Json::parse(app::reportJson(mission)))) report[k] = std::move(v);
  static const auto columns = reportColumns();
  for (const auto& name : columns) f.push_back(report[name]);
  const auto& b = mission.breakdown();
  for (double s : {wall_s, b.scouts_s, b.sensing_s, b.fusion_s, b.danger_s, b.planning_s, b.world_s})
    f.push_back(seconds(s));
  return joinCsv(f);
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted && ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += ch;
    }
  }
  return out;
}

std::string joinCsv(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) line += ',';
    std::string f = fields[i];
    for (auto& ch : f)
      if (ch == '\n' || ch == '\r') ch = ' ';  // a row is one line, whatever a field holds
    if (f.find_first_of(",\"") == std::string::npos) {
      line += f;
      continue;
    }
    line += '"';
    for (char ch : f) line += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    line += '"';
  }
  return line;
}

std::size_t Table::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  throw UsageError(path + ": no column " + name);
}

Table readTable(const std::string& path) {
  std::ifstream probe(path);
  if (!probe) throw UsageError(path + ": cannot open");
  const auto lines = completeLines(readWhole(path));
  if (lines.empty()) throw UsageError(path + ": no header line");
  Table t{path, splitCsv(lines.front()), {}};
  for (std::size_t i = 1; i < lines.size(); ++i) {
    auto row = splitCsv(lines[i]);
    if (row.size() != t.header.size())
      throw UsageError(path + ":" + std::to_string(i + 1) + ": " + std::to_string(row.size()) + " fields, expected " +
                       std::to_string(t.header.size()));
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string missionKey(const std::vector<std::string>& row, std::size_t cell_columns) {
  std::string key;
  for (std::size_t i = 0; i <= cell_columns && i < row.size(); ++i) key += row[i] + '\x1f';  // cell, then repeat
  return key;
}

MissionsFile::MissionsFile(const std::string& path, const Columns& columns) : path_(path) {
  const auto header = columns.header();
  const auto text = readWhole(path);
  const auto keep = text.empty() ? 0 : text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  torn_ = keep != text.size();
  if (torn_ && truncate(path.c_str(), static_cast<off_t>(keep)) != 0)
    throw UsageError(path + ": cannot cut off the torn last line: " + std::strerror(errno));
  const auto lines = completeLines(text.substr(0, keep));
  if (!lines.empty() && lines.front() != header)
    throw UsageError(path + " has other columns than this study (another spec or version): use another --out");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    auto row = splitCsv(lines[i]);
    if (row.size() != columns.names.size()) throw UsageError(path + ":" + std::to_string(i + 1) + ": malformed row");
    previous_.push_back(std::move(row));
  }
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw UsageError(path + ": cannot write: " + std::strerror(errno));
  if (lines.empty()) append(header);
}

MissionsFile::~MissionsFile() {
  if (fd_ >= 0) ::close(fd_);
}

void MissionsFile::append(const std::string& line) {
  const std::string data = line + "\n";
  std::size_t done = 0;
  while (done < data.size()) {
    const auto n = ::write(fd_, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const auto tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error(tmp + ": cannot write");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
}

}  // namespace escort::experiment
