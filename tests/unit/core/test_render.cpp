#include <gtest/gtest.h>

#include "escort/core/map_generator.hpp"
#include "escort/core/render.hpp"

using namespace escort;

TEST(Render, marksStartAndGoal) {
  const auto m = generateMap({});
  const auto rgb = renderMap(m);
  ASSERT_EQ(rgb.width(), m.width());
  EXPECT_EQ(rgb[m.start], 0x1FA83Cu);
  EXPECT_EQ(rgb[m.goal], 0xD42A2Au);
}

TEST(Render, missionPictureDrawsTheConvoyBlue) {
  Config c;
  c.set("mission.scouts=2");
  MissionRunner mission(c);
  for (int t = 0; t < 20; ++t) mission.step();
  const auto pic = pictureOf(mission);
  const auto rgb = renderMission(pic);
  EXPECT_EQ(rgb[cellAt(pic.convoy.x, pic.convoy.y)], 0x1E5AE6u);
}

TEST(Render, panelsAreFourMapsSideBySideWithTheRobotsOnTheFirstTwo) {
  Config c;
  c.set("mission.scouts=3");
  c.set("planner.danger_model=paper");
  MissionRunner mission(c);
  for (int t = 0; t < 120; ++t) mission.step();
  const auto pic = pictureOf(mission);
  const auto rgb = renderPanels(pic);
  const PanelLayout l{250, 1000};
  ASSERT_EQ(rgb.width(), l.width());
  ASSERT_EQ(rgb.height(), l.height());
  auto at = [&](int panel, double x, double y) {
    const Cell o = l.origin(panel), cell = cellAt(x, y);
    return rgb(o.x + cell.x, o.y + cell.y);
  };
  for (int k = 0; k < 2; ++k) EXPECT_EQ(at(k, pic.convoy.x, pic.convoy.y), kConvoyColour) << "panel " << k;
  for (const auto& s : pic.scouts) EXPECT_EQ(at(0, s.pose.x, s.pose.y), kScoutColour);
  // (b): ground nobody sensed is flat; (c): white far from every intruder in view, red on one.
  EXPECT_EQ(at(1, 5, 990), kUnsensedColour);
  const auto in_view = pic.belief->intrudersInView(pic.tick);
  for (const auto& v : in_view) EXPECT_EQ(at(2, v.x + 0.5, v.y + 0.5), kIntruderColour);
  if (in_view.empty()) {
    EXPECT_EQ(at(2, 5, 990), 0xFFFFFFu);
  }
  // (d): the planner's danger as grey, on sensed ground.
  const auto i = pic.belief->costs().index(cellAt(pic.convoy.x + 6, pic.convoy.y));
  const int g = 255 - pic.belief->costs().get(i).danger;
  EXPECT_EQ(at(3, pic.convoy.x + 6, pic.convoy.y), static_cast<std::uint32_t>((g << 16) | (g << 8) | g));
}
