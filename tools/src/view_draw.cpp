#include "view_draw.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "escort/core/intruder_layer.hpp"
#include "escort/core/render.hpp"

namespace escort::tools::view {

namespace {

// core/render.hpp's robot and plan colours: the danger tint leaves them as they are.
bool isMarker(std::uint32_t c) { return c == 0x1E5AE6u || c == 0x2EAF4Au || c == 0xD42A2Au || c == 0xE0202Au; }

// Tints every cell within the danger radius of an intruder sighted in the last intruder_memory ticks.
void tintDanger(Grid<std::uint32_t>& rgb, const ViewState& s, const DrawOptions& o) {
  std::vector<Cell> recent;
  const auto now = s.convoyTick();
  const auto memory = static_cast<std::uint64_t>(o.params.belief.intruder_memory);
  for (const auto& [id, seen] : s.sighted())
    if (seen.tick + memory >= now) recent.push_back(seen.cell);
  if (recent.empty()) return;
  const auto dist = intruderDistance(rgb.width(), rgb.height(), recent);
  const double radius = o.params.belief.danger_radius;
  for (std::size_t i = 0; i < rgb.size(); ++i) {
    const double d = dist.at(i);
    if (!(d < radius) || isMarker(rgb.at(i))) continue;
    const double a = 0.65 * (1.0 - d / radius);
    const auto c = rgb.at(i);
    auto mix = [a](std::uint32_t v, double to) { return static_cast<std::uint32_t>(v * (1 - a) + to * a); };
    rgb.at(i) = (mix((c >> 16) & 0xFF, 200) << 16) | (mix((c >> 8) & 0xFF, 0) << 8) | mix(c & 0xFF, 140);
  }
}

Grid<std::uint32_t> renderState(const ViewState& s, const DrawOptions& o) {
  auto convoy = s.convoy();
  const auto& st = s.status();
  const bool at_status = o.convoy_at_status && st && st->phase != msg::WAITING;
  if (at_status) convoy = Pose{st->convoy_x, st->convoy_y};
  if (!convoy) return renderMap(*s.map());
  MissionPicture pic;
  pic.map = s.map();
  pic.known = o.known_overlay ? &s.known() : nullptr;
  // The clock reader keeps the last 16 ticks: fill the gaps of a fast mission cell by cell.
  for (const auto& t : s.track()) {
    if (at_status && t.tick > st->tick) break;
    if (!pic.trajectory.empty()) {
      const Pose a = pic.trajectory.back();
      const int steps = static_cast<int>(std::hypot(t.pose.x - a.x, t.pose.y - a.y));
      for (int i = 1; i < steps; ++i)
        pic.trajectory.push_back({a.x + (t.pose.x - a.x) * i / steps, a.y + (t.pose.y - a.y) * i / steps});
    }
    pic.trajectory.push_back(t.pose);
  }
  pic.plan = s.plan();
  pic.convoy = *convoy;
  for (const auto& [id, r] : s.scouts()) pic.scouts.push_back(r);
  pic.intruders = s.intruders();
  pic.params = o.params;
  auto rgb = renderMission(pic);
  if (o.danger) tintDanger(rgb, s, o);
  return rgb;
}

void putLine(cv::Mat& frame, const std::string& text, int row) {
  cv::putText(frame, text, {6, 14 + 15 * row}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {235, 235, 235}, 1, cv::LINE_AA);
}

}  // namespace

std::string statusText(const ViewState& s) {
  const auto& st = s.status();
  if (!st) return "waiting for escort/status";
  char buf[160];
  const char* phase = st->phase == msg::WAITING ? "waiting" : st->phase == msg::RUNNING ? "running" : "finished";
  std::snprintf(buf, sizeof buf, "tick %llu %s%s%s, convoy (%.1f, %.1f), %.0f cells to goal",
                static_cast<unsigned long long>(st->tick), phase, st->outcome.empty() ? "" : ": ", st->outcome.c_str(),
                st->convoy_x, st->convoy_y, st->distance_to_goal);
  return buf;
}

cv::Mat drawFrame(const ViewState& s, const DrawOptions& o) {
  const int scale = std::max(1, o.scale);
  const TerrainMap* map = s.map();
  const int map_w = map ? map->width() * scale : 0, map_h = map ? map->height() * scale : 120;
  cv::Mat frame(kBarHeight + map_h, std::max(kMinWidth, map_w), CV_8UC3, cv::Scalar(40, 34, 30));
  if (map) {
    const auto rgb = renderState(s, o);
    cv::Mat cells(rgb.height(), rgb.width(), CV_8UC3);
    for (int y = 0; y < rgb.height(); ++y)
      for (int x = 0; x < rgb.width(); ++x) {
        const auto c = rgb(x, y);
        cells.at<cv::Vec3b>(y, x) = {static_cast<uchar>(c & 0xFF), static_cast<uchar>((c >> 8) & 0xFF),
                                     static_cast<uchar>((c >> 16) & 0xFF)};
      }
    cv::Mat roi = frame(cv::Rect(0, kBarHeight, map_w, map_h));
    cv::resize(cells, roi, roi.size(), 0, 0, cv::INTER_NEAREST);
  } else {
    putLine(frame, "waiting for the terrain (escort/terrain)", 4);
  }
  putLine(frame, statusText(s), 0);
  const auto& st = s.status();
  char buf[160];
  std::snprintf(buf, sizeof buf, "contacts: convoy %u, scouts %u; %zu scouts, %zu intruders",
                st ? st->convoy_contacts : 0u, st ? st->scout_contacts : 0u, s.scouts().size(), s.intruders().size());
  putLine(frame, buf, 1);
  std::snprintf(buf, sizeof buf, "[k]nown %s  [d]anger %s  [s]napshot  [q]uit", o.known_overlay ? "on" : "off",
                o.danger ? "on" : "off");
  putLine(frame, buf, 2);
  return frame;
}

}  // namespace escort::tools::view
