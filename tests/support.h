#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace scout::testing {

/// What running the scout binary produced.
struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs build/bin/scout with `args` (each shell-quoted) and captures stdout, stderr and the exit
/// code.
Outcome run_scout(const std::vector<std::string>& args);

/// A fresh empty directory under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& text);
/// Path of a file in the source tree.
std::string source_path(const std::string& relative);

/// Writes a map_server map to `dir` (frame.pgm, frame.yaml) and a config naming it (frame.xml),
/// and returns the config's path: 20 × 20 pixels of 1 unit from origin (−10, −10), free but for
/// two obstacle pixels, image column 3 of the top row, covering [−7, −6] × [9, 10], and column
/// 15 of row 12 from the top, covering [5, 6] × [−3, −2]; a random walk from (0, 0) for 20 s
/// in a 400 × 400 display.
std::string write_frame_map(const TempDir& dir);

}  // namespace scout::testing
