#include "io/atomic_file.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/error.h"
#include "io/results_file.h"
#include "io/xml.h"

namespace scout::io {
namespace {

namespace fs = std::filesystem;

/// A fresh folder under the temp dir, removed at the end.
class Folder {
 public:
  Folder() {
    std::string name = (fs::temp_directory_path() / "scout-atomic-XXXXXX").string();
    path_ = ::mkdtemp(name.data());
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// Every entry of `folder`, by name.
std::vector<std::string> entries(const fs::path& folder) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(folder)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(AtomicFile, ReplacesARegularFileWholeAndKeepsItsMode) {
  Folder dir;
  const std::string path = dir.file("out.txt");
  spit(path, "old");
  ASSERT_EQ(::chmod(path.c_str(), 0640), 0);
  {
    AtomicFile f(path);
    f.write("new ");
    f.write(std::string(200'000, 'x'));  // past the buffer: written through
    EXPECT_EQ(slurp(path), "old");       // nothing visible before commit
    f.commit();
  }
  EXPECT_EQ(slurp(path), "new " + std::string(200'000, 'x'));
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, WithoutCommitLeavesTheOldFileAndNoTemporary) {
  Folder dir;
  const std::string path = dir.file("out.txt");
  spit(path, "old");
  {
    AtomicFile f(path);
    f.write("partial");
    EXPECT_TRUE(fs::exists(f.temporary()));
  }
  EXPECT_EQ(slurp(path), "old");
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, FollowsASymlinkAndTheLinkStaysALink) {
  Folder dir;
  fs::create_directory(dir.path() / "real");
  const std::string target = dir.file("real/data.txt");
  spit(target, "old");
  const std::string link = dir.file("link.txt");
  fs::create_symlink("real/data.txt", link);  // relative, resolved against the link's folder
  AtomicFile f(link);
  EXPECT_EQ(fs::path(f.temporary()).parent_path(), dir.path() / "real");
  f.write("new");
  f.commit();
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(fs::read_symlink(link), fs::path("real/data.txt"));
  EXPECT_EQ(slurp(target), "new");
}

TEST(AtomicFile, ADanglingSymlinkCreatesItsTarget) {
  Folder dir;
  const std::string link = dir.file("link.txt");
  fs::create_symlink(dir.file("new.txt"), link);
  AtomicFile f(link);
  f.write("x");
  f.commit();
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(slurp(dir.file("new.txt")), "x");
}

TEST(AtomicFile, ACharacterDeviceIsWrittenNotReplaced) {
  if (::geteuid() != 0) GTEST_SKIP() << "mknod needs root";
  Folder dir;
  const std::string device = dir.file("null");
  ASSERT_EQ(::mknod(device.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);  // like /dev/null
  {
    AtomicFile f(device);
    EXPECT_EQ(f.temporary(), "");
    f.write("discarded");
    f.commit();
  }
  struct stat st {};
  ASSERT_EQ(::lstat(device.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(st.st_rdev, makedev(1, 3));
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"null"});
}

TEST(AtomicFile, AFifoIsStreamedInto) {
  Folder dir;
  const std::string fifo = dir.file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const pid_t reader = ::fork();
  ASSERT_GE(reader, 0);
  if (reader == 0) {
    // The child reads the FIFO into a regular file, then exits.
    std::ifstream in(fifo, std::ios::binary);
    std::ofstream(dir.file("received"), std::ios::binary) << in.rdbuf();
    ::_exit(0);
  }
  {
    AtomicFile f(fifo);
    f.write("through the pipe");
    f.commit();
  }
  int status = 0;
  ASSERT_EQ(::waitpid(reader, &status, 0), reader);
  EXPECT_EQ(slurp(dir.file("received")), "through the pipe");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST(AtomicFile, APlantedSymlinkAtTheOldPredictableNameIsNotFollowed) {
  Folder dir;
  const std::string victim = dir.file("victim.txt");
  spit(victim, "precious");
  const std::string path = dir.file("out.txt");
  // The name the previous implementation would have used, and some neighbours.
  for (int pid = ::getpid() - 2; pid <= ::getpid() + 2; ++pid) {
    fs::create_symlink(victim, path + ".tmp." + std::to_string(pid));
  }
  AtomicFile f(path);
  EXPECT_EQ(fs::path(f.temporary()).parent_path(), dir.path());
  EXPECT_FALSE(fs::is_symlink(f.temporary()));
  f.write("mine");
  f.commit();
  EXPECT_EQ(slurp(victim), "precious");
  EXPECT_EQ(slurp(path), "mine");
}

TEST(AtomicFile, RefusesAFolderAndAnEmptyPath) {
  Folder dir;
  EXPECT_THROW(AtomicFile(dir.path().string()), InputError);
  EXPECT_THROW(AtomicFile(""), InputError);
  EXPECT_THROW(AtomicFile(dir.file("missing/out.txt")), InputError);
}

TEST(AtomicFile, AStopSignalRemovesTheTemporaryAndExitsWith130) {
  Folder dir;
  const std::string path = dir.file("out.txt");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    install_stop_handlers();
    AtomicFile f(path);
    f.write("partial");
    const char c = 'r';
    if (::write(ready[1], &c, 1) != 1) ::_exit(3);
    for (;;) ::pause();
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);  // the temporary exists now
  EXPECT_EQ(entries(dir.path()).size(), 1u);
  ASSERT_EQ(::kill(child, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_TRUE(entries(dir.path()).empty());
  ::close(ready[0]);
  ::close(ready[1]);
}

TEST(ResultsFile, AFailedAppendLeavesWholeLinesOnly) {
  Folder dir;
  const std::string path = dir.file("results.txt");
  spit(path, "0.5 0.25\n");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The file may grow by 4 bytes only: the 12-byte line is cut short, as on a full disk.
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{13, 13};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      append_line(path, "0.75 0.125\n");
    } catch (const SystemError&) {
      ::_exit(1);
    } catch (...) {
      ::_exit(2);
    }
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);  // a failure of the machine, not of the input
  EXPECT_EQ(slurp(path), "0.5 0.25\n");
  append_line(path, "0.75 0.125\n");
  EXPECT_EQ(slurp(path), "0.5 0.25\n0.75 0.125\n");
}

TEST(ReadCappedFile, RefusesAFifoAtOnceInsteadOfHanging) {
  Folder dir;
  const std::string fifo = dir.file("config.xml");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    read_capped_file(fifo);
    FAIL() << "a FIFO was read";
  } catch (const UnreadableFile& e) {
    EXPECT_EQ(std::string(e.what()), "is a FIFO; only regular files are read");
  }
}

TEST(ReadCappedFile, RefusesADeviceBehindASymlink) {
  Folder dir;
  const std::string link = dir.file("env.xml");
  fs::create_symlink("/dev/zero", link);
  try {
    read_capped_file(link);
    FAIL() << "a device was read";
  } catch (const UnreadableFile& e) {
    EXPECT_EQ(std::string(e.what()), "is a character device; only regular files are read");
  }
}

}  // namespace
}  // namespace scout::io
