// Map worlds end to end: the bundled maps through the binary, and bad maps refused with one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "support.h"

namespace scout {
namespace {

using testing::run_scout;
using testing::source_path;

TEST(MapsCli, BundledMapConfigsValidateInTheirFrames) {
  const auto tb3 = run_scout({"validate", source_path("configs/maps/tb3_sandbox.xml")});
  EXPECT_EQ(tb3.exit_code, 0) << tb3.err;
  EXPECT_NE(tb3.out.find("(map 384 × 384 pixels of 0.05 from (-10, -10))"), std::string::npos)
      << tb3.out;
  const auto office = run_scout({"validate", source_path("configs/maps/office.xml")});
  EXPECT_EQ(office.exit_code, 0) << office.err;
  EXPECT_NE(office.out.find("30 × 20 (map 600 × 400 pixels of 0.05 from (-15, -10)) with 2 "
                            "obstacles"),
            std::string::npos)
      << office.out;
}

TEST(MapsCli, ABadMapIsOneLineExitTwoAndWritesNothing) {
  testing::TempDir dir;
  testing::write_file(dir.file("m.pgm"), "P5\n4 4\n255\nabc");
  testing::write_file(dir.file("m.yaml"),
                      "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\n"
                      "free_thresh: 0.196\n");
  std::string config = testing::read_file(source_path("configs/maps/tb3_sandbox.xml"));
  const std::string from = "tb3_sandbox.yaml";
  config.replace(config.find(from), from.size(), "m.yaml");
  testing::write_file(dir.file("c.xml"), config);
  const std::string trace = dir.file("trace.jsonl");
  const auto o = run_scout({"run", "--headless", "--trace", trace, dir.file("c.xml")});
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, "scout: error: " + dir.file("m.yaml") +
                       ":1: image: truncated PGM: 3 of 16 pixel bytes\n");
  EXPECT_FALSE(std::filesystem::exists(trace));
  EXPECT_FALSE(std::filesystem::exists(trace + ".0"));
}

}  // namespace
}  // namespace scout
