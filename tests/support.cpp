#include "support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace scout::testing {

namespace {
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q.append("'\\''");
    } else {
      q.push_back(c);
    }
  }
  q.push_back('\'');
  return q;
}
}  // namespace

Outcome run_scout(const std::vector<std::string>& args) {
  TempDir dir;
  std::string cmd = quote(SCOUT_BINARY);
  for (const std::string& a : args) {
    cmd += ' ';
    cmd += quote(a);
  }
  cmd += " >";
  cmd += quote(dir.file("out"));
  cmd += " 2>";
  cmd += quote(dir.file("err"));
  cmd += " </dev/null";
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  o.out = read_file(dir.file("out"));
  o.err = read_file(dir.file("err"));
  return o;
}

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          ("scout-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string source_path(const std::string& relative) {
  return std::string(SCOUT_SOURCE_DIR) + "/" + relative;
}

std::string write_frame_map(const TempDir& dir) {
  std::string pgm = "P5\n20 20\n255\n";
  for (int j = 0; j < 20; ++j) {
    for (int i = 0; i < 20; ++i) {
      const bool obstacle = (j == 0 && i == 3) || (j == 12 && i == 15);
      pgm += obstacle ? '\0' : static_cast<char>(254);
    }
  }
  write_file(dir.file("frame.pgm"), pgm);
  write_file(dir.file("frame.yaml"),
             "image: frame.pgm\nresolution: 1.0\norigin: [-10.0, -10.0, 0.0]\nnegate: 0\n"
             "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  write_file(dir.file("frame.xml"), R"(<?xml version="1.0" encoding="UTF-8"?>
<root>
  <tests>1</tests>
  <environment file="frame.yaml" start="0 0 0"/>
  <robot width="0.5" height="0.5">
    <moveRate>1</moveRate>
    <turnRate>90</turnRate>
    <lidarRate>90</lidarRate>
    <noise>0.01</noise>
  </robot>
  <behaviour>
    <grid><startGran>1</startGran><minGran>0.25</minGran><split>0.5</split></grid>
    <strategy>random-walk</strategy>
  </behaviour>
  <display width="400" height="400">
    <default><robotV/><obstaclesV/></default>
    <runtime>20</runtime>
  </display>
</root>
)");
  return dir.file("frame.xml");
}

}  // namespace scout::testing
