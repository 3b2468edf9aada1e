#include "viewer/recording.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "io/error.h"
#include "viewer/screenshot.h"

extern char** environ;

namespace scout::viewer {
namespace fs = std::filesystem;

std::optional<std::string> find_program(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string dirs(path);
  for (std::size_t from = 0; from <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', from), dirs.size());
    const std::string dir = dirs.substr(from, end - from);
    from = end + 1;
    if (dir.empty()) continue;
    const std::string candidate = dir + "/" + program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return std::nullopt;
}

std::string frame_name(std::uint64_t k) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "frame-%06llu.png", static_cast<unsigned long long>(k));
  return buf;
}

Recorder::Recorder(const std::string& target, int fps) : target_(target), fps_(fps) {
  mp4_ = target.size() > 4 && target.ends_with(".mp4");
  std::error_code ec;
  if (mp4_) {
    if (!find_program("ffmpeg"))
      throw std::runtime_error("--record " + target +
                               ": encoding an MP4 needs ffmpeg, which is not on the PATH "
                               "(Debian: apt install ffmpeg); --record DIR writes the PNG "
                               "frames without it");
    const fs::path parent = fs::absolute(fs::path(target), ec).parent_path();
    if (ec || !fs::is_directory(parent, ec))
      throw io::InputError(target, 0, "cannot write the video: no folder " + parent.string());
    std::string pattern = (parent / ".scout-frames-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw io::InputError(
          target, 0,
          "cannot write the video's frames in " + parent.string() + ": " + std::strerror(errno));
    dir_ = pattern;
    return;
  }
  dir_ = target;
  if (fs::exists(dir_, ec)) {
    if (!fs::is_directory(dir_, ec))
      throw io::InputError(target, 0, "--record needs a folder (or FILE.mp4), not a file");
    if (!fs::is_empty(dir_, ec))
      throw io::InputError(target, 0,
                           "the folder is not empty: --record writes its frames into a new or "
                           "empty folder");
  } else if (!fs::create_directories(dir_, ec) || ec) {
    throw io::InputError(target, 0, "cannot create the folder: " + ec.message());
  } else {
    created_ = true;
  }
}

Recorder::~Recorder() {
  std::error_code ec;
  if (mp4_) {
    fs::remove_all(dir_, ec);  // the frames of an MP4 that was not finished, or already encoded
  } else if (created_ && !finished_ && frames_ == 0) {
    fs::remove(dir_, ec);  // a run that failed before its first frame leaves no folder
  }
}

void Recorder::write(const std::string& png) {
  write_png((fs::path(dir_) / frame_name(frames_)).string(), png);
  ++frames_;
}

void Recorder::finish() {
  if (finished_) return;
  finished_ = true;
  if (!mp4_) return;
  const std::string partial = target_ + ".partial";
  const std::string rate = std::to_string(fps_);
  const std::string input = (fs::path(dir_) / "frame-%06d.png").string();
  // H.264 in yuv420p (what players expect) needs even sides: pad by a pixel when odd.
  std::vector<std::string> args = {"ffmpeg",
                                   "-loglevel",
                                   "error",
                                   "-nostdin",
                                   "-y",
                                   "-framerate",
                                   rate,
                                   "-i",
                                   input,
                                   "-vf",
                                   "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                   "-c:v",
                                   "libx264",
                                   "-pix_fmt",
                                   "yuv420p",
                                   "-f",
                                   "mp4",
                                   partial};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (const int err = ::posix_spawnp(&pid, "ffmpeg", nullptr, nullptr, argv.data(), environ))
    throw std::runtime_error("--record " + target_ +
                             ": cannot start ffmpeg: " + std::strerror(err));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fs::remove(partial, ec);
    throw std::runtime_error("--record " + target_ + ": ffmpeg failed (exit status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                             ") encoding " + std::to_string(frames_) + " frames");
  }
  fs::rename(partial, target_, ec);
  if (ec) {
    fs::remove(partial, ec);
    throw io::InputError(target_, 0, "cannot write the video: " + ec.message());
  }
}

}  // namespace scout::viewer
