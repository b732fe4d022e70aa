#include "spy_map_render.hpp"

#include <algorithm>
#include <cmath>

namespace escort::tools::spy {

namespace {

// A 256-colour palette index for a map pixel: unknown cells dimmed, obstacles dark, streets grey,
// off-street terrain green, lighter with height.
int colourOf(std::uint8_t value, bool known, bool have_terrain) {
  if (!have_terrain) return 16;
  auto cube = [](int r, int g, int b) { return 16 + 36 * r + 6 * g + b; };
  const int h = value >= 128 ? (value - 128) / 64 : (value > 0 ? (value - 1) / 64 : 0);  // 0..1
  if (!known) return value == 0 ? 232 : (value >= 128 ? 236 : cube(0, 1, 0));
  if (value == 0) return cube(1, 0, 0);
  if (value >= 128) return 245 + 3 * h;
  return cube(0, 2 + 2 * h, 0);
}

const char* glyphColour(char g) {
  switch (g) {
    case 'C':
      return "51";  // the convoy: cyan
    case 'X':
      return "196";  // intruders: red
    case '.':
      return "226";  // the plan: yellow
    case 'G':
      return "201";
    default:
      return "231";  // scouts: white
  }
}

struct Pixel {
  int colour = 16;
  bool known = false, obstacle = false;
};

// The map pixel (px, py) of the window: the cells it covers, any known one winning.
Pixel sample(const MapView& v, const MapCamera& cam, int px, int py, int cols, int rows2) {
  const int x0 = static_cast<int>(std::floor(cam.cx)) + (px - cols / 2) * cam.scale;
  const int y0 = static_cast<int>(std::floor(cam.cy)) + (py - rows2 / 2) * cam.scale;
  Pixel p;
  bool inside = false, known = false;
  std::uint8_t value = 255, known_value = 255;
  for (int y = y0; y < y0 + cam.scale; ++y)
    for (int x = x0; x < x0 + cam.scale; ++x) {
      if (x < 0 || y < 0 || x >= v.width || y >= v.height) continue;
      const auto i = static_cast<std::size_t>(y) * static_cast<std::size_t>(v.width) + static_cast<std::size_t>(x);
      const std::uint8_t c = i < v.terrain.size() ? v.terrain[i] : 255;
      if (!inside || c == 0) value = c;
      inside = true;
      if (i < v.known.size() && v.known[i] && (!known || c == 0)) known_value = c, known = true;
    }
  if (!inside) return p;
  p.known = known;
  p.obstacle = known && known_value == 0;
  p.colour = colourOf(known ? known_value : value, known, !v.terrain.empty());
  return p;
}

}  // namespace

MapCamera fitCamera(const MapView& v, int cols, int rows) {
  MapCamera c;
  c.cx = v.width / 2.0;
  c.cy = v.height / 2.0;
  const int sx = cols > 0 ? (v.width + cols - 1) / cols : 1;
  const int sy = rows > 0 ? (v.height + 2 * rows - 1) / (2 * rows) : 1;
  c.scale = std::max({1, sx, sy});
  return c;
}

std::vector<std::string> renderMap(const MapView& v, const MapCamera& cam, int cols, int rows, bool colour) {
  const int rows2 = 2 * rows;  // two map pixels per character row
  std::vector<Pixel> px(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows2));
  for (int y = 0; y < rows2; ++y)
    for (int x = 0; x < cols; ++x) px[static_cast<std::size_t>(y * cols + x)] = sample(v, cam, x, y, cols, rows2);
  // Overlays land on the character holding their pixel; later ones win: plan, goal, intruders, robots.
  std::vector<std::string> text(static_cast<std::size_t>(rows), std::string(static_cast<std::size_t>(cols), '\0'));
  auto put = [&](double wx, double wy, const std::string& s) {
    const int x = static_cast<int>(std::floor((wx - std::floor(cam.cx)) / cam.scale)) + cols / 2;
    const int y = (static_cast<int>(std::floor((wy - std::floor(cam.cy)) / cam.scale)) + rows2 / 2) / 2;
    for (std::size_t k = 0; k < s.size(); ++k)
      if (y >= 0 && y < rows && x + static_cast<int>(k) >= 0 && x + static_cast<int>(k) < cols)
        text[static_cast<std::size_t>(y)][static_cast<std::size_t>(x) + k] = s[k];
  };
  for (const auto& [x, y] : v.plan) put(x, y, ".");
  if (v.goal.first >= 0) put(v.goal.first, v.goal.second, "G");
  for (const auto& [x, y] : v.intruders) put(x, y, "X");
  for (const auto& r : v.robots)
    if (!r.convoy) put(r.x, r.y, std::to_string(r.id));
  for (const auto& r : v.robots)
    if (r.convoy) put(r.x, r.y, "C");
  std::vector<std::string> out;
  for (int row = 0; row < rows; ++row) {
    std::string line;
    for (int x = 0; x < cols; ++x) {
      const auto& top = px[static_cast<std::size_t>((2 * row) * cols + x)];
      const auto& bottom = px[static_cast<std::size_t>((2 * row + 1) * cols + x)];
      const char g = text[static_cast<std::size_t>(row)][static_cast<std::size_t>(x)];
      if (!colour) {
        // ASCII: '#' a known obstacle, ':' known free terrain, ' ' unknown.
        const char c = (top.obstacle || bottom.obstacle) ? '#' : ((top.known || bottom.known) ? ':' : ' ');
        line += g ? g : c;
        continue;
      }
      line += "\x1b[38;5;" + std::to_string(top.colour) + ";48;5;" + std::to_string(bottom.colour) + "m";
      if (g)  // a glyph: bold, in its own colour, on the lower pixel's colour
        line += std::string("\x1b[1;38;5;") + glyphColour(g) + "m" + g + "\x1b[22m";
      else
        line += "\u2580";  // upper half block: fg = top pixel, bg = bottom pixel
    }
    if (colour) line += "\x1b[0m";
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace escort::tools::spy
