#include "escort_experiment_summary.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

#include "escort/core/error.hpp"

namespace escort::experiment {
namespace {

std::optional<double> number(const std::string& text) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// Numbers in numeric order, anything else after them in text order.
bool fieldLess(const std::string& a, const std::string& b) {
  const auto x = number(a), y = number(b);
  if (x && y) return *x < *y;
  if (x || y) return x.has_value();
  return a < b;
}

bool prefixLess(const std::vector<std::string>& a, const std::vector<std::string>& b, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    if (fieldLess(a[i], b[i])) return true;
    if (fieldLess(b[i], a[i])) return false;
  }
  return false;
}

std::string g10(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

struct Metric {
  std::string name;
  std::vector<double> values;
};

// Every metric of one cell's rows (sorted by repeat, so that sums never depend on finish order).
std::vector<Metric> cellMetrics(const Table& t, std::size_t begin, std::size_t end) {
  std::vector<Metric> out;
  for (const auto& name : numericReportColumns()) {
    const auto col = t.column(name);
    Metric m{name, {}};
    for (auto r = begin; r < end; ++r)
      if (auto v = number(t.rows[r][col])) m.values.push_back(*v);
    out.push_back(std::move(m));
  }
  const auto outcome = t.column("outcome"), scouts = t.column("mission.scouts");
  Metric reached{"goal_reached", {}}, contacts{"scout_contacts_per_scout_avg", {}},
      exposure{"scout_exposure_per_scout_avg", {}};
  for (auto r = begin; r < end; ++r) {
    const auto& row = t.rows[r];
    reached.values.push_back(row[outcome] == "goal_reached" ? 1.0 : 0.0);
    const auto n = number(row[scouts]);
    if (!n || *n <= 0) continue;
    if (auto c = number(row[t.column("scout_contacts")])) contacts.values.push_back(*c / *n);
    if (auto e = number(row[t.column("scout_exposure")])) exposure.values.push_back(*e / *n);
  }
  out.push_back(std::move(reached));
  out.push_back(std::move(contacts));
  out.push_back(std::move(exposure));
  return out;
}

std::string statsFields(const std::vector<double>& v) {
  const auto n = v.size();
  if (n == 0) return "0,,";
  double sum = 0;
  for (double x : v) sum += x;
  const double mean = sum / static_cast<double>(n);
  if (n < 2) return "1," + g10(mean) + ",";
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double se = std::sqrt(ss / static_cast<double>(n - 1) / static_cast<double>(n));
  return std::to_string(n) + "," + g10(mean) + "," + g10(se);
}

}  // namespace

MergedMissions mergeMissions(const std::vector<Table>& tables) {
  if (tables.empty()) throw UsageError("no missions.csv to merge");
  MergedMissions out;
  out.table.path = tables.front().path;
  out.table.header = tables.front().header;
  const auto repeat = out.table.column("repeat");
  out.cell_columns = repeat;
  std::set<std::string> seen;
  for (const auto& t : tables) {
    if (t.header != out.table.header)
      throw UsageError(t.path + " has other columns than " + tables.front().path + ": not the same study");
    for (const auto& row : t.rows) {
      if (seen.insert(missionKey(row, repeat)).second)
        out.table.rows.push_back(row);
      else
        ++out.duplicates;
    }
  }
  std::stable_sort(out.table.rows.begin(), out.table.rows.end(),
                   [&](const auto& a, const auto& b) { return prefixLess(a, b, repeat + 1); });
  return out;
}

std::string summaryCsv(const MergedMissions& missions) {
  const auto& t = missions.table;
  const auto cc = missions.cell_columns;
  std::vector<std::string> header(t.header.begin(), t.header.begin() + static_cast<long>(cc));
  for (const char* h : {"metric", "n", "mean", "se"}) header.emplace_back(h);
  std::string text = joinCsv(header) + "\n";
  for (std::size_t begin = 0; begin < t.rows.size();) {
    auto end = begin + 1;
    while (end < t.rows.size() && !prefixLess(t.rows[begin], t.rows[end], cc)) ++end;
    const std::vector<std::string> cell(t.rows[begin].begin(), t.rows[begin].begin() + static_cast<long>(cc));
    const auto prefix = joinCsv(cell);
    for (const auto& m : cellMetrics(t, begin, end)) text += prefix + "," + m.name + "," + statsFields(m.values) + "\n";
    begin = end;
  }
  return text;
}

std::string missionsCsv(const MergedMissions& missions) {
  std::string text = joinCsv(missions.table.header) + "\n";
  for (const auto& row : missions.table.rows) text += joinCsv(row) + "\n";
  return text;
}

}  // namespace escort::experiment
