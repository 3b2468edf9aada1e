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

}  // namespace scout::testing
