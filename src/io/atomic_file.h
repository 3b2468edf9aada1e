#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace scout::io {

/// An output file that appears whole or not at all (SPEC 8): written to a temporary name beside
/// the target and renamed over it on commit(). Destroyed without commit(), it removes the
/// temporary, so an interrupted or failed run leaves no partial output.
class AtomicFile {
 public:
  /// Opens the temporary; throws InputError naming `path` when it cannot be created.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes);
  /// Flushes, closes and renames into place; throws InputError on failure.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string temp_;
  std::FILE* file_ = nullptr;
};

}  // namespace scout::io
