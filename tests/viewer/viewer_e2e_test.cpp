// The viewer end to end: `scout view --at T --screenshot FILE` under a private Xvfb server (Mesa
// llvmpipe gives an OpenGL 3.3 core context), its pixels checked against the world geometry and a
// headless run's pose through the same world→pixel map. Without Xvfb the GL tests skip, unless
// SCOUT_REQUIRE_GL is set (scripts/test sets it), when they fail instead.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <stb_image.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/random/rng.h"
#include "core/sim/simulation.h"
#include "core/truth/truth_grid.h"
#include "io/config.h"
#include "support.h"
#include "viewer/canvas.h"
#include "viewer/view_math.h"

namespace scout::viewer {
namespace {

using testing::run_scout;
using testing::source_path;
using testing::TempDir;

bool gl_required() {
  const char* r = std::getenv("SCOUT_REQUIRE_GL");
  return r && *r && std::string(r) != "0";
}

std::string find_xvfb() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::filesystem::path p = std::filesystem::path(dirs.substr(start, end - start)) / "Xvfb";
    if (::access(p.c_str(), X_OK) == 0) return p.string();
    start = end + 1;
  }
  return "";
}

/// A private X server for this test process: Xvfb picks a free display and reports it on a
/// pipe (-displayfd) once it accepts connections; DISPLAY then names it for the scout children.
class Xvfb {
 public:
  Xvfb() {
    const std::string xvfb = find_xvfb();
    if (xvfb.empty()) {
      error_ = "no Xvfb on PATH (scripts/setup installs xvfb)";
      return;
    }
    int fds[2];
    if (::pipe(fds) != 0) {
      error_ = "pipe failed";
      return;
    }
    pid_ = ::fork();
    if (pid_ == 0) {
      ::close(fds[0]);
      const std::string fd = std::to_string(fds[1]);
      ::execl(xvfb.c_str(), "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x1024x24",
              "-nolisten", "tcp", "-noreset", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(fds[1]);
    std::string number;
    pollfd p{fds[0], POLLIN, 0};
    char c = 0;
    while (::poll(&p, 1, 30000) > 0 && ::read(fds[0], &c, 1) == 1 && c != '\n') number += c;
    ::close(fds[0]);
    if (number.empty()) {
      error_ = "Xvfb did not report a display";
      return;
    }
    display_ = ":" + number;
    ::setenv("DISPLAY", display_.c_str(), 1);
  }
  ~Xvfb() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
    ::unsetenv("DISPLAY");
  }
  Xvfb(const Xvfb&) = delete;
  Xvfb& operator=(const Xvfb&) = delete;
  bool ok() const { return !display_.empty(); }
  const std::string& error() const { return error_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
  std::string error_;
};

/// A decoded RGB image.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  Rgba at(int x, int y) const {
    const std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
    return {p[0], p[1], p[2], 255};
  }
};

Image load_png(const std::string& path) {
  Image img;
  int channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &img.width, &img.height, &channels, 3);
  if (!data) return img;
  img.rgb.assign(data, data + static_cast<std::size_t>(img.width) * img.height * 3);
  stbi_image_free(data);
  return img;
}

bool close_to(Rgba a, Rgba b) {
  return std::abs(a.r - b.r) <= 3 && std::abs(a.g - b.g) <= 3 && std::abs(a.b - b.b) <= 3;
}

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a, ap = p - a;
  const double len2 = ab.x * ab.x + ab.y * ab.y;
  const double t = len2 > 0 ? std::clamp((ap.x * ab.x + ap.y * ab.y) / len2, 0.0, 1.0) : 0.0;
  const Vec2 q = a + t * ab;
  return std::hypot(p.x - q.x, p.y - q.y);
}

double boundary_distance(std::span<const Vec2> polygon, Vec2 p) {
  double d = INFINITY;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    d = std::min(d, segment_distance(p, polygon[i], polygon[(i + 1) % polygon.size()]));
  return d;
}

/// The headless run of test 0 after `seconds`, as the viewer's --at stops it.
struct Headless {
  io::Config config;
  std::shared_ptr<const Environment> env;
  std::unique_ptr<Simulation> sim;
  Headless(const std::string& path, double seconds) : config(io::load_config(path)) {
    const auto spec = std::make_shared<const ScenarioSpec>(config.scenario);
    env = build_environment(spec->environment);
    sim = std::make_unique<Simulation>(
        spec, env, test_seed(spec->base_seed, spec->environment.name, spec->strategy, 0));
    const auto steps = static_cast<std::uint64_t>(std::llround(seconds * spec->step_rate));
    while (sim->metrics().steps < steps && !sim->finished()) sim->step();
  }
};

class ViewerE2E : public ::testing::Test {
 protected:
  void SetUp() override {
    xvfb_ = std::make_unique<Xvfb>();
    if (!xvfb_->ok()) {
      if (gl_required()) FAIL() << "SCOUT_REQUIRE_GL is set but " << xvfb_->error();
      GTEST_SKIP() << "viewer tests skipped: " << xvfb_->error();
    }
    // Under AddressSanitizer, GLX and Mesa's driver leak at exit from a library they unload
    // (even a bare glfwInit/glfwCreateWindow/glfwTerminate does), so the leak report has no
    // names a suppression could match. The scout children started here run without the leak
    // check; address and undefined-behaviour checks stay on. This process keeps its own.
    const char* asan = std::getenv("ASAN_OPTIONS");
    ::setenv("ASAN_OPTIONS", (std::string(asan ? asan : "") + ":detect_leaks=0").c_str(), 1);
  }

  /// Runs scout view to `seconds` with `overlays`, returning the screenshot (empty on failure,
  /// or skips when the viewer reports no GL and GL is not required).
  Image shoot(const std::string& config, double seconds, const std::string& overlays) {
    const std::string png = dir_.file("shot" + std::to_string(shots_++) + ".png");
    char at[32];
    std::snprintf(at, sizeof at, "%.17g", seconds);
    const auto o =
        run_scout({"view", config, "--at", at, "--screenshot", png, "--overlays", overlays});
    if (o.exit_code != 0 && !gl_required() &&
        (o.err.find("no OpenGL") != std::string::npos ||
         o.err.find("no display") != std::string::npos)) {
      skipped_ = true;
      return {};
    }
    EXPECT_EQ(o.exit_code, 0) << o.err;
    EXPECT_NE(o.out.find("real time"), std::string::npos) << o.out;
    return load_png(png);
  }

  std::unique_ptr<Xvfb> xvfb_;
  TempDir dir_;
  int shots_ = 0;
  bool skipped_ = false;
};

/// Checks every point of a 0.25-unit lattice over the world whose class is unambiguous (at least
/// `margin` pixels from every boundary drawn): inside the robot → robot colour; inside a beacon
/// → beacon colour; inside another obstacle → obstacle colour; elsewhere → background. Returns
/// how many points of each class were checked.
struct Counts {
  int robot = 0, beacon = 0, obstacle = 0, background = 0;
};
Counts check_pixels(const Image& img, const Headless& h, bool robot_on) {
  Counts n;
  const double W = h.env->width(), H = h.env->height();
  const WorldToPixel map(fit_aspect(img.width, img.height, W, H), W, H);
  const double margin = 3.0 / map.scale();
  const RobotParams& r = h.config.scenario.robot;
  const auto body = footprint(h.sim->pose(), r.width, r.height);
  const auto believed = footprint(h.sim->behaviour().belief(), r.width, r.height);
  const std::size_t configured = h.env->configured_obstacles();
  for (double y = 0.125; y < H; y += 0.25) {
    for (double x = 0.125; x < W; x += 0.25) {
      const Vec2 p{x, y};
      // Robot overlay lines (front edge, believed outline) and obstacle edges are avoided.
      bool ambiguous = boundary_distance(body, p) < margin ||
                       (robot_on && boundary_distance(believed, p) < margin);
      int inside = -1;
      for (std::size_t k = 0; k < configured && !ambiguous; ++k) {
        const auto& poly = h.env->obstacles()[k].vertices;
        if (boundary_distance(poly, p) < margin)
          ambiguous = true;
        else if (strictly_inside(poly, p))
          inside = static_cast<int>(k);
      }
      if (ambiguous) continue;
      const Vec2 px = map.to_pixel(p);
      const Rgba got =
          img.at(static_cast<int>(std::floor(px.x)), static_cast<int>(std::floor(px.y)));
      Rgba want = palette::kBackground;
      int* counter = &n.background;
      if (robot_on && strictly_inside(body, p)) {
        want = palette::kRobot;
        counter = &n.robot;
      } else if (inside >= 0) {
        const bool beacon = h.env->obstacles()[static_cast<std::size_t>(inside)].beacon;
        want = beacon ? palette::kBeacon : palette::kObstacle;
        counter = beacon ? &n.beacon : &n.obstacle;
      }
      EXPECT_TRUE(close_to(got, want))
          << "world (" << x << ", " << y << ") pixel (" << px.x << ", " << px.y << "): got "
          << int(got.r) << "," << int(got.g) << "," << int(got.b) << " want " << int(want.r) << ","
          << int(want.g) << "," << int(want.b);
      ++*counter;
      if (::testing::Test::HasFailure()) return n;
    }
  }
  return n;
}

TEST_F(ViewerE2E, ScreenshotShowsObstaclesAndRobotWhereTheSimulationSaysTheyAre) {
  const std::string config = source_path("configs/example.xml");
  const Image img = shoot(config, 7.5, "robot,obstacles,beacons");
  if (skipped_) GTEST_SKIP() << "no OpenGL 3.3 context";
  const Headless h(config, 7.5);
  ASSERT_EQ(img.width, h.config.display.width);
  ASSERT_EQ(img.height, h.config.display.height);
  const Counts n = check_pixels(img, h, true);
  EXPECT_GT(n.robot, 10);
  EXPECT_GT(n.beacon, 100);
  EXPECT_GT(n.obstacle, 500);
  EXPECT_GT(n.background, 10000);
}

TEST_F(ViewerE2E, AMapIsDrawnRightSideUpInItsOwnFrame) {
  // The frame map (tests/support.h): origin (−10, −10), two obstacle pixels whose world squares
  // are computed here from the image layout. Every point of a lattice at least 3 screen pixels
  // from their edges shows the obstacle colour inside them and the background elsewhere, through
  // the viewer's world→pixel map from the map's origin: a map drawn upside down, mirrored or at
  // (0, 0) fails.
  const std::string config = testing::write_frame_map(dir_);
  const Image img = shoot(config, 1, "obstacles");
  if (skipped_) GTEST_SKIP() << "no OpenGL 3.3 context";
  ASSERT_EQ(img.width, 400);
  ASSERT_EQ(img.height, 400);
  const WorldToPixel map(fit_aspect(img.width, img.height, 20, 20), 20, 20, Camera{}, {-10, -10});
  const std::vector<std::array<Vec2, 2>> squares = {{Vec2{-7, 9}, Vec2{-6, 10}},
                                                    {Vec2{5, -3}, Vec2{6, -2}}};
  const double margin = 3.0 / map.scale();
  std::array<int, 2> inside = {0, 0};
  int outside = 0;
  for (double y = -9.95; y < 10; y += 0.1) {
    for (double x = -9.95; x < 10; x += 0.1) {
      int in = -1;
      bool near_edge = false;
      for (std::size_t k = 0; k < squares.size(); ++k) {
        const auto& [lo, hi] = squares[k];
        const bool in_grown =
            x > lo.x - margin && x < hi.x + margin && y > lo.y - margin && y < hi.y + margin;
        const bool in_shrunk =
            x > lo.x + margin && x < hi.x - margin && y > lo.y + margin && y < hi.y - margin;
        if (in_shrunk) in = static_cast<int>(k);
        near_edge |= in_grown && !in_shrunk;
      }
      if (near_edge) continue;
      const Vec2 px = map.to_pixel({x, y});
      const Rgba got =
          img.at(static_cast<int>(std::floor(px.x)), static_cast<int>(std::floor(px.y)));
      const Rgba want = in >= 0 ? palette::kObstacle : palette::kBackground;
      ASSERT_TRUE(close_to(got, want))
          << "world (" << x << ", " << y << ") pixel (" << px.x << ", " << px.y << "): got "
          << int(got.r) << "," << int(got.g) << "," << int(got.b);
      ++(in >= 0 ? inside[static_cast<std::size_t>(in)] : outside);
    }
  }
  // Each square's 0.7-unit core holds 7 × 7 lattice points.
  EXPECT_EQ(inside[0], 49);
  EXPECT_EQ(inside[1], 49);
  EXPECT_GT(outside, 30000);
}

TEST_F(ViewerE2E, TogglingAnOverlayOffChangesTheImageOnlyWhereItWas) {
  const std::string config = source_path("configs/example.xml");
  const Image on = shoot(config, 4, "robot,obstacles,beacons");
  if (skipped_) GTEST_SKIP() << "no OpenGL 3.3 context";
  const Image off = shoot(config, 4, "obstacles,beacons");
  ASSERT_EQ(on.width, off.width);
  ASSERT_EQ(on.height, off.height);
  const Headless h(config, 4);
  const Counts n = check_pixels(off, h, false);
  EXPECT_GT(n.background, 10000);
  // The images differ, and only within the robot's bounding box (plus the line widths).
  const double W = h.env->width(), Hh = h.env->height();
  const WorldToPixel map(fit_aspect(on.width, on.height, W, Hh), W, Hh);
  const RobotParams& r = h.config.scenario.robot;
  Aabb box = bounds_of(footprint(h.sim->pose(), r.width, r.height));
  const Aabb belief = bounds_of(footprint(h.sim->behaviour().belief(), r.width, r.height));
  box = {{std::min(box.min.x, belief.min.x), std::min(box.min.y, belief.min.y)},
         {std::max(box.max.x, belief.max.x), std::max(box.max.y, belief.max.y)}};
  const Vec2 lo = map.to_pixel({box.min.x, box.max.y}), hi = map.to_pixel({box.max.x, box.min.y});
  int differing = 0;
  for (int y = 0; y < on.height; ++y) {
    for (int x = 0; x < on.width; ++x) {
      if (on.at(x, y) == off.at(x, y)) continue;
      ++differing;
      ASSERT_TRUE(x >= lo.x - 3 && x <= hi.x + 3 && y >= lo.y - 3 && y <= hi.y + 3)
          << "pixel " << x << "," << y << " changed outside the robot";
    }
  }
  const double robot_pixels = r.width * r.height * map.scale() * map.scale();
  EXPECT_GT(differing, 0.8 * robot_pixels);
}

/// The pixel box of the robot (true and believed footprints) of a headless run, with `spare`
/// pixels around it.
PixelRect robot_pixels(const Headless& h, const Image& img, double spare) {
  const double W = h.env->width(), Hh = h.env->height();
  const WorldToPixel map(fit_aspect(img.width, img.height, W, Hh), W, Hh);
  const RobotParams& r = h.config.scenario.robot;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Pose& p : {h.sim->pose(), h.sim->behaviour().belief()}) {
    for (Vec2 v : footprint(p, r.width, r.height)) {
      const Vec2 q = map.to_pixel(v);
      x0 = std::min(x0, q.x), y0 = std::min(y0, q.y);
      x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
    }
  }
  return {x0 - spare, y0 - spare, x1 - x0 + 2 * spare, y1 - y0 + 2 * spare};
}

TEST_F(ViewerE2E, TitleStripAndLegendAppearToggleOffAndNeverCoverTheRobot) {
  // The robot starts where each annotation stands by default: under the title strip (top
  // centre) and under the legend (bottom right), then in an open corner.
  const std::string base = testing::read_file(source_path("configs/example.xml"));
  const std::string from = R"(<start><vertex x="5" y="5" angle="0"/></start>)";
  ASSERT_NE(base.find(from), std::string::npos);
  TempDir tmp;
  int case_index = 0;
  for (const char* start : {R"(x="25" y="48.8")", R"(x="47.5" y="1.5")", R"(x="5" y="5")"}) {
    std::string text = base;
    text.replace(text.find(from), from.size(),
                 std::string("<start><vertex ") + start + R"( angle="0"/></start>)");
    const std::string config = tmp.file("start" + std::to_string(case_index++) + ".xml");
    testing::write_file(config, text);
    const Image off = shoot(config, 0, "robot,obstacles,beacons");
    if (skipped_) GTEST_SKIP() << "no OpenGL 3.3 context";
    const Image on = shoot(config, 0, "robot,obstacles,beacons,title,legend");
    const Image title = shoot(config, 0, "robot,obstacles,beacons,title");
    ASSERT_EQ(on.width, off.width);
    ASSERT_EQ(on.height, off.height);
    const Headless h(config, 0);
    const PixelRect robot = robot_pixels(h, on, 2);
    // Toggled off, the robot and the world are as the pixel check wants them.
    const Counts n = check_pixels(off, h, true);
    EXPECT_GT(n.robot, 10) << start;
    // Toggled on: they add pixels (a box and its ink), and none of them on the robot.
    int differing = 0, ink = 0, title_only = 0;
    for (int y = 0; y < on.height; ++y) {
      for (int x = 0; x < on.width; ++x) {
        if (title.at(x, y) != off.at(x, y)) ++title_only;
        if (on.at(x, y) == off.at(x, y)) continue;
        ++differing;
        if (close_to(on.at(x, y), palette::kAnnotationText)) ++ink;
        ASSERT_FALSE(x >= robot.x && x < robot.x + robot.width && y >= robot.y &&
                     y < robot.y + robot.height)
            << start << ": pixel " << x << "," << y << " of an annotation covers the robot";
      }
    }
    // The title strip is at least 300 × 20 pixels, the legend (robot, obstacle, beacon and the
    // scale bar) at least 100 × 60; each holds text.
    EXPECT_GT(title_only, 300 * 20) << start;
    EXPECT_GT(differing, title_only + 100 * 60) << start;
    EXPECT_GT(ink, 300) << start;
  }
}

TEST_F(ViewerE2E, TruthOverlayShadesExactlyTheObservedCells) {
  // A 12 × 8 world with one box, truth cells of 0.5 (25 pixels in a 600 × 400 window).
  std::string text = testing::read_file(source_path("configs/example.xml"));
  const auto env0 = text.find("<environment width=\"50\"");
  const auto env1 = text.find("</environment>");
  ASSERT_NE(env1, std::string::npos);
  text.replace(env0, env1 + 14 - env0,
               R"(<environment width="12" height="8"><polygon><vertex x="4" y="2"/>)"
               R"(<vertex x="6" y="2"/><vertex x="6" y="6"/><vertex x="4" y="6"/>)"
               R"(</polygon></environment>)");
  const std::string start = R"(<vertex x="5" y="5" angle="0"/>)";
  text.replace(text.find(start), start.size(), R"(<vertex x="2" y="2" angle="90"/>)");
  text.replace(text.find("<tests>1</tests>"), 16, "<tests>1</tests><truthCell>0.5</truthCell>");
  const std::string display = R"(<display width="800" height="800">)";
  text.replace(text.find(display), display.size(), R"(<display width="600" height="400">)");
  TempDir tmp;
  const std::string config = tmp.file("small.xml");
  testing::write_file(config, text);
  const Image img = shoot(config, 20, "truth");
  if (skipped_) GTEST_SKIP() << "no OpenGL 3.3 context";
  const Headless h(config, 20);
  const TruthGrid& truth = h.sim->truth();
  ASSERT_GT(truth.observed_count(), 20u);
  ASSERT_LT(truth.observed_count(), truth.reachable_count());
  const WorldToPixel map(fit_aspect(img.width, img.height, 12, 8), 12, 8);
  // The shade blended over the background with its alpha, as the GL pipeline does.
  const Rgba c = palette::kTruthCell, bg = palette::kBackground;
  const auto blend = [&](std::uint8_t s, std::uint8_t d) {
    return static_cast<std::uint8_t>(std::lround((s * c.a + d * (255 - c.a)) / 255.0));
  };
  const Rgba shaded{blend(c.r, bg.r), blend(c.g, bg.g), blend(c.b, bg.b), 255};
  int observed = 0, other = 0;
  const Lattice& l = truth.lattice();
  for (int j = 0; j < l.rows; ++j) {
    for (int i = 0; i < l.columns; ++i) {
      const Vec2 px = map.to_pixel({l.edge_x(i) + l.cell / 2, l.edge_y(j) + l.cell / 2});
      const Rgba got =
          img.at(static_cast<int>(std::floor(px.x)), static_cast<int>(std::floor(px.y)));
      const bool seen = truth.observed(i, j);
      (seen ? observed : other) += 1;
      EXPECT_TRUE(close_to(got, seen ? shaded : bg))
          << "cell " << i << "," << j << (seen ? " observed" : " not observed") << ": got "
          << int(got.r) << "," << int(got.g) << "," << int(got.b);
    }
  }
  EXPECT_EQ(observed, static_cast<int>(truth.observed_count()));
  EXPECT_GT(other, 0);
}

TEST_F(ViewerE2E, ReplayOfATraceDrawsTheSamePixelsAsTheLiveRun) {
  const std::string config = source_path("configs/example.xml");
  const std::string trace = dir_.file("t.jsonl");
  const auto r = run_scout({"run", config, "--headless", "--runtime", "50", "--trace", trace});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string shown = "robot,obstacles,beacons,vertices,path,ellipses,lidar,detector";
  for (double t : {0.0, 17.5, 45.0}) {
    const Image live = shoot(config, t, shown);
    if (skipped_) GTEST_SKIP() << "no OpenGL 3.3 context";
    char at[32];
    std::snprintf(at, sizeof at, "%g", t);
    const std::string png = dir_.file("replay" + std::to_string(shots_++) + ".png");
    const auto o = run_scout(
        {"view", config, "--replay", trace, "--at", at, "--screenshot", png, "--overlays", shown});
    ASSERT_EQ(o.exit_code, 0) << o.err;
    const Image replay = load_png(png);
    ASSERT_EQ(replay.width, live.width);
    ASSERT_EQ(replay.height, live.height);
    int differing = 0;
    for (int y = 0; y < live.height; ++y)
      for (int x = 0; x < live.width; ++x) differing += live.at(x, y) != replay.at(x, y);
    EXPECT_EQ(differing, 0) << "at " << t << " s";
  }
}

TEST_F(ViewerE2E, TwoRecordingsOfASeedAreByteIdenticalFrames) {
  const std::string config = source_path("configs/example.xml");
  std::vector<std::vector<std::string>> runs;
  for (int k = 0; k < 2; ++k) {
    const std::string out = dir_.file("rec" + std::to_string(k));
    const auto o = run_scout(
        {"view", config, "--at", "2", "--record", out, "--fps", "5", "--overlays", "all"});
    if (o.exit_code != 0 && !gl_required() && o.err.find("no display") != std::string::npos)
      GTEST_SKIP() << "no display";
    ASSERT_EQ(o.exit_code, 0) << o.err;
    EXPECT_NE(o.out.find("record: 11 frames at 5 per simulated second"), std::string::npos)
        << o.out;
    std::vector<std::string> frames;
    for (int f = 0; f < 11; ++f) {
      char name[32];
      std::snprintf(name, sizeof name, "/frame-%06d.png", f);
      frames.push_back(testing::read_file(out + name));
      EXPECT_FALSE(frames.back().empty());
    }
    EXPECT_FALSE(std::filesystem::exists(out + "/frame-000011.png"));
    runs.push_back(frames);
  }
  for (int f = 0; f < 11; ++f) EXPECT_TRUE(runs[0][f] == runs[1][f]) << "frame " << f;
  EXPECT_FALSE(runs[0][0] == runs[0][10]);
  // Frame 7 is the world at 1.4 s: the screenshot of a run to that time shows the same.
  const std::string shown = "robot,obstacles,beacons,path,lidar";
  const std::string out = dir_.file("rec-world");
  ASSERT_EQ(
      run_scout({"view", config, "--at", "2", "--record", out, "--fps", "5", "--overlays", shown})
          .exit_code,
      0);
  const Image frame = load_png(out + "/frame-000007.png");
  const Image shot = shoot(config, 1.4, shown);
  ASSERT_EQ(frame.width, shot.width);
  int differing = 0;
  for (int y = 0; y < shot.height; ++y)
    for (int x = 0; x < shot.width; ++x) differing += frame.at(x, y) != shot.at(x, y);
  EXPECT_EQ(differing, 0);
}

TEST_F(ViewerE2E, RecordingAnMp4EncodesItWithFfmpeg) {
  const std::string config = source_path("configs/example.xml");
  if (system("command -v ffmpeg > /dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg not installed";
  const std::string mp4 = dir_.file("v.mp4");
  const auto o = run_scout({"view", config, "--at", "1", "--record", mp4});
  if (o.exit_code != 0 && !gl_required() && o.err.find("no display") != std::string::npos)
    GTEST_SKIP() << "no display";
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string video = testing::read_file(mp4);
  ASSERT_GT(video.size(), 1000u);
  EXPECT_EQ(video.substr(4, 4), "ftyp");  // an ISO media file's first box
  // Nothing left beside it: no partial file, no frames.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_.file("")),
                          std::filesystem::directory_iterator()),
            1);
}

TEST_F(ViewerE2E, WindowOfAnotherShapeIsLetterboxed) {
  TempDir tmp;
  std::string text = testing::read_file(source_path("configs/example.xml"));
  const std::string from = R"(<display width="800" height="800">)";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), R"(<display width="1000" height="600">)");
  const std::string config = tmp.file("wide.xml");
  testing::write_file(config, text);
  const Image img = shoot(config, 2, "robot,obstacles,beacons");
  if (skipped_) GTEST_SKIP() << "no OpenGL 3.3 context";
  ASSERT_EQ(img.width, 1000);
  ASSERT_EQ(img.height, 600);
  // A 50 × 50 world in 1000 × 600: 600 × 600 in the middle, 200-pixel bars each side.
  for (int y : {0, 300, 599}) {
    for (int x : {0, 150, 198, 801, 999}) EXPECT_TRUE(close_to(img.at(x, y), palette::kLetterbox));
  }
  const Headless h(config, 2);
  const Counts n = check_pixels(img, h, true);
  EXPECT_GT(n.obstacle, 500);
}

TEST_F(ViewerE2E, AHugeDisplayIsClampedToTheScreenWithOneLine) {
  TempDir tmp;
  std::string text = testing::read_file(source_path("configs/example.xml"));
  const std::string from = R"(<display width="800" height="800">)";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), R"(<display width="20000" height="10000">)");
  const std::string config = tmp.file("huge.xml");
  testing::write_file(config, text);
  const std::string png = tmp.file("huge.png");
  const auto o = run_scout({"view", config, "--at", "1", "--screenshot", png});
  if (o.exit_code != 0 && !gl_required() && o.err.find("no OpenGL") != std::string::npos) {
    GTEST_SKIP() << "no OpenGL 3.3 context";
  }
  ASSERT_EQ(o.exit_code, 0) << o.err;
  // The private Xvfb screen is 1280 × 1024: 20000 × 10000 scaled by 1280 / 20000 = 0.064.
  EXPECT_EQ(o.err.rfind("scout: view: <display> 20000 × 10000 is larger than the display "
                        "supports (screen 1280 × 1024, GL ",
                        0),
            0u)
      << o.err;
  EXPECT_NE(o.err.find("; the window is 1280 × 640\n"), std::string::npos) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  const Image img = load_png(png);
  EXPECT_EQ(img.width, 1280);
  EXPECT_EQ(img.height, 640);
}

TEST_F(ViewerE2E, HeadlessRunIsUnchangedWithADisplay) {
  // DISPLAY names the Xvfb server here: --headless, --json and --trace still run headless, with
  // the output they give without a display.
  const std::string config = source_path("configs/example.xml");
  const auto with = run_scout({"run", config, "--headless", "--runtime", "3", "--json"});
  const auto json_only = run_scout({"run", config, "--runtime", "3", "--json"});
  const std::string display = std::getenv("DISPLAY");
  ::unsetenv("DISPLAY");
  const auto without = run_scout({"run", config, "--runtime", "3", "--json"});
  ::setenv("DISPLAY", display.c_str(), 1);
  EXPECT_EQ(with.exit_code, 0) << with.err;
  EXPECT_EQ(with.out, without.out);
  EXPECT_EQ(json_only.out, without.out);
  EXPECT_EQ(with.out.find("view:"), std::string::npos);
}

TEST(ViewerCli, BadInputIsOneLineAndExitTwoBeforeAnyWindow) {
  const std::string config = source_path("configs/example.xml");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  TempDir tmp;
  testing::write_file(tmp.file("bad.jsonl"), "{\"format\":\"scout-trace\",\"version\":2}\n");
  const std::string trace = tmp.file("t.jsonl");
  std::string slow_text = testing::read_file(config);
  slow_text.replace(slow_text.find("<tests>1</tests>"), 16,
                    "<tests>1</tests><stepRate>30</stepRate>");
  const std::string slow = tmp.file("slow.xml");
  testing::write_file(slow, slow_text);
  ASSERT_EQ(run_scout({"run", config, "--headless", "--runtime", "1", "--trace", trace}).exit_code,
            0);
  const std::vector<Case> cases = {
      {{"view", tmp.file("missing.xml")}, "missing.xml"},
      {{"view", config, "--fps", "10"}, "--fps needs --record"},
      {{"view", config, "--record", tmp.file("r"), "--fps", "3"}, "--fps must be a whole number"},
      {{"view", config, "--record", tmp.file("bad.jsonl")}, "--record needs a folder"},
      {{"view", config, "--replay", tmp.file("none.jsonl")}, "none.jsonl: cannot read the trace"},
      {{"view", config, "--replay", tmp.file("bad.jsonl")},
       "bad.jsonl:1: not a Scout trace (format \"scout-trace\", version 1)"},
      {{"view", config, "--replay", trace, "--seed", "2"}, "t.jsonl:1: seed "},
      {{"view", config, "--replay", trace, "--test", "0"}, "--replay plays the test its trace"},
      {{"view", slow, "--replay", trace},
       "t.jsonl:1: the trace's step_rate is 60 but the config's is 30: it was recorded with "
       "another config"},
      {{"view", config, "--screenshot", tmp.file("a.png")}, "--screenshot needs --at"},
      {{"view", config, "--at", "1", "--overlays", "robot,lasers"}, "unknown overlay \"lasers\""},
      {{"view", config, "--speed", "3"}, "--speed must be"},
      {{"view", config, "--at", "nan"}, "--at must be"},
      {{"view", config, "--at", "-1"}, "--at must be"},
      {{"view", config, "--runtime", "0"}, "--runtime must be"},
      {{"view", config, "--test", "99"}, "out of range"},
      {{"view", config, "--at", "1", "--screenshot", "/nonexistent-dir/a.png"}, "nonexistent"},
  };
  for (const Case& c : cases) {
    const auto o = run_scout(c.args);
    EXPECT_EQ(o.exit_code, 2) << c.args.back() << ": " << o.err;
    EXPECT_EQ(o.err.rfind("scout: error: ", 0), 0u) << o.err;
    EXPECT_NE(o.err.find(c.message), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  }
  EXPECT_FALSE(std::filesystem::exists(tmp.file("a.png")));
  const auto help = run_scout({"view", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--screenshot"), std::string::npos);
}

}  // namespace
}  // namespace scout::viewer
