#include "escort/core/render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <string>

#include "escort/core/intruder_layer.hpp"

namespace escort {
namespace {

std::uint32_t pack(double r, double g, double b) {
  auto c = [](double v) { return static_cast<std::uint32_t>(std::clamp(v, 0.0, 255.0)); };
  return (c(r) << 16) | (c(g) << 8) | c(b);
}
std::uint32_t grey(int v) { return pack(v, v, v); }

// Drawing on an RGB grid in continuous cell coordinates.
struct Painter {
  Grid<std::uint32_t>& rgb;
  void put(double x, double y, std::uint32_t colour) {
    const Cell c = cellAt(x, y);
    if (rgb.inside(c)) rgb[c] = colour;
  }
  void circle(double x, double y, double r, std::uint32_t colour) {
    for (int a = 0; a < 360; a += 2) put(x + r * std::cos(a * M_PI / 180), y + r * std::sin(a * M_PI / 180), colour);
  }
  void disc(double x, double y, int r, std::uint32_t colour) {
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (dx * dx + dy * dy <= r * r) put(x + dx, y + dy, colour);
  }
};

// The plan in red, the path so far in blue over it.
void drawPaths(Painter& p, const MissionPicture& pic) {
  for (const auto& c : pic.plan) p.put(c.x + 0.5, c.y + 0.5, kPlanColour);
  const auto& traj = pic.trajectory;
  for (std::size_t i = 1; i < traj.size(); ++i)
    for (int s = 0; s <= 4; ++s)
      p.put(traj[i - 1].x + (traj[i].x - traj[i - 1].x) * s / 4.0,
            traj[i - 1].y + (traj[i].y - traj[i - 1].y) * s / 4.0, kConvoyColour);
}

// Sensor circles first, then the robots over every circle: intruders, scouts, the convoy on top.
// Without @p all, only the team (no circles, no intruders).
void drawRobots(Painter& p, const MissionPicture& pic, bool all) {
  const auto& prm = pic.params;
  if (all) {
    p.circle(pic.convoy.x, pic.convoy.y, prm.r_convoy, kConvoyColour);
    for (const auto& s : pic.scouts) p.circle(s.pose.x, s.pose.y, prm.r_scout, kScoutColour);
    for (const auto& i : pic.intruders) p.circle(i.x, i.y, prm.r_I, kIntruderColour);
    for (const auto& i : pic.intruders) p.disc(i.x, i.y, 2, kIntruderColour);
  }
  for (const auto& s : pic.scouts) p.disc(s.pose.x, s.pose.y, 2, kScoutColour);
  p.disc(pic.convoy.x, pic.convoy.y, 3, kConvoyColour);
}

// Panel (b): the terrain the team has sensed, in the map's colours; the rest flat.
Grid<std::uint32_t> knownMapPanel(const MissionPicture& pic) {
  const auto& b = *pic.belief;
  const TerrainMap known{b.terrainLayer(), pic.map->start, pic.map->goal};
  auto rgb = renderMap(known);
  for (std::size_t i = 0; i < rgb.size(); ++i)
    if (!b.known(i)) rgb.at(i) = kUnsensedColour;
  return rgb;
}

// Panel (d): the danger the planner reads, as the grey of a distance transform, tinted on unsensed cells.
Grid<std::uint32_t> memoryPanel(const MissionPicture& pic) {
  const auto& b = *pic.belief;
  Grid<std::uint32_t> rgb(b.width(), b.height());
  for (std::size_t i = 0; i < rgb.size(); ++i) {
    const int g = 255 - b.costs().get(i).danger;
    rgb.at(i) = b.known(i) ? grey(g) : pack(g * 0.55, g * 0.65, g * 0.85);
  }
  return rgb;
}

// Copies @p rgb to @p canvas (RGB order) at pixel (x0, y0).
void blit(cv::Mat& canvas, const Grid<std::uint32_t>& rgb, Cell at) {
  for (int y = 0; y < rgb.height(); ++y) {
    auto* row = canvas.ptr<cv::Vec3b>(at.y + y) + at.x;
    for (int x = 0; x < rgb.width(); ++x) {
      const auto c = rgb(x, y);
      row[x] = cv::Vec3b((c >> 16) & 0xFF, (c >> 8) & 0xFF, c & 0xFF);
    }
  }
}

cv::Scalar rgbScalar(std::uint32_t c) { return cv::Scalar((c >> 16) & 0xFF, (c >> 8) & 0xFF, c & 0xFF); }

void text(cv::Mat& canvas, const std::string& s, int x, int y) {
  cv::putText(canvas, s, {x, y}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
}

// The titles above the panels and the legend below them.
void drawLegend(cv::Mat& canvas, const PanelLayout& l, const MissionPicture& pic) {
  static const char* titles[4] = {"(a) map, intruders, paths", "(b) team's known map", "(c) DT of intruders in view",
                                  "(d) DT in convoy memory"};
  for (int k = 0; k < 4; ++k) text(canvas, titles[k], l.origin(k).x + 2, PanelLayout::kTitle - 7);
  const int y = PanelLayout::kTitle + l.map_height + 16;
  const std::pair<std::uint32_t, const char*> items[] = {{kConvoyColour, "convoy, path so far"},
                                                         {kPlanColour, "plan"},
                                                         {kScoutColour, "scouts"},
                                                         {kIntruderColour, "intruders"},
                                                         {kUnsensedColour, "unsensed (tinted in d)"}};
  int x = 4;
  for (const auto& [colour, label] : items) {
    cv::rectangle(canvas, cv::Rect(x, y - 9, 10, 10), rgbScalar(colour), cv::FILLED);
    text(canvas, label, x + 14, y);
    x += 24 + 7 * static_cast<int>(std::string(label).size());
  }
  char line[160];
  std::snprintf(line, sizeof line, "tick %ld, danger model %s; (c), (d): darker = nearer an intruder", pic.tick,
                pic.params.belief.danger_model == DangerModel::PAPER ? "paper" : "bounded");
  text(canvas, line, 4, y + 18);
}

}  // namespace

Grid<std::uint32_t> renderMap(const TerrainMap& map) {
  Grid<std::uint32_t> rgb(map.width(), map.height(), 0);
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) {
      const auto v = map.cells(x, y);
      const double h = heightOf(v);
      // Hill shading: light from the north-west.
      auto hh = [&](int xx, int yy) { return map.cells.inside(xx, yy) ? heightOf(map.cells(xx, yy)) : h; };
      const double shade = std::clamp(1.0 + 6.0 * (hh(x - 1, y - 1) - hh(x + 1, y + 1)), 0.6, 1.25);
      std::uint32_t c;
      if (isObstacle(v))
        c = pack(70, 62, 58);
      else if (isStreet(v))
        c = pack((150 + 60 * h) * shade, (150 + 60 * h) * shade, (145 + 60 * h) * shade);
      else
        c = pack((196 + 40 * h) * shade, (164 + 40 * h) * shade, (112 + 30 * h) * shade);
      rgb(x, y) = c;
    }
  Painter p{rgb};
  p.disc(map.start.x, map.start.y, 3, kStartColour);
  p.disc(map.goal.x, map.goal.y, 3, kGoalColour);
  return rgb;
}

MissionPicture pictureOf(const MissionRunner& mission) {
  MissionPicture p;
  p.map = &mission.world().map();
  p.known = &mission.convoy().belief().knownMask();
  p.trajectory = mission.convoyTrajectory();
  p.plan = mission.lastPlan().path;
  p.convoy = mission.convoyState().pose;
  p.scouts = mission.scoutStates();
  p.intruders = mission.world().intruders();
  p.params = mission.params();
  p.belief = &mission.convoy().belief();
  p.tick = std::max(0L, mission.tick() - 1);  // the tick last stepped
  return p;
}

Grid<std::uint32_t> renderMission(const MissionPicture& pic) {
  auto rgb = renderMap(*pic.map);
  if (pic.known)
    for (std::size_t i = 0; i < rgb.size(); ++i)
      if (!pic.known->at(i)) {  // unsensed: dim and grey
        const auto c = rgb.at(i);
        const auto g = (((c >> 16) & 0xFF) + ((c >> 8) & 0xFF) + (c & 0xFF)) / 3;
        const auto d = static_cast<std::uint32_t>(g * 0.55);
        rgb.at(i) = (d << 16) | (d << 8) | d;
      }
  Painter p{rgb};
  drawPaths(p, pic);
  drawRobots(p, pic, true);
  return rgb;
}

Grid<std::uint32_t> renderPanels(const MissionPicture& pic) {
  const PanelLayout l{pic.map->width(), pic.map->height()};
  const auto in_view = pic.belief->intrudersInView(pic.tick);
  const auto dt8 = intruderLayer(l.map_width, l.map_height, in_view);
  Grid<std::uint32_t> panels[4] = {renderMap(*pic.map), knownMapPanel(pic), Grid<std::uint32_t>(), memoryPanel(pic)};
  panels[2] = Grid<std::uint32_t>(l.map_width, l.map_height);
  for (std::size_t i = 0; i < dt8.size(); ++i) panels[2].at(i) = grey(dt8.at(i));
  for (int k = 0; k < 4; ++k) {
    Painter p{panels[k]};
    drawPaths(p, pic);
    if (k < 2) drawRobots(p, pic, k == 0);
    if (k >= 2)
      for (const auto& c : in_view) p.disc(c.x + 0.5, c.y + 0.5, 2, kIntruderColour);
  }
  cv::Mat canvas(l.height(), l.width(), CV_8UC3, cv::Scalar(244, 244, 244));
  for (int k = 0; k < 4; ++k) blit(canvas, panels[k], l.origin(k));
  drawLegend(canvas, l, pic);
  Grid<std::uint32_t> out(l.width(), l.height());
  for (int y = 0; y < l.height(); ++y) {
    const auto* row = canvas.ptr<cv::Vec3b>(y);
    for (int x = 0; x < l.width(); ++x) out(x, y) = (row[x][0] << 16) | (row[x][1] << 8) | row[x][2];
  }
  return out;
}

}  // namespace escort
