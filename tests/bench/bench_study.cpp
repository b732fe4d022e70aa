// escort-bench-study: the first R repeats of a study (default: intruder avoidance, every cell) on J
// worker processes, through the same runner as escort-experiment, with map reuse (A) and without it
// (B, the baseline) in turn, pair by pair. Target: the whole study (4500 missions) <= 6 minutes
// with --jobs 2 on this machine; the runner's own time < 2 %. The last line is one JSON object.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "escort/core/data_dir.hpp"
#include "escort_experiment_csv.hpp"
#include "escort_experiment_runner.hpp"
#include "escort_experiment_spec.hpp"

namespace ee = escort::experiment;
namespace fs = std::filesystem;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

int usage(const char* what) {
  std::cerr << "escort-bench-study: " << what << " (see --help)\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string spec_path = escort::dataDir() + "/experiments/intruder_avoidance.yaml";
  int repeats = 2, jobs = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN))), pairs = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto number = [&](int lo, int hi) {
      if (i + 1 >= argc) return -1;
      try {
        const int v = std::stoi(argv[++i]);
        return v >= lo && v <= hi ? v : -1;
      } catch (const std::exception&) {
        return -1;
      }
    };
    if (a == "--spec" && i + 1 < argc) {
      spec_path = argv[++i];
    } else if (a == "--repeats") {
      if ((repeats = number(1, 100)) < 0) return usage("--repeats takes 1..100");
    } else if (a == "--jobs") {
      if ((jobs = number(1, 64)) < 0) return usage("--jobs takes 1..64");
    } else if (a == "--pairs") {
      if ((pairs = number(1, 20)) < 0) return usage("--pairs takes 1..20");
    } else if (a == "--help" || a == "-h") {
      std::cout << "escort-bench-study [--spec FILE] [--repeats R] [--jobs J] [--pairs P]: the first R repeats\n"
                   "(default 2) of every cell of a study (default: intruder_avoidance.yaml) on J workers (default:\n"
                   "the cores), P times (default 3) with map reuse and P times without, in turn; prints each run,\n"
                   "then JSON: missions/s, the whole study's extrapolated minutes, the reuse ratio, the runner's\n"
                   "own share and the per-part breakdown.\n";
      return 0;
    } else {
      return usage(("unknown argument " + a).c_str());
    }
  }
  ee::ExperimentSpec spec;
  try {
    spec = ee::parseSpec(spec_path);
  } catch (const std::exception& e) {
    std::cerr << "escort-bench-study: " << e.what() << "\n";
    return 2;
  }
  const int study_repeats = spec.repeats;
  spec.repeats = std::min(repeats, study_repeats);
  const auto cells = ee::cells(spec);
  const std::size_t study_missions = cells.size() * static_cast<std::size_t>(study_repeats);
  std::vector<std::size_t> todo(cells.size() * static_cast<std::size_t>(spec.repeats));
  for (std::size_t i = 0; i < todo.size(); ++i) todo[i] = i;

  char tmpl[] = "/tmp/escort-bench-study-XXXXXX";
  if (!mkdtemp(tmpl)) return usage("cannot create a temporary directory");
  const std::string dir = tmpl;
  auto once = [&](bool reuse) {
    const std::string csv = dir + (reuse ? "/reuse.csv" : "/fresh.csv");
    fs::remove(csv);
    ee::MissionsFile file(csv, ee::missionColumns(spec));
    const auto s = ee::runMissions(spec, cells, todo, ee::RunSettings{jobs, true, 0, reuse}, file);
    std::fprintf(stderr, "  %-10s %zu missions in %.2f s (%.2f/s)%s\n", reuse ? "reuse" : "no reuse", s.finished,
                 s.elapsed_s, s.elapsed_s > 0 ? static_cast<double>(s.finished) / s.elapsed_s : 0,
                 s.failed || s.interrupted ? ", FAILED" : "");
    return s;
  };
  std::vector<double> rate_a, rate_b, ratio, overhead;
  ee::RunStats last;
  bool ok = true;
  for (int p = 0; p < pairs; ++p) {
    // Alternate which goes first so that a drift of the machine's speed favours neither.
    const bool a_first = p % 2 == 0;
    const auto first = once(a_first), second = once(!a_first);
    const auto& a = a_first ? first : second;
    const auto& b = a_first ? second : first;
    ok = ok && !a.failed && !b.failed && !a.interrupted && !b.interrupted;
    rate_a.push_back(static_cast<double>(a.finished) / a.elapsed_s);
    rate_b.push_back(static_cast<double>(b.finished) / b.elapsed_s);
    ratio.push_back(a.elapsed_s / b.elapsed_s);
    overhead.push_back(a.missions_s > 0 ? 100 * (a.worker_other_s + a.parent_cpu_s) / a.missions_s : 0);
    last = a;
  }
  fs::remove_all(dir);
  const double rate = median(rate_a), m = last.missions_s;
  auto pct = [&](double x) { return m > 0 ? 100 * x / m : 0; };
  const auto& t = last.ticks;
  nlohmann::ordered_json j;
  j["study"] = spec.study;
  j["missions_a_run"] = todo.size();
  j["jobs"] = jobs;
  j["missions_per_s"] = rate;
  j["no_reuse_missions_per_s"] = median(rate_b);
  j["study_missions"] = study_missions;
  j["study_min"] = rate > 0 ? static_cast<double>(study_missions) / rate / 60 : 0;
  j["reuse_over_no_reuse_ratio"] = median(ratio);
  j["runner_own_pct"] = median(overhead);
  j["mission_time_pct"] = {{"scouts", pct(t.scouts_s)},   {"convoy_sensing", pct(t.sensing_s)},
                           {"fusion", pct(t.fusion_s)},   {"danger", pct(t.danger_s)},
                           {"planning", pct(t.planning_s)}, {"world", pct(t.world_s)},
                           {"set_up_and_rest", pct(m - t.scouts_s - t.sensing_s - t.fusion_s - t.danger_s -
                                                   t.planning_s - t.world_s)}};
  std::cout << j.dump() << std::endl;
  return ok ? 0 : 1;
}
