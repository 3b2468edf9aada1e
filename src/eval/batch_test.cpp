#include "eval/batch.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/random/rng.h"
#include "core/sim/parameters.h"
#include "core/sim/simulation.h"

namespace scout::eval {
namespace {

namespace fs = std::filesystem;

const fs::path kConfigs = fs::path(SCOUT_SOURCE_DIR) / "configs";

/// Everything of a row but wall_seconds, for comparing batches.
std::string key(const RunRow& r) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s|%s|%s|%lld|%llu|%a|%a|%a|%a|%d|%a|%lld|%lld|%a",
                r.suite.c_str(), r.environment.c_str(), r.strategy.c_str(),
                static_cast<long long>(r.test), static_cast<unsigned long long>(r.seed), r.runtime,
                r.sim_time, r.completeness, r.accuracy, r.early_exit ? 1 : 0,
                r.early_exit ? r.exit_time : -1.0, static_cast<long long>(r.steps),
                static_cast<long long>(r.collisions), r.path_length);
  return buf;
}

std::vector<std::string> keys(const std::string& db_path) {
  ResultsDb db(db_path, ResultsDb::Mode::read_only);
  std::vector<std::string> out;
  for (const RunRow& r : db.rows()) out.push_back(key(r));
  return out;
}

class Batch : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("scout-batch-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const std::string path = (dir_ / "suite.xml").string();
    std::ofstream(path) << "<suite name=\"unit\"><base file=\""
                        << (kConfigs / "example.xml").string()
                        << "\"/><tests>9</tests><runtime>8</runtime><environments>"
                        << "<environment file=\""
                        << (kConfigs / "environments/seed-one.xml").string()
                        << "\"/><environment file=\""
                        << (kConfigs / "environments/seed-two.xml").string()
                        << "\"/></environments><strategies><strategy>random-walk</strategy>"
                        << "</strategies></suite>";
    suite_ = io::load_suite(path);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string db(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
  io::Suite suite_;
};

TEST(Shard, Parses) {
  EXPECT_EQ(parse_shard("0/1")->count, 1u);
  EXPECT_EQ(parse_shard("2/3")->index, 2u);
  EXPECT_FALSE(parse_shard("3/3"));
  EXPECT_FALSE(parse_shard("0/0"));
  EXPECT_FALSE(parse_shard("1"));
  EXPECT_FALSE(parse_shard("-1/2"));
  EXPECT_FALSE(parse_shard("a/2"));
}

// Building the environments and truth grids is reported before the first test (the CLI says
// so once it takes a second): one report per environment and per (environment, strategy) grid,
// counting up, then the tests' progress.
TEST_F(Batch, PreparingIsReportedOncePerEnvironmentAndTruthGridBeforeTheTests) {
  std::vector<BatchProgress> seen;
  run_batch(suite_, db("p.db"), {1, {}}, [&](const BatchProgress& p) { seen.push_back(p); });
  const std::uint64_t grids = suite_.environments.size() * suite_.strategies.size();
  const std::uint64_t to_prepare = suite_.environments.size() + grids;
  ASSERT_GT(seen.size(), to_prepare);
  for (std::uint64_t k = 0; k < to_prepare; ++k) {
    EXPECT_TRUE(seen[k].preparing) << k;
    EXPECT_EQ(seen[k].done, k + 1);
    EXPECT_EQ(seen[k].total, to_prepare);
  }
  for (std::size_t k = to_prepare; k < seen.size(); ++k) {
    EXPECT_FALSE(seen[k].preparing) << k;
    EXPECT_EQ(seen[k].total, 18u);
  }
  EXPECT_EQ(seen.back().done, 18u);
}

TEST_F(Batch, RowsAreEachTestsOwnRunWhateverTheJobs) {
  const BatchSummary one = run_batch(suite_, db("one.db"), {1, {}});
  EXPECT_EQ(one.total, 18u);
  EXPECT_EQ(one.ran, 18u);
  const BatchSummary four = run_batch(suite_, db("four.db"), {4, {}});
  EXPECT_EQ(four.ran, 18u);
  EXPECT_EQ(keys(db("one.db")), keys(db("four.db")));

  // Independent oracle: each row is a Simulation of that test's seed run alone.
  ResultsDb results(db("four.db"), ResultsDb::Mode::read_only);
  const std::vector<RunRow> rows = results.rows();
  ASSERT_EQ(rows.size(), 18u);
  for (const RunRow& r : rows) {
    const std::size_t e = r.environment == "seed-one" ? 0 : 1;
    const auto spec = std::make_shared<const ScenarioSpec>(suite_.scenario(e, 0));
    const std::uint64_t seed = test_seed(1, r.environment, "random-walk", std::uint64_t(r.test));
    EXPECT_EQ(r.seed, seed);
    Simulation sim(spec, build_environment(spec->environment), seed);
    while (!sim.finished()) sim.step();
    EXPECT_EQ(r.completeness, sim.metrics().completeness);
    EXPECT_EQ(r.accuracy, sim.metrics().accuracy);
    EXPECT_EQ(r.steps, sim.metrics().steps);
    EXPECT_EQ(r.early_exit, sim.metrics().early_exit);
    if (r.early_exit) {
      EXPECT_EQ(r.exit_time, sim.metrics().exit_time);
    }
    EXPECT_EQ(r.suite, "unit");
    EXPECT_EQ(r.runtime, 8.0);
  }
}

TEST_F(Batch, ASweepsVariantsShareSeedsAndJobsShardsAndResumeGiveTheSameRows) {
  const std::string path = (dir_ / "sweep.xml").string();
  std::ofstream(path) << "<suite name=\"sweep\"><base file=\""
                      << (kConfigs / "example.xml").string()
                      << "\"/><tests>5</tests><runtime>8</runtime><environments>"
                      << "<environment file=\"" << (kConfigs / "environments/seed-one.xml").string()
                      << "\"/></environments><strategies><strategy>random-avoidance</strategy>"
                      << "</strategies><sweep name=\"robot.noise\" values=\"0.0005 0.05\"/>"
                      << "</suite>";
  const io::Suite sweep = io::load_suite(path);
  ASSERT_EQ(sweep.variants().size(), 2u);
  EXPECT_EQ(sweep.total_tests(), 10u);
  const BatchSummary one = run_batch(sweep, db("one.db"), {1, {}});
  EXPECT_EQ(one.ran, 10u);
  const std::vector<RunRow> rows = ResultsDb(db("one.db"), ResultsDb::Mode::read_only).rows();
  ASSERT_EQ(rows.size(), 10u);
  // Ordered by variant: robot.noise=0.0005 first, then robot.noise=0.05, tests 0…4 each.
  for (std::size_t i = 0; i < 5; ++i) {
    const RunRow& low = rows[i];
    const RunRow& high = rows[i + 5];
    EXPECT_EQ(low.variant, "robot.noise=0.0005");
    EXPECT_EQ(high.variant, "robot.noise=0.05");
    EXPECT_EQ(low.test, high.test);
    // Common random numbers: the same seed, test_seed of the pair and test alone.
    EXPECT_EQ(low.seed, high.seed);
    EXPECT_EQ(low.seed, test_seed(1, "seed-one", "random-avoidance", std::uint64_t(low.test)));
    // Each row is its variant's own run: a Simulation with that noise, alone.
    for (const RunRow* r : {&low, &high}) {
      ScenarioSpec spec = sweep.scenario(0, 0);
      apply(spec, *find_parameter("robot.noise"), r == &low ? 0.0005 : 0.05);
      const auto shared = std::make_shared<const ScenarioSpec>(spec);
      Simulation sim(shared, build_environment(shared->environment), r->seed);
      while (!sim.finished()) sim.step();
      EXPECT_EQ(r->accuracy, sim.metrics().accuracy);
      EXPECT_EQ(r->steps, sim.metrics().steps);
    }
  }
  EXPECT_NE(rows[0].accuracy, rows[5].accuracy);  // the noise changed the run
  // Two jobs; three shards merged; a shard then the rest resumed: the same rows.
  run_batch(sweep, db("two.db"), {2, {}});
  std::vector<std::string> parts;
  for (std::uint64_t k = 0; k < 3; ++k) {
    parts.push_back(db("part" + std::to_string(k) + ".db"));
    run_batch(sweep, parts.back(), {2, {k, 3}});
  }
  merge_databases(db("merged.db"), parts);
  run_batch(sweep, db("resumed.db"), {1, {1, 3}});
  const BatchSummary rest = run_batch(sweep, db("resumed.db"), {2, {}});
  EXPECT_EQ(rest.resumed, 3u);  // tests 1, 4, 7 of the 10
  EXPECT_EQ(rest.ran, 7u);
  const auto variant_keys = [](const std::string& p) {
    std::vector<std::string> out;
    for (const RunRow& r : ResultsDb(p, ResultsDb::Mode::read_only).rows()) {
      out.push_back(r.variant + "|" + key(r));
    }
    return out;
  };
  const std::vector<std::string> want = variant_keys(db("one.db"));
  EXPECT_EQ(variant_keys(db("two.db")), want);
  EXPECT_EQ(variant_keys(db("merged.db")), want);
  EXPECT_EQ(variant_keys(db("resumed.db")), want);
  // Another sweep is another configuration: it does not resume this database.
  std::ofstream(path) << "<suite name=\"sweep\"><base file=\""
                      << (kConfigs / "example.xml").string()
                      << "\"/><tests>5</tests><runtime>8</runtime><environments>"
                      << "<environment file=\"" << (kConfigs / "environments/seed-one.xml").string()
                      << "\"/></environments><strategies><strategy>random-avoidance</strategy>"
                      << "</strategies><sweep name=\"robot.noise\" values=\"0.0005 0.5\"/>"
                      << "</suite>";
  EXPECT_THROW(run_batch(io::load_suite(path), db("one.db"), {1, {}}), DbError);
}

TEST_F(Batch, ShardsPartitionTheTestsAndMergeToTheWhole) {
  run_batch(suite_, db("all.db"), {2, {}});
  std::uint64_t shard_total = 0;
  std::vector<std::string> parts;
  for (std::uint64_t k = 0; k < 4; ++k) {
    const std::string path = db("shard" + std::to_string(k) + ".db");
    const BatchSummary s = run_batch(suite_, path, {2, {k, 4}});
    EXPECT_EQ(s.total, k < 2 ? 5u : 4u);  // 18 tests: 5, 5, 4, 4
    shard_total += s.ran;
    parts.push_back(path);
  }
  EXPECT_EQ(shard_total, 18u);
  EXPECT_EQ(merge_databases(db("merged.db"), parts), 18);
  EXPECT_EQ(keys(db("merged.db")), keys(db("all.db")));
}

TEST_F(Batch, ResumesOnlyWhatIsMissing) {
  run_batch(suite_, db("whole.db"), {1, {}});
  // A shard's rows stand for an interrupted batch; the full run then adds the rest.
  const BatchSummary first = run_batch(suite_, db("resumed.db"), {2, {1, 3}});
  EXPECT_EQ(first.ran, 6u);
  const BatchSummary rest = run_batch(suite_, db("resumed.db"), {3, {}});
  EXPECT_EQ(rest.resumed, 6u);
  EXPECT_EQ(rest.ran, 12u);
  EXPECT_EQ(keys(db("resumed.db")), keys(db("whole.db")));
  const BatchSummary again = run_batch(suite_, db("resumed.db"), {2, {}});
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(again.resumed, 18u);
  // More tests extend the database; the first rows stay.
  suite_.tests = 11;
  const BatchSummary more = run_batch(suite_, db("resumed.db"), {2, {}});
  EXPECT_EQ(more.ran, 4u);
}

TEST_F(Batch, RefusesAnotherConfiguration) {
  run_batch(suite_, db("a.db"), {1, {}});
  io::Suite other = suite_;
  other.base.runtime = 9;
  try {
    run_batch(other, db("a.db"), {1, {}});
    FAIL() << "a database of another runtime was accepted";
  } catch (const DbError& e) {
    EXPECT_NE(std::string(e.what()).find("runtime 8 instead of 9"), std::string::npos) << e.what();
  }
  other = suite_;
  other.base.robot.noise = 0.2;
  EXPECT_THROW(run_batch(other, db("a.db"), {1, {}}), DbError);
  run_batch(other, db("b.db"), {1, {}});
  EXPECT_THROW(merge_databases(db("m.db"), {db("a.db"), db("b.db")}), DbError);
  EXPECT_FALSE(fs::exists(db("m.db")));
  EXPECT_THROW(merge_databases(db("m.db"), {db("a.db"), db("a.db")}), DbError);
  EXPECT_FALSE(fs::exists(db("m.db")));
}

TEST_F(Batch, ConfigurationTextCoversWhatChangesRows) {
  const std::string base = configuration_text(suite_);
  io::Suite s = suite_;
  s.tests = 50;
  EXPECT_EQ(configuration_text(s), base);  // more tests extend, they do not differ
  for (int k = 0; k < 6; ++k) {
    s = suite_;
    if (k == 0) s.base.base_seed = 2;
    if (k == 1) s.base.grid.split = 0.25;
    if (k == 2) s.strategies[0].params["minTurn"] = 91;
    if (k == 3) s.environments[0].obstacles[0].vertices[0].x += 1e-9;
    if (k == 4) s.base.step_rate = 30;
    if (k == 5) s.name = "renamed";
    EXPECT_NE(configuration_text(s), base) << k;
  }
}

}  // namespace
}  // namespace scout::eval

namespace scout::eval {
namespace {

/// The configuration identity's hash as written into a database's meta.
std::string configuration_hash(const io::Suite& suite) {
  for (const auto& [key, value] : suite_meta(suite)) {
    if (key == "configuration") return value;
  }
  return "";
}

TEST(ConfigurationIdentity, StaysWhatDatabasesBeforeTheParameterTableHold) {
  // Computed by the code before the parameter table (main at 783c8cf), from the meta of
  // databases made with `scout batch`: the identity must not move, or old databases would no
  // longer resume.
  // The seed suite's values moved once since, on purpose: seed-one's triangle was restored to
  // its first reconstruction (docs/reproduction.md), and the environment is part of the identity
  // (before: af7718c58058d311 and b4a0bf39d23d560b). The code's part is unchanged: the example's
  // value below still is the old code's.
  io::Suite seed = io::load_suite((kConfigs / "seed-suite.xml").string());
  EXPECT_EQ(configuration_hash(seed), "4e50a0935ed1102c");
  seed.base.runtime = 1;  // scout batch configs/seed-suite.xml --runtime 1
  EXPECT_EQ(configuration_hash(seed), "8bcfb1674f3d4fda");
  io::Suite example = io::load_suite_or_config((kConfigs / "example.xml").string());
  example.base.runtime = 1;  // scout batch configs/example.xml --runtime 1
  EXPECT_EQ(configuration_hash(example), "f99fde9d3b0fc735");
}

TEST(ConfigurationIdentity, ListsEveryParameterByItsIdentityKey) {
  const io::Suite seed = io::load_suite((kConfigs / "seed-suite.xml").string());
  const std::string text = configuration_text(seed);
  EXPECT_EQ(text.substr(0, text.find("environment=")),
            "suite=seed\nrobot.width=2\nrobot.height=1.5\nrobot.move_rate=2\n"
            "robot.turn_rate=1.5707963267948966\nrobot.noise=0.05\nrobot.turn_noise=0.05\n"
            "start.x=5\nstart.y=5\nstart.heading=0\ndetector.lidar_rate=6.283185307179586\n"
            "detector.max_range=inf\ndetector.range_noise=0\ngrid.start_gran=2\n"
            "grid.min_gran=0.5\ngrid.split=0.5\ncollision_threshold=0\nstep_rate=60\n"
            "runtime=120\nstuck_distance=robot.width\nstuck_time=10\nbase_seed=1\n");
}

}  // namespace
}  // namespace scout::eval

namespace scout::eval {
namespace {

TEST_F(Batch, AStopSignalEndsTheBatchWithWhatItFinishedCommitted) {
  // Already set: nothing runs, and the summary says it stopped.
  std::atomic<int> stop{SIGTERM};
  BatchOptions options;
  options.jobs = 2;
  options.stop = &stop;
  const BatchSummary none = run_batch(suite_, db("stopped.db"), options);
  EXPECT_TRUE(none.stopped);
  EXPECT_EQ(none.ran, 0u);
  EXPECT_TRUE(keys(db("stopped.db")).empty());
  // Cleared: the same database completes, as a resumed batch does.
  stop = 0;
  const BatchSummary all = run_batch(suite_, db("stopped.db"), options);
  EXPECT_FALSE(all.stopped);
  EXPECT_EQ(all.ran, 18u);
  EXPECT_EQ(keys(db("stopped.db")).size(), 18u);
}

}  // namespace
}  // namespace scout::eval
