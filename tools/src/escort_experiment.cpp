// escort-experiment: the paper's studies (section V): every cell of a spec's sweep and team
// sizes, repeated, on worker processes; missions.csv, summary.csv and the figures.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>

#include "escort/app/cli.hpp"
#include "escort/core/error.hpp"
#include "escort_experiment_csv.hpp"
#include "escort_experiment_plot.hpp"
#include "escort_experiment_runner.hpp"
#include "escort_experiment_spec.hpp"
#include "escort_experiment_summary.hpp"

namespace ee = escort::experiment;
namespace fs = std::filesystem;

namespace {

struct RunOptions {
  std::string spec, out, shard;
  std::optional<int> repeats;
  int jobs = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  std::vector<std::string> sets;
  bool quiet = false, dry_run = false, fresh_maps = false;
};

std::string defaultOut(const RunOptions& o, std::pair<int, int> shard) {
  const auto stem = fs::path(o.spec).stem().string();
  if (shard.second == 1) return stem;
  return stem + "/shard-" + std::to_string(shard.first) + "-of-" + std::to_string(shard.second);
}

// The leading missions.csv fields of each cell: its swept values, linked values and team size.
std::vector<std::vector<std::string>> cellFields(const ee::ExperimentSpec& spec, const std::vector<ee::Cell>& cells) {
  std::vector<std::vector<std::string>> out;
  for (const auto& c : cells) {
    auto f = c.values;
    const auto config = ee::missionConfig(spec, c, 0);
    for (const auto& l : spec.links) f.push_back(ee::valueText(config.value(l.key)));
    f.push_back(std::to_string(c.scouts));
    out.push_back(std::move(f));
  }
  return out;
}

// This part's missions not yet in @p done_rows.
std::vector<std::size_t> missionsToRun(const ee::ExperimentSpec& spec, const std::vector<ee::Cell>& cells,
                                       std::pair<int, int> shard,
                                       const std::vector<std::vector<std::string>>& done_rows,
                                       std::size_t& already_done) {
  const auto fields = cellFields(spec, cells);
  const auto cc = fields.front().size();
  std::set<std::string> done;
  for (const auto& row : done_rows) done.insert(ee::missionKey(row, cc));
  std::vector<std::size_t> todo;
  already_done = 0;
  const std::size_t total = cells.size() * static_cast<std::size_t>(spec.repeats);
  for (std::size_t i = static_cast<std::size_t>(shard.first - 1); i < total;
       i += static_cast<std::size_t>(shard.second)) {
    const auto id = ee::missionAt(i, cells.size());
    auto key = fields[id.cell];
    key.push_back(std::to_string(id.repeat));
    if (done.count(ee::missionKey(key, cc)))
      ++already_done;
    else
      todo.push_back(i);
  }
  return todo;
}

void checkSameStudy(const ee::ExperimentSpec& spec, const std::string& dir) {
  const auto stored = dir + "/spec.yaml";
  if (!fs::exists(stored)) return;
  if (ee::identity(ee::parseSpec(stored)) != ee::identity(spec))
    throw escort::UsageError(
        dir + " holds another study (" + stored +
        ": other study name, fixed parameters, links, swept keys or seed_base): use another --out");
}

std::string writeSummary(const std::vector<std::string>& dirs, const std::string& out_dir) {
  std::vector<ee::Table> tables;
  for (const auto& d : dirs) tables.push_back(ee::readTable(d + "/missions.csv"));
  const auto merged = ee::mergeMissions(tables);
  fs::create_directories(out_dir);
  const auto path = out_dir + "/summary.csv";
  ee::writeFileAtomically(path, ee::summaryCsv(merged));
  if (merged.duplicates)
    std::fprintf(stderr, "escort-experiment: %zu duplicate (cell, repeat) rows left out\n", merged.duplicates);
  if (dirs.size() > 1 || fs::weakly_canonical(dirs.front()) != fs::weakly_canonical(out_dir)) {
    ee::writeFileAtomically(out_dir + "/missions.csv", ee::missionsCsv(merged));
    if (fs::exists(dirs.front() + "/spec.yaml"))
      fs::copy_file(dirs.front() + "/spec.yaml", out_dir + "/spec.yaml", fs::copy_options::overwrite_existing);
  }
  std::printf("summary: %s (%zu missions)\n", path.c_str(), merged.table.rows.size());
  return path;
}

void printStats(const ee::RunStats& s, int jobs) {
  const double rate = s.elapsed_s > 0 ? static_cast<double>(s.finished) / s.elapsed_s : 0;
  std::printf("escort-experiment: %zu missions in %.1f s (%.2f missions/s, %d workers)%s%s\n", s.finished, s.elapsed_s,
              rate, jobs, s.failed ? ", some failed" : "", s.interrupted ? ", interrupted" : "");
  if (s.finished == 0) return;
  const double m = s.missions_s;
  std::printf(
      "  missions %.2f s; the runner's own time: workers outside missions %.3f s, parent CPU %.3f s (%.2f %% of the "
      "missions' time); workers' CPU %.2f s (%.2f missions per CPU second)\n",
      m, s.worker_other_s, s.parent_cpu_s, m > 0 ? 100 * (s.worker_other_s + s.parent_cpu_s) / m : 0, s.workers_cpu_s,
      s.workers_cpu_s > 0 ? static_cast<double>(s.finished) / s.workers_cpu_s : 0);
  const auto& t = s.ticks;
  auto pct = [&](double x) { return m > 0 ? 100 * x / m : 0; };
  std::printf(
      "  per part of a tick: scouts %.1f %%, sensing %.1f %%, fusion %.1f %%, danger %.1f %%, planning %.1f %%, "
      "world %.1f %%, the rest (map generation, set-up) %.1f %%\n",
      pct(t.scouts_s), pct(t.sensing_s), pct(t.fusion_s), pct(t.danger_s), pct(t.planning_s), pct(t.world_s),
      pct(m - t.scouts_s - t.sensing_s - t.fusion_s - t.danger_s - t.planning_s - t.world_s));
}

int runStudy(const RunOptions& o) {
  auto spec = ee::parseSpec(o.spec);
  if (o.repeats) spec.repeats = *o.repeats;
  ee::overrideFixed(spec, o.sets);  // revalidates, the repeats' seeds included
  const auto shard = o.shard.empty() ? std::pair{1, 1} : ee::parseShard(o.shard);
  const auto dir = o.out.empty() ? defaultOut(o, shard) : o.out;
  const auto cells = ee::cells(spec);
  const auto columns = ee::missionColumns(spec);
  checkSameStudy(spec, dir);
  const auto csv = dir + "/missions.csv";
  std::size_t already = 0;
  if (o.dry_run) {
    const auto previous = fs::exists(csv) ? ee::readTable(csv).rows : std::vector<std::vector<std::string>>{};
    const auto todo = missionsToRun(spec, cells, shard, previous, already);
    std::printf("%s: %zu cells x %d repeats; part %d/%d: %zu missions, %zu done, %zu to run into %s\n", o.spec.c_str(),
                cells.size(), spec.repeats, shard.first, shard.second, todo.size() + already, already, todo.size(),
                dir.c_str());
    return escort::app::kExitOk;
  }
  fs::create_directories(dir);
  ee::writeFileAtomically(dir + "/spec.yaml", ee::specYaml(spec));
  ee::MissionsFile file(csv, columns);
  if (file.hadTornLine()) std::fprintf(stderr, "escort-experiment: %s: cut off a torn last line\n", csv.c_str());
  const auto todo = missionsToRun(spec, cells, shard, file.previousRows(), already);
  if (!o.quiet)
    std::fprintf(stderr, "escort-experiment: %s, part %d/%d: %zu missions done, %zu to run, %d workers -> %s\n",
                 spec.study.c_str(), shard.first, shard.second, already, todo.size(), o.jobs, dir.c_str());
  const auto stats = ee::runMissions(spec, cells, todo, ee::RunSettings{o.jobs, o.quiet, already, !o.fresh_maps}, file);
  if (!o.quiet) printStats(stats, o.jobs);
  writeSummary({dir}, dir);
  if (stats.interrupted) std::fprintf(stderr, "escort-experiment: interrupted: run again with --out %s\n", dir.c_str());
  return stats.interrupted || stats.failed ? escort::app::kExitFailure : escort::app::kExitOk;
}

void addRun(CLI::App& app, RunOptions& o) {
  auto* run = app.add_subcommand("run", "run a study's missions (resumable: run again with the same --out)");
  run->add_option("spec", o.spec, "experiment spec (config/experiments/*.yaml)")->required()->check(CLI::ExistingFile);
  run->add_option("--repeats", o.repeats, "repeats a cell instead of the spec's (seeds seed_base .. + N-1)")
      ->check(CLI::Range(1, 1000000));
  run->add_option("-j,--jobs", o.jobs, "worker processes (default: the number of cores)")->check(CLI::Range(1, 1024));
  run->add_option("--out", o.out, "output directory (default: the spec's name, /shard-K-of-N for a shard)");
  run->add_option("--shard", o.shard, "run the K-th of N disjoint parts (K/N, 1 <= K <= N; merge with summarize)");
  run->add_option("--set", o.sets, "override a fixed parameter, key=value (repeatable; part of the study's identity)")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run->add_flag("--dry-run", o.dry_run, "validate, count the cells and missions to run, write nothing");
  run->add_flag("-q,--quiet", o.quiet, "no progress and no statistics");
  run->add_flag("--fresh-maps", o.fresh_maps,
                "generate every mission's map anew (default: a worker reuses the map of the repeat it is on; the "
                "rows are the same)");
  run->footer(
      "A spec (config/experiments/*.yaml): study NAME, repeats N, seed_base S (repeat r runs seed S + r),\n"
      "fixed {key: value}, sweep {key: [values]}, team_sizes [scouts...], linked {key: \"3 * other.key\"};\n"
      "keys are those of config/default.yaml. A mission is (cell, repeat); the cells: sweep values x team sizes.\n"
      "Writes DIR/spec.yaml, DIR/missions.csv (a row per mission as it finishes) and DIR/summary.csv.\n"
      "Exit 0 when every mission of the part ran (whatever their outcomes), 1 when interrupted or a mission\n"
      "failed to run, 2 for a bad spec (nothing written).");
}

}  // namespace

int main(int argc, char** argv) {
  return escort::app::runMain("escort-experiment", [&]() -> int {
    CLI::App app{
        "escort-experiment: the paper's studies (section V): a spec's cells (swept values x team sizes) x repeats,\n"
        "on worker processes, into missions.csv and summary.csv; plot draws the paper's figures."};
    app.require_subcommand(1);
    RunOptions run;
    addRun(app, run);
    std::vector<std::string> dirs;
    std::string out;
    auto* summarize = app.add_subcommand("summarize", "merge the missions.csv of DIR... (shards) into one summary.csv");
    summarize->add_option("dirs", dirs, "output directories of run")->required()->check(CLI::ExistingDirectory);
    summarize->add_option("--out", out,
                          "write OUT/summary.csv, OUT/missions.csv (merged) and OUT/spec.yaml (default, one DIR: DIR)");
    summarize->footer("With one DIR and no --out: recomputes DIR/summary.csv. Shards must hold the same study.");
    std::string plot_dir, plot_out;
    auto* plot = app.add_subcommand("plot", "draw the paper's figures of the study in DIR (gnuplot, PNG)");
    plot->add_option("dir", plot_dir, "output directory of run or summarize")
        ->required()
        ->check(CLI::ExistingDirectory);
    plot->add_option("--out", plot_out, "where the PNGs and gnuplot scripts go (default DIR/plots)");
    plot->footer(
        "intruder_avoidance: Fig. 13-15; sensor_range: Fig. 16-18; street_preference: Fig. 19-22;\n"
        "another study: the same plots, unnumbered, against its first swept key.");
    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;

    if (*app.get_subcommand("run")) return runStudy(run);
    if (*summarize) {
      if (dirs.size() > 1 && out.empty()) throw escort::UsageError("summarize: give --out with several directories");
      if (dirs.size() > 1) {
        const auto first = ee::identity(ee::parseSpec(dirs.front() + "/spec.yaml"));
        for (const auto& d : dirs)
          if (ee::identity(ee::parseSpec(d + "/spec.yaml")) != first)
            throw escort::UsageError(d + " holds another study than " + dirs.front());
      }
      writeSummary(dirs, out.empty() ? dirs.front() : out);
      return escort::app::kExitOk;
    }
    for (const auto& png : ee::plotStudy(plot_dir, plot_out.empty() ? plot_dir + "/plots" : plot_out))
      std::printf("%s\n", png.c_str());
    return escort::app::kExitOk;
  });
}
