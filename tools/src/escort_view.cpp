// escort-view: a window that joins a running mission over DDS (read-only) and draws it live: the
// true map from the terrain tiles, the convoy, scouts and intruders with their ranges, the path
// driven and the plan, the status line. Keys: k known-map overlay, d danger layer, s snapshot, q quit.
// Headless: escort-view --png FILE --at-tick N writes the picture once escort/status reaches tick N
// (--keys "k d s" first applies those keys, as the window would). The ranges and the danger model
// are the mission's own (escort/mission), whatever this host's configuration says.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <string>
#include <thread>

#include "escort/app/cli.hpp"
#include "escort/core/error.hpp"
#include "escort/msg/escortPubSubTypes.h"
#include "escort/wire/dds.hpp"
#include "escort/wire/take.hpp"
#include "view_draw.hpp"
#include "view_state.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace view = escort::tools::view;
using SteadyClock = std::chrono::steady_clock;
constexpr const char* kWindow = "escort-view";

struct ViewOptions {
  std::optional<int> domain;
  std::string png;
  std::optional<long long> at_tick;
  double timeout = 120;
  int scale = 1;
  bool known = false, danger = false;
  std::string snapshot_dir = ".";
  std::string keys;  // headless: keys applied before the picture
  escort::app::ConfigOptions config;
};

// The viewer: one participant, a reader on each topic it draws, polled from the main thread.
class ViewApp {
 public:
  ViewApp(int domain, const ViewOptions& o, const escort::MissionParams& params)
      : options_(o), participant_(domain, "escort-view") {
    namespace m = escort::msg;
    namespace t = escort::wire::topic;
    terrain_ = participant_.reader(participant_.topic<m::TerrainTilePubSubType>(t::kTerrain));
    clock_ = participant_.reader(participant_.topic<m::ClockPubSubType>(t::kClock));
    report_ = participant_.reader(participant_.topic<m::ReportPubSubType>(t::kReport));
    plan_ = participant_.reader(participant_.topic<m::PlanPubSubType>(t::kPlan));
    status_ = participant_.reader(participant_.topic<m::StatusPubSubType>(t::kStatus));
    mission_ = participant_.reader(participant_.topic<m::MissionConfigPubSubType>(t::kMission));
    draw_.params = params;
    draw_.scale = o.scale;
    draw_.known_overlay = o.known;
    draw_.danger = o.danger;
  }

  int runWindow();
  int runHeadless();

 private:
  // Takes every sample the readers hold into state_.
  void drain() {
    namespace m = escort::msg;
    namespace t = escort::wire::topic;
    take<m::TerrainTile>(terrain_, t::kTerrain, [this](const auto& s, const auto& g) { state_.onTile(s, g); });
    take<m::Clock>(clock_, t::kClock, [this](const auto& s, const auto& g) { state_.onClock(s, g); });
    take<m::Report>(report_, t::kReport, [this](const auto& s, const auto& g) { state_.onReport(s, g); });
    take<m::Plan>(plan_, t::kPlan, [this](const auto& s, const auto& g) { state_.onPlan(s, g); });
    take<m::Status>(status_, t::kStatus, [this](const auto& s, const auto& g) { state_.onStatus(s, g); });
    take<m::MissionConfig>(mission_, t::kMission, [this](const auto& s, const auto& g) { state_.onMission(s, g); });
    if (const auto* m = state_.mission()) draw_.params = *m;
  }

  // The ranges drawn and where they come from, once per change.
  void tellRanges() {
    const bool from_mission = state_.mission() != nullptr;
    const auto& p = draw_.params;
    char buf[200];
    std::snprintf(buf, sizeof buf, "escort-view: sensor ranges convoy.r_convoy %g, scout.r_scout %g (%s)\n",
                  p.r_convoy, p.r_scout,
                  from_mission ? "escort/mission" : "no escort/mission: this host's configuration");
    if (buf == told_ranges_) return;
    told_ranges_ = buf;
    std::fputs(buf, stdout);
  }

  template <class T, class Use>
  void take(fdds::DataReader* r, const char* topic, Use&& use) {
    escort::wire::takeEach<T>(
        r, [&](const T& s, const fdds::SampleInfo& info) { use(s, info.sample_identity.writer_guid()); },
        [&](const fdds::SampleInfo& info) { state_.onUndecodable(topic, info.sample_identity.writer_guid()); });
  }

  bool finished() const { return state_.status() && state_.status()->phase == escort::msg::FINISHED; }
  void saveFrame(const cv::Mat& frame, const std::string& file) const {
    if (!cv::imwrite(file, frame)) throw escort::UsageError("cannot write PNG " + file);
  }
  void printRejected() const;
  bool handleKey(int key, const cv::Mat& frame);
  std::string snapshotFile() const;

  ViewOptions options_;
  view::DrawOptions draw_;
  view::ViewState state_;
  escort::wire::Participant participant_;
  fdds::DataReader *terrain_ = nullptr, *clock_ = nullptr, *report_ = nullptr, *plan_ = nullptr, *status_ = nullptr,
                   *mission_ = nullptr;
  std::string told_ranges_;
};

void ViewApp::printRejected() const {
  for (const auto& [topic, reasons] : state_.rejected())
    for (const auto& [reason, n] : reasons)
      std::fprintf(stderr, "escort-view: rejected %ld on %s (%s)\n", n, topic.c_str(), reason.c_str());
}

int ViewApp::runHeadless() {
  draw_.convoy_at_status = true;  // the picture of the status's tick, wherever the clock is by now
  const auto until = SteadyClock::now() + std::chrono::duration<double>(options_.timeout);
  std::optional<SteadyClock::time_point> map_at;
  while (!escort::wire::stopRequested() && SteadyClock::now() < until) {
    drain();
    const auto& st = state_.status();
    if (state_.map() && !map_at) map_at = SteadyClock::now();
    // escort/mission is transient local like the terrain: a recording made without it gets 2 s.
    const bool ranges = state_.mission() || (map_at && SteadyClock::now() - *map_at > std::chrono::seconds(2));
    if (st && static_cast<long long>(st->tick) >= *options_.at_tick && state_.map() && ranges) {
      tellRanges();
      cv::Mat frame = view::drawFrame(state_, draw_);
      for (const char key : options_.keys) {
        if (key == ' ') continue;
        handleKey(key, frame);
        frame = view::drawFrame(state_, draw_);
      }
      saveFrame(frame, options_.png);
      std::printf("escort-view: wrote %s at tick %llu, convoy (%.2f, %.2f)\n", options_.png.c_str(),
                  static_cast<unsigned long long>(st->tick), st->convoy_x, st->convoy_y);
      printRejected();
      return escort::app::kExitOk;
    }
    if (finished() && static_cast<long long>(st->tick) < *options_.at_tick) {
      std::fprintf(stderr, "escort-view: the mission ended at tick %llu, before tick %lld\n",
                   static_cast<unsigned long long>(st->tick), *options_.at_tick);
      return escort::app::kExitFailure;
    }
    status_->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 50'000'000));
  }
  std::fprintf(stderr, "escort-view: tick %lld not reached in %.0f s\n", *options_.at_tick, options_.timeout);
  return escort::app::kExitFailure;
}

bool ViewApp::handleKey(int key, const cv::Mat& frame) {
  switch (key) {
    case 'q':
    case 27:  // Esc
      return false;
    case 'k':
      draw_.known_overlay = !draw_.known_overlay;
      break;
    case 'd':
      draw_.danger = !draw_.danger;
      break;
    case 's': {
      const std::string file = snapshotFile();
      saveFrame(frame, file);
      std::printf("escort-view: snapshot %s\n", file.c_str());
      std::fflush(stdout);
      break;
    }
    default:
      break;
  }
  return true;
}

// escort-view-TICK.png in --snapshot-dir; escort-view-TICK-2.png, -3, ... for more of the same tick.
std::string ViewApp::snapshotFile() const {
  const auto tick = std::to_string(state_.status() ? state_.status()->tick : 0);
  const std::string base = options_.snapshot_dir + "/escort-view-" + tick;
  std::string file = base + ".png";
  for (int n = 2; std::filesystem::exists(file); ++n) file = base + "-" + std::to_string(n) + ".png";
  return file;
}

int ViewApp::runWindow() {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
    throw escort::Error("no display (DISPLAY is not set); headless: --png FILE --at-tick N");
  cv::namedWindow(kWindow, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);  // Qt: no tool or status bar
  cv::moveWindow(kWindow, 0, 0);
  cv::Mat frame;
  bool redraw = true, told_layout = false, told_end = false;
  auto drawn = SteadyClock::now() - std::chrono::seconds(1);
  while (!escort::wire::stopRequested()) {
    drain();
    redraw = state_.takeChanged() || redraw;
    if (redraw && SteadyClock::now() - drawn >= std::chrono::milliseconds(100)) {
      frame = view::drawFrame(state_, draw_);
      cv::imshow(kWindow, frame);
      drawn = SteadyClock::now();
      redraw = false;
      if (state_.map()) tellRanges();
      if (state_.map() && !told_layout) {
        std::printf("escort-view: window %dx%d, map %dx%d cells at (0, %d), %d px per cell\n", frame.cols, frame.rows,
                    state_.map()->width(), state_.map()->height(), view::kBarHeight, draw_.scale);
        told_layout = true;
      }
      if (finished() && !told_end) {
        std::printf("escort-view: %s\n", view::statusText(state_).c_str());
        told_end = true;
      }
      std::fflush(stdout);
    }
    const int key = cv::waitKey(30);
    if (key >= 0) {
      if (!handleKey(key & 0xFF, frame)) break;
      redraw = true;
    }
    if (cv::getWindowProperty(kWindow, cv::WND_PROP_VISIBLE) < 1) break;  // closed by the user
  }
  cv::destroyAllWindows();
  printRejected();
  return escort::app::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return escort::app::runMain("escort-view", [&] {
    CLI::App app{
        "escort-view: watch a mission live in a window (read-only DDS): the true map, the convoy (blue) and the\n"
        "scouts (green) with their sensor ranges, intruders (red), the path driven, the plan, the status.\n"
        "Keys: k known-map overlay, d danger layer, s PNG snapshot, q quit.\n"
        "Headless: --png FILE --at-tick N writes the picture once escort/status reaches tick N (exit 1 if the\n"
        "mission ends first); --keys \"k d s\" applies those keys first. The sensor ranges and the danger model\n"
        "are the mission's (escort/mission); --config/--set only stand in for a recording made without it."};
    ViewOptions o;
    app.add_option("--domain", o.domain, "DDS domain id (default: $ESCORT_DOMAIN, else 0)");
    app.add_option("--png", o.png, "headless: write the picture to this PNG file (with --at-tick)");
    app.add_option("--at-tick", o.at_tick, "headless: the tick of the picture")->check(CLI::NonNegativeNumber);
    app.add_option("--timeout", o.timeout, "headless: give up after this many seconds (exit 1)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("--scale", o.scale, "pixels per cell")->capture_default_str()->check(CLI::Range(1, 16));
    app.add_flag("--known", o.known, "start with the known-map overlay on (key k)");
    app.add_flag("--danger", o.danger, "start with the danger layer on (key d)");
    app.add_option("--snapshot-dir", o.snapshot_dir, "where key s writes its PNG")->capture_default_str();
    app.add_option("--keys", o.keys, "headless: keys applied in order before the picture (k, d, s; spaces ignored)")
        ->check([](const std::string& k) {
          return k.find_first_not_of("kds ") == std::string::npos ? std::string() : "keys are k, d, s and spaces";
        });
    escort::app::addConfigOptions(app, o.config);
    if (auto code = escort::app::parseArgs(app, argc, argv)) return *code;
    if (o.png.empty() != !o.at_tick) throw escort::UsageError("--png FILE and --at-tick N go together");
    if (!o.keys.empty() && o.png.empty()) throw escort::UsageError("--keys is for the headless --png FILE --at-tick N");
    const auto params = escort::missionParams(o.config.load());
    escort::wire::installStopSignals();
    ViewApp viewer(escort::wire::resolveDomain(o.domain), o, params);
    return o.png.empty() ? viewer.runWindow() : viewer.runHeadless();
  });
}
