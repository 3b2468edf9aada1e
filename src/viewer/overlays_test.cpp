#include "viewer/overlays.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <set>
#include <string>

#include "core/strategy/strategy.h"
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

TEST(Overlays, EveryDtdOverlayIsKnownAndEveryOverlayButTheViewersOwnIsInTheDtd) {
  const std::set<std::string> dtd = dtd_overlay_names();
  EXPECT_EQ(dtd.size(), 19u);
  for (const std::string& n : dtd) {
    const auto o = find_overlay(n + "V");
    ASSERT_TRUE(o) << n;
    EXPECT_EQ(info(*o).name, n);
  }
  const std::set<std::string> own = {"graph", "truth", "title", "legend"};
  for (const OverlayInfo& i : overlay_table()) {
    EXPECT_EQ(viewer_only(i.overlay), own.count(i.name) == 1) << i.name;
    EXPECT_EQ(dtd.count(std::string(i.name)), own.count(i.name) == 1 ? 0u : 1u) << i.name;
  }
}

TEST(Overlays, TableHasDistinctOverlaysNamesAndKeysThatNoControlUses) {
  std::set<char> keys;
  std::set<int> ids;
  std::set<std::string> names;
  for (const OverlayInfo& i : overlay_table()) {
    EXPECT_TRUE(ids.insert(static_cast<int>(i.overlay)).second) << i.name;
    EXPECT_TRUE(names.insert(i.name).second) << i.name;
    EXPECT_TRUE(keys.insert(i.key).second) << i.key;
    EXPECT_TRUE(i.key >= 'A' && i.key <= 'Z') << i.key;
    EXPECT_EQ(&info(i.overlay), &i);
    EXPECT_EQ(find_overlay(i.name), i.overlay);
    EXPECT_EQ(overlay_for_key(i.key), i.overlay);
    const auto b = binding_for_key(i.key);
    ASSERT_TRUE(b);
    EXPECT_EQ(b->action, Action::toggle_overlay);
    EXPECT_EQ(b->overlay, i.overlay);
  }
  // The viewer's own and the registry's tracker, quadrants, seek and frontier's two.
  EXPECT_EQ(overlay_table().size(), static_cast<std::size_t>(kStrategyOverlays) + 5u);
  EXPECT_EQ(overlay_table().back().overlay, Overlay::graph);
}

TEST(Overlays, EveryRegisteredStrategyLayerIsAnOverlayADefaultElementAndInTheHelp) {
  const std::set<std::string> dtd = dtd_overlay_names();
  std::string help = ",";  // the help's list, each name between commas
  help += overlay_names();
  help += ',';
  std::size_t layers = 0;
  for (const StrategyInfo& s : strategies()) {
    for (const DrawLayer& l : s.layers) {
      SCOPED_TRACE(s.name + " " + l.name);
      ++layers;
      const auto o = find_overlay(l.name);
      ASSERT_TRUE(o);
      EXPECT_GE(static_cast<int>(*o), kStrategyOverlays);
      EXPECT_EQ(info(*o).label, l.label);
      EXPECT_EQ(info(*o).key, l.key);
      EXPECT_TRUE(dtd.count(l.name));
      std::string item = ",";
      item += l.name;
      item += ',';
      EXPECT_NE(help.find(item), std::string::npos) << help;
      const std::vector<std::string> element = {l.name + "V"};
      EXPECT_TRUE(OverlaySet::from_config(element).on(*o));
    }
  }
  EXPECT_EQ(layers, 7u);  // tracker; quadrants and seek for each quadrant strategy; frontier's 2
  // The <default> content model: the viewer's overlays, the strategies' layers, debugV.
  const std::string text(io::config_dtd());
  const std::string model = text.substr(text.find("<!ELEMENT default ("));
  std::vector<std::size_t> at;
  for (const char* n : {"verticesV?", "trackerV?", "quadrantsV?", "seekV?", "debugV?"})
    at.push_back(model.find(n));
  EXPECT_TRUE(std::is_sorted(at.begin(), at.end()));
  EXPECT_LT(at.back(), model.find(")>"));
}

TEST(OverlaySet, FromConfigTakesTheElementNamesTheGraphTitleAndLegend) {
  const std::vector<std::string> names = {"robotV", "lidarV", "gridV", "quadrantsV"};
  const OverlaySet s = OverlaySet::from_config(names);
  for (const OverlayInfo& i : overlay_table()) {
    const bool expected = i.overlay == Overlay::robot || i.overlay == Overlay::lidar ||
                          i.overlay == Overlay::grid || i.name == "quadrants" ||
                          i.overlay == Overlay::graph || i.overlay == Overlay::title ||
                          i.overlay == Overlay::legend;
    EXPECT_EQ(s.on(i.overlay), expected) << i.name;
  }
  const OverlaySet bare = OverlaySet::from_config(names, false);
  EXPECT_FALSE(bare.on(Overlay::graph) || bare.on(Overlay::title) || bare.on(Overlay::legend));
  EXPECT_FALSE(s.on(Overlay::truth));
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
