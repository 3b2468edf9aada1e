#include "viewer/annotations.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/strategy/strategy.h"
#include "viewer/canvas.h"

namespace scout::viewer {
namespace {

TEST(TitleStrip, NamesConfigStrategySeedTestAndTime) {
  EXPECT_EQ(title_text({"configs/example.xml", "wall-following", 7, 3, 12.345}),
            "configs/example.xml  |  wall-following  |  seed 7  |  test 3  |  t = 12.3 s");
  EXPECT_EQ(title_text({"replay of t.jsonl", "random-walk", 18446744073709551615u, 0, 0}),
            "replay of t.jsonl  |  random-walk  |  seed 18446744073709551615  |  test 0  |  "
            "t = 0.0 s");
}

TEST(ScaleBar, IsTheLongestOneTwoOrFiveTimesAPowerOfTenThatFits) {
  // Hand-computed: 40 px a unit, 120 px at most → 3 units fit → 2 units, 80 px.
  auto b = scale_bar(40, 120);
  ASSERT_TRUE(b);
  EXPECT_DOUBLE_EQ(b->units, 2);
  EXPECT_DOUBLE_EQ(b->pixels, 80);
  b = scale_bar(24, 120);  // exactly 5 units fit
  ASSERT_TRUE(b);
  EXPECT_DOUBLE_EQ(b->units, 5);
  EXPECT_DOUBLE_EQ(b->pixels, 120);
  b = scale_bar(1000, 120);  // 0.12 units fit → 0.1
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->units, 0.1, 1e-15);
  b = scale_bar(1, 120);  // 120 units fit → 100
  ASSERT_TRUE(b);
  EXPECT_DOUBLE_EQ(b->units, 100);
  b = scale_bar(12, 120);  // exactly 10 units
  ASSERT_TRUE(b);
  EXPECT_DOUBLE_EQ(b->units, 10);
  EXPECT_FALSE(scale_bar(0, 120));
  EXPECT_FALSE(scale_bar(10, 0));
  EXPECT_FALSE(scale_bar(INFINITY, 120));
  // Every bar of a sweep of scales fits and is more than 0.4 of the room (5 → 2 is the worst).
  for (double ppu = 0.37; ppu < 5000; ppu *= 1.13) {
    b = scale_bar(ppu, 120);
    ASSERT_TRUE(b);
    EXPECT_LE(b->pixels, 120 * (1 + 1e-9));
    EXPECT_GT(b->pixels, 120 * 0.4 - 1e-9);
  }
  EXPECT_EQ(scale_label(1), "1 unit");
  EXPECT_EQ(scale_label(0.5), "0.5 units");
  EXPECT_EQ(scale_label(20), "20 units");
}

TEST(Annotations, ArePlacedOffTheRobotThenOffThePanels) {
  const std::vector<PixelRect> c = {{0, 0, 100, 20}, {0, 80, 100, 20}, {200, 0, 50, 50}};
  const PixelRect far{500, 500, 10, 10};
  EXPECT_EQ(place_annotation(c, far, {}), c[0]);
  const PixelRect on_first{40, 5, 10, 10};
  EXPECT_EQ(place_annotation(c, on_first, {}), c[1]);
  const std::vector<PixelRect> panel = {{0, 70, 300, 40}};  // covers the second
  EXPECT_EQ(place_annotation(c, on_first, panel), c[2]);
  const std::vector<PixelRect> everywhere = {{0, 0, 400, 400}};
  EXPECT_EQ(place_annotation(c, on_first, everywhere), c[1]);  // off the robot wins
  // Covered anyway: the one covering least of the panels (c[2]: 10 × 50 of 50 × 50).
  const std::vector<PixelRect> mostly = {{0, 0, 210, 400}};
  EXPECT_EQ(place_annotation(c, on_first, mostly), c[2]);
  const PixelRect huge{-10, -10, 1000, 1000};
  EXPECT_FALSE(place_annotation(c, huge, {}));
}

TEST(Annotations, CandidatesAreTheViewportsTopAndBottomAndTheWindowsCorners) {
  const auto t = title_candidates({100, 0, 600, 600}, 200, 20, 6);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0], (PixelRect{300, 6, 200, 20}));
  EXPECT_EQ(t[1], (PixelRect{300, 574, 200, 20}));
  const auto l = legend_candidates(800, 600, 100, 50, 6);
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0], (PixelRect{694, 544, 100, 50}));
  EXPECT_EQ(l[1], (PixelRect{694, 6, 100, 50}));
  EXPECT_EQ(l[2], (PixelRect{6, 6, 100, 50}));
  EXPECT_EQ(l[3], (PixelRect{6, 544, 100, 50}));
}

TEST(Legend, ListsTheColoursOfTheOverlaysShown) {
  EXPECT_TRUE(legend_entries(OverlaySet{}).empty());
  OverlaySet on;
  on.set(Overlay::robot, true);
  on.set(Overlay::beacons, true);
  on.set(Overlay::grid, true);
  on.set(Overlay::graph, true);  // a panel: no legend line
  const auto e = legend_entries(on);
  ASSERT_EQ(e.size(), 5u);
  EXPECT_EQ(e[0].label, "true pose");
  EXPECT_EQ(e[0].colour, palette::kRobot);
  EXPECT_EQ(e[0].swatch, Swatch::fill);
  EXPECT_EQ(e[1].label, "believed pose");
  EXPECT_EQ(e[1].colour, palette::kBelief);
  EXPECT_EQ(e[1].swatch, Swatch::outline);
  EXPECT_EQ(e[2].colour, palette::kBeacon);
  EXPECT_EQ(e[3].colour, probability_shade(0.25));
  EXPECT_EQ(e[4].colour, probability_shade(1.0));
  // Every overlay that draws in the world has at least one line, each label distinct; a
  // strategy layer only when the running strategy has it.
  const auto layers = strategy_layers();
  const auto all = legend_entries(OverlaySet::all(), layers);
  std::vector<std::string> labels;
  for (const LegendEntry& x : all) labels.push_back(x.label);
  std::sort(labels.begin(), labels.end());
  EXPECT_EQ(std::adjacent_find(labels.begin(), labels.end()), labels.end());
  for (const OverlayInfo& o : overlay_table()) {
    if (o.overlay == Overlay::debug || o.overlay == Overlay::graph || o.overlay == Overlay::title ||
        o.overlay == Overlay::legend)
      continue;
    OverlaySet one;
    one.set(o.overlay, true);
    EXPECT_FALSE(legend_entries(one, layers).empty()) << o.name;
    const bool own = static_cast<int>(o.overlay) < kStrategyOverlays;
    EXPECT_EQ(legend_entries(one).empty(), !own) << o.name;
  }
}

}  // namespace
}  // namespace scout::viewer
