#include "escort/core/render.hpp"

#include <algorithm>
#include <cmath>

namespace escort {

Grid<std::uint32_t> renderMap(const TerrainMap& map) {
  Grid<std::uint32_t> rgb(map.width(), map.height(), 0);
  auto pack = [](double r, double g, double b) {
    auto c = [](double v) { return static_cast<std::uint32_t>(std::clamp(v, 0.0, 255.0)); };
    return (c(r) << 16) | (c(g) << 8) | c(b);
  };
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
  auto mark = [&](Cell c, std::uint32_t colour) {
    for (int dy = -3; dy <= 3; ++dy)
      for (int dx = -3; dx <= 3; ++dx)
        if (dx * dx + dy * dy <= 9 && rgb.inside(c.x + dx, c.y + dy)) rgb(c.x + dx, c.y + dy) = colour;
  };
  mark(map.start, 0x1FA83Cu);
  mark(map.goal, 0xD42A2Au);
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
  auto put = [&](double x, double y, std::uint32_t colour) {
    const Cell c = cellAt(x, y);
    if (rgb.inside(c)) rgb[c] = colour;
  };
  auto circle = [&](double x, double y, double r, std::uint32_t colour) {
    for (int a = 0; a < 360; a += 2) put(x + r * std::cos(a * M_PI / 180), y + r * std::sin(a * M_PI / 180), colour);
  };
  auto disc = [&](double x, double y, int r, std::uint32_t colour) {
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (dx * dx + dy * dy <= r * r) put(x + dx, y + dy, colour);
  };
  for (const auto& c : pic.plan) put(c.x + 0.5, c.y + 0.5, 0xE0202Au);
  const auto& traj = pic.trajectory;
  for (std::size_t i = 1; i < traj.size(); ++i)
    for (int s = 0; s <= 4; ++s)
      put(traj[i - 1].x + (traj[i].x - traj[i - 1].x) * s / 4.0, traj[i - 1].y + (traj[i].y - traj[i - 1].y) * s / 4.0,
          0x1E5AE6u);
  const auto& p = pic.params;
  const auto& cv = pic.convoy;
  circle(cv.x, cv.y, p.r_convoy, 0x1E5AE6u);
  disc(cv.x, cv.y, 3, 0x1E5AE6u);
  for (const auto& s : pic.scouts) {
    circle(s.pose.x, s.pose.y, p.r_scout, 0x2EAF4Au);
    disc(s.pose.x, s.pose.y, 2, 0x2EAF4Au);
  }
  for (const auto& intr : pic.intruders) {
    circle(intr.x, intr.y, p.r_I, 0xD42A2Au);
    disc(intr.x, intr.y, 2, 0xD42A2Au);
  }
  return rgb;
}

}  // namespace escort
