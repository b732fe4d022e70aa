#include "spy_rate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>

#include "escort/core/error.hpp"
#include "spy_discovery.hpp"
#include "spy_term.hpp"
#include "spy_topics.hpp"
#include "topic_table.hpp"

namespace escort::tools::spy {

namespace fdds = eprosima::fastdds::dds;
using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

namespace {

struct RateOptions {
  std::vector<std::string> topics;
  bool all = false, json = false, bandwidth = false;
  double window = 5.0, seconds = 0, interval = 1.0;
};

// Room for 400 samples between two polls (20 ms): 20 000 a second.
constexpr int kMinDepth = 400;

// One topic's arrivals, stamped with Fast DDS's reception time (the main loop polls every 20 ms).
class TopicRate {
 public:
  TopicRate(escort::wire::Participant& p, const std::string& topic)
      : topic_(topic), since_(Clock::now()), tap_(makeTap(p, topic, kMinDepth)) {}
  void drain() {
    tap_->drain([this](const Json&, const SampleMeta& m, std::size_t bytes) {
      const auto now = Clock::now();
      const auto sys_now = std::chrono::system_clock::now().time_since_epoch();
      // The reception time on the steady clock: now less the time since the sample arrived.
      const auto age = std::chrono::nanoseconds(
          m.reception_timestamp_ns > 0
              ? std::chrono::duration_cast<std::chrono::nanoseconds>(sys_now).count() - m.reception_timestamp_ns
              : 0);
      arrivals_.push_back({now - std::max(age, std::chrono::nanoseconds(0)), bytes});
      ++total_;
    });
    std::sort(arrivals_.begin(), arrivals_.end());  // several writers: take order is not arrival order
  }
  Json stats(double window) {
    const auto now = Clock::now();
    while (!arrivals_.empty() && now - arrivals_.front().first > std::chrono::duration<double>(window))
      arrivals_.pop_front();
    const double span = std::min(window, std::chrono::duration<double>(now - since_).count());
    const std::size_t n = arrivals_.size();
    double sum = 0, sq = 0, lo = 0, hi = 0, bytes = 0, bmin = 0, bmax = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double b = static_cast<double>(arrivals_[i].second);
      bytes += b;
      bmin = i == 0 ? b : std::min(bmin, b);
      bmax = std::max(bmax, b);
      if (i == 0) continue;
      const double dt = std::chrono::duration<double>(arrivals_[i].first - arrivals_[i - 1].first).count();
      sum += dt;
      sq += dt * dt;
      lo = i == 1 ? dt : std::min(lo, dt);
      hi = std::max(hi, dt);
    }
    const double mean = n > 1 ? sum / static_cast<double>(n - 1) : 0;
    const double var = n > 1 ? std::max(0.0, sq / static_cast<double>(n - 1) - mean * mean) : 0;
    return {{"topic", topic_},
            {"samples", n},
            {"window_s", span},
            {"rate_hz", mean > 0 ? 1.0 / mean : 0.0},
            {"interval_min_s", lo},
            {"interval_max_s", hi},
            {"interval_std_s", std::sqrt(var)},
            {"bytes_per_s", span > 0 ? bytes / span : 0.0},
            {"mean_bytes", n ? bytes / static_cast<double>(n) : 0.0},
            {"min_bytes", bmin},
            {"max_bytes", bmax},
            {"total_samples", total_}};
  }

 private:
  std::string topic_;
  Clock::time_point since_;
  std::unique_ptr<Tap> tap_;
  std::deque<std::pair<Clock::time_point, std::size_t>> arrivals_;
  std::size_t total_ = 0;
};

std::string table(const std::vector<Json>& rows, bool bw) {
  std::string out;
  char line[200];
  std::snprintf(line, sizeof line, bw ? "%-20s %12s %10s %9s %9s %8s %7s\n" : "%-18s %9s %9s %9s %9s %8s %7s\n",
                "TOPIC", bw ? "B/s" : "RATE Hz", bw ? "MEAN B" : "MIN ms", bw ? "MIN B" : "MAX ms",
                bw ? "MAX B" : "STD ms", "SAMPLES", "WINDOW");
  out += line;
  for (const auto& r : rows) {
    const std::string t = r["topic"];
    if (bw)
      std::snprintf(line, sizeof line, "%-20s %12.0f %10.1f %9.0f %9.0f %8zu %6.1fs\n", t.c_str(),
                    r["bytes_per_s"].get<double>(), r["mean_bytes"].get<double>(), r["min_bytes"].get<double>(),
                    r["max_bytes"].get<double>(), r["samples"].get<std::size_t>(), r["window_s"].get<double>());
    else
      std::snprintf(line, sizeof line, "%-20s %9.2f %9.1f %9.1f %9.1f %8zu %6.1fs\n", t.c_str(),
                    r["rate_hz"].get<double>(), 1e3 * r["interval_min_s"].get<double>(),
                    1e3 * r["interval_max_s"].get<double>(), 1e3 * r["interval_std_s"].get<double>(),
                    r["samples"].get<std::size_t>(), r["window_s"].get<double>());
    out += line;
  }
  return out;
}

int runRate(const RateOptions& o, const Globals& g) {
  if (o.topics.empty() && !o.all) throw UsageError("name one or more topics, or --all");
  std::vector<std::string> names;
  for (const auto& t : o.topics) names.push_back(resolveTopic(t));
  Discovery d;
  auto p = joinDomain(g, o.all ? &d : nullptr);
  std::map<std::string, std::unique_ptr<TopicRate>> rates;
  for (const auto& n : names) rates.emplace(n, std::make_unique<TopicRate>(*p, n));
  const auto start = Clock::now();
  auto next = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.interval));
  while (!escort::wire::stopRequested()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (o.all)  // topics as they appear: every escort topic some writer offers
      for (const auto& e : d.endpoints())
        if (e.writer && findTopic(e.topic) && !rates.count(e.topic))
          rates.emplace(e.topic, std::make_unique<TopicRate>(*p, e.topic));
    for (auto& [n, r] : rates) r->drain();
    if (Clock::now() < next) continue;
    next += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.interval));
    std::vector<Json> rows;
    for (auto& [n, r] : rates) rows.push_back(r->stats(o.window));
    if (o.json)
      for (const auto& r : rows) std::cout << r.dump() << "\n" << std::flush;
    else
      redrawInPlace(table(rows, o.bandwidth));
    if (o.seconds > 0 && std::chrono::duration<double>(Clock::now() - start).count() >= o.seconds - 1e-3) break;
  }
  return 0;
}

Run setup(CLI::App& cmd, bool bandwidth) {
  auto o = std::make_shared<RateOptions>();
  o->bandwidth = bandwidth;
  cmd.add_option("topic", o->topics, "topics: " + topicShortNames());
  cmd.add_flag("--all", o->all, "every escort topic a writer offers, picked up as it appears");
  cmd.add_option("--window", o->window, "seconds of samples the figures cover")->capture_default_str();
  cmd.add_option("--seconds", o->seconds, "stop after this many seconds (0: at Ctrl-C)")->capture_default_str();
  cmd.add_option("--interval", o->interval, "seconds between refreshes")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd.add_flag("--json", o->json, "one JSON object per topic and refresh instead of the table");
  return [o](const Globals& g) { return runRate(*o, g); };
}

}  // namespace

Run setupHz(CLI::App& cmd) { return setup(cmd, false); }
Run setupBw(CLI::App& cmd) { return setup(cmd, true); }

}  // namespace escort::tools::spy
