#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace scout::viewer {

/// Where `--record` writes a run's frames (docs/viewer.md#video): numbered PNGs in a folder, or
/// an MP4 that ffmpeg encodes from them.
class Recorder {
 public:
  /// Frames per simulated second: from 4 (a frame never spans more than the quarter second a
  /// viewer frame catches up) to 240.
  static constexpr int kMinFps = 4, kMaxFps = 240;

  /// Checks `target` before any window opens: an MP4 (a name ending in ".mp4") needs ffmpeg on
  /// the PATH (else std::runtime_error, exit 1) and a writable folder; a folder must be new or
  /// empty (else io::InputError). Creates the folder (an MP4's frames go to a temporary one).
  Recorder(const std::string& target, int fps);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Writes the next frame, `frame-000000.png`, `frame-000001.png`, …
  void write(const std::string& png);
  /// Ends the recording: for an MP4, encodes the frames with ffmpeg into the target (written
  /// whole or not at all) and removes them. Throws std::runtime_error when ffmpeg fails.
  void finish();

  int fps() const { return fps_; }
  std::uint64_t frames() const { return frames_; }
  /// The frame interval, simulated seconds.
  double interval() const { return 1.0 / fps_; }
  /// What was written, for the closing line: the folder or the MP4.
  const std::string& target() const { return target_; }

 private:
  std::string target_;
  std::string dir_;  ///< Where the PNGs go.
  bool mp4_ = false;
  int fps_;
  std::uint64_t frames_ = 0;
  bool finished_ = false;
  bool created_ = false;  ///< The folder is ours: removed again if no frame was written.
};

/// The path of `program` found in the PATH's folders (an executable regular file), or nullopt.
std::optional<std::string> find_program(const std::string& program);

/// The name of frame `k` in a recording folder: "frame-" and k in six digits or more, ".png".
std::string frame_name(std::uint64_t k);

}  // namespace scout::viewer
