#include "workspace.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace scout::fuzz {

namespace fs = std::filesystem;

namespace {

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("fuzz workspace: cannot write " + path.string());
}

/// Makes the folder; at exit it is removed.
fs::path make_workspace() {
  std::string name = (fs::temp_directory_path() / "scout-fuzz-XXXXXX").string();
  if (::mkdtemp(name.data()) == nullptr) throw std::runtime_error("fuzz workspace: mkdtemp failed");
  const fs::path root(name);
  fs::copy(fs::path(SCOUT_SOURCE_DIR) / "configs", root / "configs", fs::copy_options::recursive);
  // A 4 × 4 map: one occupied pixel (0), one unknown (205), the rest free (254).
  std::string pixels(16, static_cast<char>(254));
  pixels[5] = 0;
  pixels[10] = static_cast<char>(205);
  write_text(root / "configs/maps/tiny.pgm", "P5\n4 4\n255\n" + pixels);
  write_text(root / "configs/maps/tiny.yaml",
             "image: tiny.pgm\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
             "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  static fs::path removed_at_exit;
  removed_at_exit = root;
  std::atexit([] {
    std::error_code ec;
    fs::remove_all(removed_at_exit, ec);
  });
  return root;
}

}  // namespace

const fs::path& workspace() {
  static const fs::path root = make_workspace();
  return root;
}

void write_input(const fs::path& path, const std::uint8_t* data, std::size_t size) {
  write_text(path, std::string(reinterpret_cast<const char*>(data), size));
}

}  // namespace scout::fuzz
