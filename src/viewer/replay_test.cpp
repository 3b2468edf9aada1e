// Replay (docs/viewer.md#replay): a trace written as `scout run --trace` writes it, played back,
// draws at each step what the live run drew at that step.
#include "viewer/replay.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "core/random/rng.h"
#include "io/config.h"
#include "io/error.h"
#include "io/trace.h"
#include "viewer/recording_canvas.h"
#include "viewer/scene.h"

namespace scout::viewer {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The overlays a trace holds.
OverlaySet replayable() {
  OverlaySet on;
  for (Overlay o : {Overlay::robot, Overlay::obstacles, Overlay::beacons, Overlay::vertices,
                    Overlay::path, Overlay::ellipses, Overlay::lidar, Overlay::detector})
    on.set(o, true);
  return on;
}

/// Two recordings hold the same calls, kind, colour and points (to 1e-9 units: the trace's
/// angles are in degrees, so headings come back within a rounding of the run's).
void expect_same(const RecordingCanvas& live, const RecordingCanvas& replay, std::uint64_t k) {
  ASSERT_EQ(live.shapes.size(), replay.shapes.size()) << "step " << k;
  for (std::size_t i = 0; i < live.shapes.size(); ++i) {
    const auto& a = live.shapes[i];
    const auto& b = replay.shapes[i];
    ASSERT_EQ(a.kind, b.kind) << "step " << k << " shape " << i;
    ASSERT_EQ(a.colour, b.colour) << "step " << k << " shape " << i;
    ASSERT_EQ(a.points.size(), b.points.size()) << "step " << k << " shape " << i;
    for (std::size_t p = 0; p < a.points.size(); ++p) {
      ASSERT_NEAR(a.points[p].x, b.points[p].x, 1e-9) << "step " << k << " shape " << i;
      ASSERT_NEAR(a.points[p].y, b.points[p].y, 1e-9) << "step " << k << " shape " << i;
    }
  }
}

class Replay : public ::testing::Test {
 protected:
  Replay() {
    path_ = std::filesystem::temp_directory_path() /
            ("scout-replay-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  ~Replay() override { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) {
    std::filesystem::create_directories(path_);
    return (path_ / name).string();
  }
  io::Config load(const std::string& text) {
    const std::string p = file("config.xml");
    std::ofstream(p) << text;
    return io::load_config(p);
  }

  /// Runs test 1 of `config` for `steps` steps writing its trace, recording the live scene at
  /// each of `checkpoints`; then replays the trace, seeking to the checkpoints in the order
  /// given, and compares.
  void check(const io::Config& config, std::uint64_t steps,
             const std::vector<std::uint64_t>& checkpoints, std::size_t* fixes,
             std::size_t* scans) {
    const auto spec = std::make_shared<const ScenarioSpec>(config.scenario);
    const auto env = build_environment(spec->environment);
    const SceneCache cache(*env);
    SimController live(spec, env, 1);
    live.set_paused(true);
    std::map<std::uint64_t, RecordingCanvas> drawn;
    const auto record = [&](std::uint64_t k) {
      if (std::find(checkpoints.begin(), checkpoints.end(), k) == checkpoints.end()) return;
      draw_world(live, replayable(), cache, drawn[k]);
    };
    const std::string trace = file("t.jsonl");
    {
      std::ofstream out(trace);
      out << io::trace_header(*spec, live.sim().seed()) << '\n';
      record(0);
      for (std::uint64_t k = 1; k <= steps; ++k) {
        live.single_step();
        const StepRecord& r = live.sim().last();
        *fixes += r.fix;
        *scans += !r.scan.empty();
        out << io::trace_line(r) << '\n';
        record(k);
      }
    }
    const auto t = std::make_shared<const Trace>(read_trace(trace, TraceLimits::of(*spec)));
    ASSERT_EQ(t->steps.size(), steps);
    EXPECT_EQ(match_trace(*t, *spec, 3), 1u);
    ReplayController replay(t, *spec);
    for (std::uint64_t k : checkpoints) {
      replay.seek(k);
      ASSERT_EQ(replay.position(), k);
      RecordingCanvas got;
      draw_replay(replay, *env, *spec, replayable(), cache, got);
      expect_same(drawn[k], got, k);
      // The overlays a trace does not hold draw nothing.
      RecordingCanvas all;
      draw_replay(replay, *env, *spec, OverlaySet::all(), cache, all);
      expect_same(got, all, k);
    }
  }
  std::filesystem::path path_;
};

TEST_F(Replay, DrawsWhatTheLiveRunDrewAtEachStepThroughFixesAndBackwardSeeks) {
  const io::Config config = io::load_config(std::string(SCOUT_SOURCE_DIR) + "/configs/example.xml");
  std::size_t fixes = 0, scans = 0;
  // 90 s at 60 Hz; seeks forward, back to the start, to the end, and back into the middle.
  check(config, 5400, {0, 1, 37, 600, 2400, 0, 5400, 3000, 2999, 4100}, &fixes, &scans);
  EXPECT_GT(fixes, 0u);  // smoothed belief paths were compared
}

TEST_F(Replay, DrawsALidarsLatestScanAsTheLiveRunDoes) {
  std::string text = read_text(std::string(SCOUT_SOURCE_DIR) + "/configs/example.xml");
  const std::string noise = "<noise>0.05</noise>";
  ASSERT_NE(text.find(noise), std::string::npos);
  text.replace(text.find(noise), noise.size(),
               noise + R"(<lidar beams="24" rate="7" maxRange="18"/>)");
  std::size_t fixes = 0, scans = 0;
  check(load(text), 1800, {0, 3, 4, 5, 100, 1799, 1800, 17}, &fixes, &scans);
  EXPECT_GT(scans, 100u);
  EXPECT_LT(scans, 1800u);  // steps between scans show the latest one
}

TEST_F(Replay, PlaysPausesStepsAndStopsAtTheEnd) {
  const io::Config config = io::load_config(std::string(SCOUT_SOURCE_DIR) + "/configs/example.xml");
  const auto spec = std::make_shared<const ScenarioSpec>(config.scenario);
  const std::string trace = file("t.jsonl");
  {
    const auto env = build_environment(spec->environment);
    Simulation sim(spec, env, 7);
    std::ofstream out(trace);
    out << io::trace_header(*spec, 7) << '\n';
    for (int k = 0; k < 120; ++k) out << io::trace_line(sim.step()) << '\n';
  }
  ReplayController r(std::make_shared<const Trace>(read_trace(trace, TraceLimits::of(*spec))),
                     *spec);
  EXPECT_EQ(r.last(), 120u);
  EXPECT_EQ(r.frame(0.25), 15);  // 1×: a quarter second of 60 Hz
  EXPECT_EQ(r.frame(0.5), 15);   // a stall catches up at most a quarter second
  r.set_speed(Speed::x2);
  EXPECT_EQ(r.frame(0.25), 30);
  EXPECT_EQ(r.position(), 60u);
  EXPECT_EQ(r.samples().size(), 1u);  // the sample at 1 s
  r.single_step();                    // not paused: nothing
  EXPECT_EQ(r.position(), 60u);
  r.toggle_pause();
  EXPECT_EQ(r.frame(1.0), 0);
  r.single_step();
  EXPECT_EQ(r.position(), 61u);
  r.toggle_pause();
  r.set_speed(Speed::max);
  EXPECT_EQ(r.frame(0.25), 59);  // to the end, not past it
  EXPECT_EQ(r.position(), 120u);
  EXPECT_EQ(r.samples().size(), 2u);
  EXPECT_EQ(r.frame(1.0), 0);
  r.seek(1000);
  EXPECT_EQ(r.position(), 120u);
  r.seek(0);
  EXPECT_EQ(r.pose().position, spec->start.position);
  EXPECT_TRUE(r.shown_beams().empty());
  EXPECT_EQ(r.true_path().size(), 1u);
}

TEST_F(Replay, BadTracesAreOneLocatedError) {
  const io::Config config = io::load_config(std::string(SCOUT_SOURCE_DIR) + "/configs/example.xml");
  const auto spec = std::make_shared<const ScenarioSpec>(config.scenario);
  const auto env = build_environment(spec->environment);
  const std::uint64_t seed = test_seed(spec->base_seed, spec->environment.name, spec->strategy, 0);
  Simulation sim(spec, env, seed);
  const std::string header = io::trace_header(*spec, seed);
  const std::string l1 = io::trace_line(sim.step());
  const std::string l2 = io::trace_line(sim.step());
  const std::string path = file("bad.jsonl");
  const auto error_of = [&](const std::string& text,
                            TraceLimits limits = TraceLimits{10, 1}) -> std::string {
    std::ofstream(path, std::ios::trunc) << text;
    try {
      const Trace t = read_trace(path, limits);
      match_trace(t, *spec, 1);
    } catch (const io::InputError& e) {
      return e.located();
    }
    return "no error";
  };
  EXPECT_EQ(error_of(header + "\n" + l1 + "\n" + l2 + "\n"), "no error");
  EXPECT_EQ(error_of(""), path + ": empty: not a Scout trace");
  EXPECT_EQ(error_of(header + "\n"), path + ":1: the trace has no step lines");
  EXPECT_EQ(error_of(header + "\n" + l1 + "\n{\"step\":\n"), path + ":3: not a JSON object");
  EXPECT_EQ(error_of(header + "\n" + l2 + "\n"),
            path + ":2: step 2 where step 1 was due (steps run 1, 2, … in order)");
  EXPECT_EQ(error_of("{\"format\":\"other\"}\n" + l1 + "\n"),
            path + ":1: not a Scout trace (format \"scout-trace\", version 1)");
  std::string no_pose = l1;
  no_pose.replace(no_pose.find("\"pose\""), 6, "\"Pose\"");
  EXPECT_EQ(error_of(header + "\n" + no_pose + "\n"), path + ":2: no \"pose\"");
  std::string bad_cmd = l1;
  bad_cmd.replace(bad_cmd.find("\"cmd\":\""), 7, "\"cmd\":\"x");
  EXPECT_EQ(error_of(header + "\n" + bad_cmd + "\n"),
            path + ":2: \"cmd\" is not forward, backward, left, right or none");
  std::string rate = header;
  rate.replace(rate.find("\"step_rate\":60"), 14, "\"step_rate\":30");
  EXPECT_EQ(error_of(rate + "\n" + l1 + "\n"),
            path +
                ":1: the trace's step_rate is 30 but the config's is 60: it was recorded "
                "with another config");
  // Memory bounded by the config: no more steps than its runtime, no line longer than its beams
  // can make (4096 + 48 bytes a beam), no scan of more beams.
  EXPECT_EQ(error_of(header + "\n" + l1 + "\n" + l2 + "\n", TraceLimits{1, 1}),
            path +
                ":3: more steps than the config's runtime holds (1): give the --runtime the "
                "trace was recorded with");
  EXPECT_EQ((TraceLimits{1, 1}.max_line_bytes()), 4144u);
  EXPECT_EQ((TraceLimits{1, 100}.max_line_bytes()), 8896u);
  EXPECT_EQ(error_of(header + "\n" + std::string(4144, 'x') + "\n"),
            path + ":2: not a JSON object");  // the longest line is read
  EXPECT_EQ(error_of(header + "\n" + std::string(4144, 'x')), path + ":2: not a JSON object");
  EXPECT_EQ(error_of(header + "\n" + std::string(4145, 'x') + "\n" + l2 + "\n"),
            path + ":2: longer than 4144 bytes, the most a step line of 1 beam can take");
  EXPECT_EQ(error_of(header + "\n" + std::string(9000, 'x') + "\n", TraceLimits{10, 100}),
            path + ":2: longer than 8896 bytes, the most a step line of 100 beams can take");
  std::string scan = l1;
  ASSERT_EQ(scan.back(), '}');
  scan.insert(scan.size() - 1,
              R"(,"scan":{"angle_min":0,"angle_increment":1,"ranges":[1,null],"beacons":[]})");
  EXPECT_EQ(error_of(header + "\n" + scan + "\n", TraceLimits{10, 2}), "no error");
  EXPECT_EQ(error_of(header + "\n" + scan + "\n", TraceLimits{10, 1}),
            path + ":2: \"ranges\" holds 2 beams, more than the config's 1");
  ScenarioSpec other = *spec;
  other.base_seed += 1;
  std::ofstream(path, std::ios::trunc) << header << "\n" << l1 << "\n";
  try {
    match_trace(read_trace(path, TraceLimits::of(other)), other, 2);
    ADD_FAILURE() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(std::string(e.what()).find("is no test's of the config"), std::string::npos);
  }
}

TEST(TraceLimits, CountTheStepsAsTheSimulationDoes) {
  const io::Config config = io::load_config(std::string(SCOUT_SOURCE_DIR) + "/configs/example.xml");
  const auto env = build_environment(config.scenario.environment);
  for (const double runtime : {120.0, 0.5, 1.0 / 120.0, 1e-6, 1.0 / 7.0}) {
    auto spec = std::make_shared<ScenarioSpec>(config.scenario);
    spec->runtime = runtime;
    const Simulation sim(spec, env, 1);
    EXPECT_EQ(TraceLimits::of(*spec).steps, sim.total_steps()) << runtime;
    EXPECT_EQ(TraceLimits::of(*spec).beams, 1u);
    spec->lidar_beams = 180;
    EXPECT_EQ(TraceLimits::of(*spec).beams, 180u);
  }
}

}  // namespace
}  // namespace scout::viewer
