#include "viewer/recording.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "io/error.h"

namespace scout::viewer {
namespace {
namespace fs = std::filesystem;

class Recording : public ::testing::Test {
 protected:
  Recording()
      : dir_(fs::temp_directory_path() /
             ("scout-recording-" + std::to_string(::getpid()) + "-" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    fs::create_directories(dir_);
  }
  ~Recording() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Recording, FramesAreNumberedInSixDigits) {
  EXPECT_EQ(frame_name(0), "frame-000000.png");
  EXPECT_EQ(frame_name(42), "frame-000042.png");
  EXPECT_EQ(frame_name(1234567), "frame-1234567.png");
}

TEST_F(Recording, WritesNumberedFramesIntoANewFolder) {
  const std::string out = (dir_ / "new" / "frames").string();
  Recorder r(out, 25);
  EXPECT_DOUBLE_EQ(r.interval(), 0.04);
  r.write("first");
  r.write("second");
  r.finish();
  EXPECT_EQ(r.frames(), 2u);
  std::ifstream in(fs::path(out) / "frame-000001.png");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 2);
}

TEST_F(Recording, AFolderItCreatedIsRemovedWhenNoFrameWasWritten) {
  const std::string out = (dir_ / "unused").string();
  { Recorder r(out, 10); }
  EXPECT_FALSE(fs::exists(out));
  { Recorder r(dir_.string(), 10); }  // not its own: kept
  EXPECT_TRUE(fs::exists(dir_));
}

TEST_F(Recording, RefusesAFolderThatHoldsFilesAndAFile) {
  std::ofstream(dir_ / "old.png") << "x";
  try {
    Recorder r(dir_.string(), 10);
    ADD_FAILURE() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.located(), dir_.string() +
                               ": the folder is not empty: --record writes its frames into a "
                               "new or empty folder");
  }
  EXPECT_THROW(Recorder((dir_ / "old.png").string(), 10), io::InputError);
}

TEST_F(Recording, AnMp4WithoutFfmpegSaysSoBeforeAnything) {
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", dir_.string().c_str(), 1);  // a folder without ffmpeg
  EXPECT_FALSE(find_program("ffmpeg"));
  try {
    Recorder r((dir_ / "v.mp4").string(), 10);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "--record " + (dir_ / "v.mp4").string() +
                  ": encoding an MP4 needs ffmpeg, which is not on the PATH (Debian: apt "
                  "install ffmpeg); --record DIR writes the PNG frames without it");
  }
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 0);
  EXPECT_TRUE(find_program("sh"));
  EXPECT_FALSE(find_program("scout-no-such-program"));
}

}  // namespace
}  // namespace scout::viewer
