#include "escort_experiment_plot.hpp"

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "escort/core/error.hpp"
#include "escort_experiment_csv.hpp"

extern char** environ;

namespace escort::experiment {
namespace {

struct Panel {
  std::string metric;  ///< a summary.csv metric
  std::string ylabel;
};

struct Figure {
  int number = 0;  ///< the paper's figure number, 0 for a study of one's own
  std::string name;
  std::string what;
  std::vector<Panel> panels;
};

struct Study {
  std::string x_key;
  std::string x_label;
  std::vector<Figure> figures;
};

const Panel kPath{"convoy_path_length", "convoy path length (cells)"};
const Panel kConvoy{"convoy_contacts", "intruder contacts with the convoy"};
const Panel kPerScout{"scout_contacts_per_scout_avg", "intruder contacts per scout"};
const Panel kAllScouts{"scout_contacts", "intruder contacts, all scouts"};
const Panel kDeviations{"street_deviations", "street deviations"};

std::vector<Figure> figures(int first, bool deviations) {
  std::vector<Figure> f = {{first, "path_length", "path length", {kPath}},
                           {first + 1, "convoy_contacts", "intruder contacts with the convoy", {kConvoy}},
                           {first + 2, "scout_contacts", "intruder contacts with scouts", {kPerScout, kAllScouts}}};
  if (deviations) f.push_back({first + 3, "street_deviations", "street deviations", {kDeviations}});
  return f;
}

Study studyOf(const std::string& name, const std::string& first_column) {
  if (name == "intruder_avoidance")
    return {"weights.distance_transform", "distance transform weight", figures(13, false)};
  if (name == "sensor_range") return {"scout.r_scout", "scout sensor range r_scout (cells)", figures(16, false)};
  if (name == "street_preference") return {"weights.traversability", "traversability weight", figures(19, true)};
  auto own = figures(0, true);
  return {first_column, first_column, own};
}

std::string studyName(const std::string& dir) {
  try {
    const auto root = YAML::LoadFile(dir + "/spec.yaml");
    if (root["study"]) return root["study"].as<std::string>();
  } catch (const YAML::Exception&) {
  }
  return "";
}

struct Point {
  std::string x, mean, se;
};

// scouts -> points of one metric, in summary order (the x values ascending).
std::map<int, std::vector<Point>> series(const Table& s, const std::string& x_key, const std::string& metric) {
  const auto x = s.column(x_key), scouts = s.column("mission.scouts"), m = s.column("metric");
  const auto mean = s.column("mean"), se = s.column("se");
  std::map<int, std::vector<Point>> out;
  std::set<std::pair<int, std::string>> seen;
  for (const auto& row : s.rows) {
    if (row[m] != metric || row[mean].empty()) continue;
    const int n = std::stoi(row[scouts]);
    if (!seen.insert({n, row[x]}).second)
      throw UsageError(s.path + ": several cells at " + x_key + " = " + row[x] + ", mission.scouts = " + row[scouts] +
                       ": plot draws studies of one swept parameter and the team size");
    out[n].push_back({row[x], row[mean], row[se].empty() ? "0" : row[se]});
  }
  return out;
}

std::string gpString(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string panelScript(const Table& s, const Study& st, const Panel& p, int index) {
  static const char* colours[] = {"#000000", "#e41a1c", "#377eb8", "#4daf4a", "#984ea3",
                                  "#ff7f00", "#a65628", "#f781bf", "#999999", "#1b9e77"};
  std::ostringstream g, plot;
  const auto lines = series(s, st.x_key, p.metric);
  std::set<int> sizes;  // a team size keeps its colour and mark in every panel
  for (const auto& row : s.rows) sizes.insert(std::stoi(row[s.column("mission.scouts")]));
  std::set<double> xs;
  int i = 0;
  for (const auto& [scouts, points] : lines) {
    const auto rank = std::distance(sizes.begin(), sizes.find(scouts));
    const auto block = "$p" + std::to_string(index) + "s" + std::to_string(scouts);
    g << block << " << EOD\n";
    for (const auto& pt : points) {
      g << pt.x << " " << pt.mean << " " << pt.se << "\n";
      xs.insert(std::stod(pt.x));
    }
    g << "EOD\n";
    plot << (i ? ", " : "plot ") << block << " using 1:2:3 with yerrorlines lw 1.5 pt " << (rank % 13 + 1)
         << " ps 0.7 lc rgb '" << colours[rank % 10] << "' title '" << scouts << "'";
    ++i;
  }
  g << "set ylabel " << gpString(p.ylabel) << "\nset xtics (";
  i = 0;
  for (double x : xs) g << (i++ ? ", " : "") << x;
  g << ")\n" << (lines.empty() ? "plot NaN notitle" : plot.str()) << "\n";
  return g.str();
}

std::string figureScript(const Table& s, const Study& st, const Figure& f, const std::string& png, std::size_t n) {
  std::ostringstream g;
  const bool two = f.panels.size() > 1;
  std::string title = (f.number ? "Fig. " + std::to_string(f.number) + ": " : std::string()) + f.what + " vs " +
                      st.x_label + " (mean and 1 standard error, n = " + std::to_string(n) + ")";
  g << "set terminal pngcairo size 900," << (two ? 1000 : 560) << " noenhanced font 'sans,10'\n"
    << "set output " << gpString(png) << "\nset grid\nset key outside right top title 'scouts'\n"
    << "set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05\nset xlabel " << gpString(st.x_label) << "\n";
  if (two)
    g << "set multiplot layout 2,1 title " << gpString(title) << "\n";
  else
    g << "set title " << gpString(title) << "\n";
  for (std::size_t i = 0; i < f.panels.size(); ++i) {
    if (two) g << "set title " << gpString(i == 0 ? "average per scout" : "total") << "\n";
    g << panelScript(s, st, f.panels[i], static_cast<int>(i));
  }
  if (two) g << "unset multiplot\n";
  return g.str();
}

void runGnuplot(const std::string& script) {
  const char* argv[] = {"gnuplot", script.c_str(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", nullptr, nullptr, const_cast<char* const*>(argv), environ);
  if (rc != 0)
    throw std::runtime_error(std::string("cannot run gnuplot (") + std::strerror(rc) +
                             "): install it (Debian: apt-get install gnuplot-nox)");
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("gnuplot failed on " + script);
}

std::size_t largestN(const Table& s) {
  std::size_t n = 0;
  const auto col = s.column("n");
  for (const auto& row : s.rows) n = std::max<std::size_t>(n, std::stoul(row[col]));
  return n;
}

}  // namespace

std::vector<std::string> plotStudy(const std::string& dir, const std::string& plot_dir) {
  const auto summary = readTable(dir + "/summary.csv");
  if (summary.header.empty()) throw UsageError(dir + "/summary.csv: empty");
  const auto st = studyOf(studyName(dir), summary.header.front());
  summary.column(st.x_key);  // the study's swept key must be there
  std::filesystem::create_directories(plot_dir);
  std::vector<std::string> pngs;
  for (const auto& f : st.figures) {
    const auto base = plot_dir + "/" + (f.number ? "fig" + std::to_string(f.number) + "_" : std::string()) + f.name;
    const auto script = base + ".gp";
    std::ofstream(script) << figureScript(summary, st, f, base + ".png", largestN(summary));
    runGnuplot(script);
    pngs.push_back(base + ".png");
  }
  return pngs;
}

}  // namespace escort::experiment
