#include "viewer/overlays.h"

#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>

#include "io/config.h"
#include "viewer/controls.h"

namespace scout::viewer {
namespace {

/// The element names declared EMPTY with a trailing V in Scout's DTD: the <default> overlays.
std::set<std::string> dtd_overlay_names() {
  const std::string dtd(io::config_dtd());
  const std::regex decl(R"(<!ELEMENT\s+(\w+)V\s+EMPTY>)");
  std::set<std::string> out;
  for (auto it = std::sregex_iterator(dtd.begin(), dtd.end(), decl); it != std::sregex_iterator();
       ++it)
    out.insert((*it)[1].str());
  return out;
}

TEST(Overlays, EveryDtdOverlayIsKnownAndEveryOverlayButGraphIsInTheDtd) {
  const std::set<std::string> dtd = dtd_overlay_names();
  EXPECT_EQ(dtd.size(), 16u);
  for (const std::string& n : dtd) {
    const auto o = find_overlay(n + "V");
    ASSERT_TRUE(o) << n;
    EXPECT_EQ(info(*o).name, n);
  }
  for (const OverlayInfo& i : overlay_table()) {
    if (i.overlay != Overlay::graph) {
      EXPECT_TRUE(dtd.count(std::string(i.name))) << i.name;
    }
  }
  EXPECT_FALSE(dtd.count("graph"));
}

TEST(Overlays, TableIsInEnumOrderWithDistinctKeysThatNoControlUses) {
  std::set<char> keys;
  for (std::size_t k = 0; k < overlay_table().size(); ++k) {
    const OverlayInfo& i = overlay_table()[k];
    EXPECT_EQ(static_cast<std::size_t>(i.overlay), k);
    EXPECT_TRUE(keys.insert(i.key).second) << i.key;
    EXPECT_EQ(overlay_for_key(i.key), i.overlay);
    const auto b = binding_for_key(i.key);
    ASSERT_TRUE(b);
    EXPECT_EQ(b->action, Action::toggle_overlay);
    EXPECT_EQ(b->overlay, i.overlay);
  }
  EXPECT_EQ(overlay_table().size(), static_cast<std::size_t>(kOverlayCount));
}

TEST(OverlaySet, FromConfigTakesTheElementNamesAndTheGraph) {
  const std::vector<std::string> names = {"robotV", "lidarV", "gridV", "quadrantsV"};
  const OverlaySet s = OverlaySet::from_config(names);
  for (const OverlayInfo& i : overlay_table()) {
    const bool expected = i.overlay == Overlay::robot || i.overlay == Overlay::lidar ||
                          i.overlay == Overlay::grid || i.overlay == Overlay::quadrants ||
                          i.overlay == Overlay::graph;
    EXPECT_EQ(s.on(i.overlay), expected) << i.name;
  }
  EXPECT_FALSE(OverlaySet::from_config(names, false).on(Overlay::graph));
}

TEST(OverlaySet, ToggleFlipsOneOverlay) {
  OverlaySet s;
  s.toggle(Overlay::path);
  EXPECT_TRUE(s.on(Overlay::path));
  EXPECT_FALSE(s.on(Overlay::robot));
  s.toggle(Overlay::path);
  EXPECT_EQ(s, OverlaySet{});
}

TEST(OverlaySet, ParseListsAllAndNone) {
  std::string bad;
  const auto s = OverlaySet::parse("robot,obstaclesV,graph", bad);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->on(Overlay::robot));
  EXPECT_TRUE(s->on(Overlay::obstacles));
  EXPECT_TRUE(s->on(Overlay::graph));
  EXPECT_FALSE(s->on(Overlay::lidar));
  EXPECT_EQ(OverlaySet::parse("all", bad), OverlaySet::all());
  EXPECT_EQ(OverlaySet::parse("none", bad), OverlaySet{});
  EXPECT_FALSE(OverlaySet::parse("robot,lasers", bad));
  EXPECT_EQ(bad, "lasers");
  EXPECT_FALSE(OverlaySet::parse("robot,", bad));
  EXPECT_EQ(bad, "");
}

}  // namespace
}  // namespace scout::viewer
