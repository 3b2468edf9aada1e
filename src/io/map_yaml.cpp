#include "io/map_yaml.h"

#include <fcntl.h>
#include <stb_image.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <system_error>
#include <vector>

#include "io/values.h"
#include "io/xml.h"

namespace scout::io {

namespace {

namespace fs = std::filesystem;

/// A map_server YAML is a handful of lines; anything near this is not one.
constexpr std::size_t kMaxYamlBytes = 64 * 1024;
/// The most parser events accepted (a real map's YAML has about 20).
constexpr int kMaxYamlEvents = 1000;
/// The largest image file read, bytes (an RGBA PNG of kMaxMapPixels, stored raw, is 64 MiB).
constexpr std::size_t kMaxImageBytes = std::size_t{128} << 20;
/// Coordinates and resolutions beyond this are refused, as in configs.
constexpr double kMaxMagnitude = 1e6;

/// One top-level value of the YAML: a scalar, or a flat sequence of scalars.
struct YamlValue {
  long line = 0;
  bool is_null = false;
  bool is_sequence = false;
  std::vector<std::string> items;  ///< The scalar, or the sequence's scalars.
};

/// Refusal raised inside the event handler, turned into an InputError by the reader.
struct YamlRefusal {
  long line;
  std::string message;
};

/// Collects a flat mapping of scalar keys to scalars or flat scalar sequences from yaml-cpp's
/// events, refusing anything else as soon as it starts — anchors, aliases, nesting, tags — so
/// neither alias expansion nor deep recursion can happen.
class FlatMappingHandler : public YAML::EventHandler {
 public:
  std::map<std::string, YamlValue> values;

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    event(mark, anchor);
    if (depth_ == 0) refuse(mark, "the file must be a mapping of keys to values");
    if (depth_ == 1 && expecting_key_) refuse(mark, "a key must not be empty");
    if (depth_ == 1) {
      store(mark).is_null = true;
      expecting_key_ = true;
    } else {
      current_->items.emplace_back();
    }
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    refuse(mark, "anchors and aliases are not allowed in a map's YAML");
  }
  void OnAnchor(const YAML::Mark& mark, const std::string&) override {
    refuse(mark, "anchors and aliases are not allowed in a map's YAML");
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    event(mark, anchor);
    if (depth_ == 0) refuse(mark, "the file must be a mapping of keys to values");
    if (depth_ == 1 && expecting_key_) {
      key_ = value;
      if (values.count(key_) != 0) refuse(mark, "key " + key_ + " is given twice");
      expecting_key_ = false;
    } else if (depth_ == 1) {
      store(mark).items.push_back(value);
      expecting_key_ = true;
    } else {
      current_->items.push_back(value);
    }
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    event(mark, anchor);
    if (depth_ != 1 || expecting_key_) {
      refuse(mark, depth_ == 0 ? "the file must be a mapping of keys to values"
                               : "values may be numbers, text or a list of numbers, nothing "
                                 "nested deeper");
    }
    current_ = &store(mark);
    current_->is_sequence = true;
    ++depth_;
  }
  void OnSequenceEnd() override {
    --depth_;
    expecting_key_ = true;
  }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    event(mark, anchor);
    if (depth_ != 0) {
      refuse(mark, "values may be numbers, text or a list of numbers, nothing nested deeper");
    }
    ++depth_;
  }
  void OnMapEnd() override { --depth_; }

 private:
  int depth_ = 0;
  int events_ = 0;
  bool expecting_key_ = true;
  std::string key_;
  YamlValue* current_ = nullptr;

  [[noreturn]] static void refuse(const YAML::Mark& mark, std::string message) {
    throw YamlRefusal{mark.line + 1L, std::move(message)};
  }
  void event(const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (anchor != YAML::NullAnchor) refuse(mark, "anchors and aliases are not allowed");
    if (++events_ > kMaxYamlEvents) refuse(mark, "too many values for a map's YAML");
  }
  YamlValue& store(const YAML::Mark& mark) {
    YamlValue& v = values[key_];
    v.line = mark.line + 1L;
    return v;
  }
};

/// The whole trimmed scalar of `key`, or a refusal naming it.
class Keys {
 public:
  Keys(const std::string& file, std::map<std::string, YamlValue> values, long last_line)
      : file_(file), values_(std::move(values)), last_line_(last_line) {}

  bool has(const std::string& key) const { return values_.count(key) != 0; }
  long line(const std::string& key) const {
    const auto it = values_.find(key);
    return it == values_.end() ? last_line_ : it->second.line;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw InputError(file_, line(key), key + ": " + message);
  }
  const YamlValue& get(const std::string& key) const {
    const auto it = values_.find(key);
    if (it == values_.end()) {
      throw InputError(file_, 0,
                       "missing key " + key +
                           " (a map_server map's YAML needs image, "
                           "resolution, origin, occupied_thresh and free_thresh)");
    }
    return it->second;
  }
  std::string scalar(const std::string& key, const char* expected) const {
    const YamlValue& v = get(key);
    if (v.is_null || v.is_sequence || v.items.size() != 1)
      fail(key, std::string("must be ") + expected);
    return v.items.front();
  }
  double number(const std::string& key, const char* expected) const {
    const std::string text = scalar(key, expected);
    const std::optional<double> v = parse_finite(text);
    if (!v) fail(key, std::string("must be ") + expected + ", got " + quote(text));
    return *v;
  }

 private:
  std::string file_;
  std::map<std::string, YamlValue> values_;
  long last_line_;
};

std::string errno_text(int err) {
  return std::generic_category().message(err);
}

/// Reads an unsigned decimal PGM header field after white space and comments.
std::optional<std::int64_t> pgm_field(const std::string& b, std::size_t& at) {
  for (;;) {
    while (at < b.size() && std::isspace(static_cast<unsigned char>(b[at])) != 0) ++at;
    if (at < b.size() && b[at] == '#') {
      while (at < b.size() && b[at] != '\n' && b[at] != '\r') ++at;
      continue;
    }
    break;
  }
  std::int64_t v = 0;
  const std::size_t start = at;
  while (at < b.size() && b[at] >= '0' && b[at] <= '9' && at - start < 10) {
    v = v * 10 + (b[at] - '0');
    ++at;
  }
  if (at == start || (at < b.size() && b[at] >= '0' && b[at] <= '9')) return std::nullopt;
  return v;
}

GreyImage decode_pgm(const std::string& b, const std::string& file, long line) {
  const auto fail = [&](const std::string& what) {
    throw InputError(file, line, "image: " + what);
  };
  std::size_t at = 2;
  const std::optional<std::int64_t> w = pgm_field(b, at), h = pgm_field(b, at),
                                    maxval = pgm_field(b, at);
  if (!w || !h || !maxval || at >= b.size() ||
      std::isspace(static_cast<unsigned char>(b[at])) == 0) {
    fail("truncated or malformed PGM header");
  }
  ++at;  // the single white space character before the pixels
  if (*w < 1 || *h < 1) fail("the PGM has no pixels");
  // Each side at most the cap first (both are at least 1), so the product cannot overflow.
  if (*w > kMaxMapPixels || *h > kMaxMapPixels || *w * *h > kMaxMapPixels) {
    fail("the image has " + std::to_string(*w) + " × " + std::to_string(*h) +
         " pixels; at most 2^24 (16,777,216) are allowed");
  }
  if (*maxval < 1 || *maxval > 65535) fail("the PGM's maximum value must be from 1 to 255");
  if (*maxval > 255) fail("a 16-bit PGM is not supported; save the map as an 8-bit PGM or PNG");
  const auto pixels = static_cast<std::size_t>(*w * *h);
  if (b.size() - at < pixels) {
    fail("truncated PGM: " + std::to_string(b.size() - at) + " of " + std::to_string(pixels) +
         " pixel bytes");
  }
  GreyImage out;
  out.width = static_cast<int>(*w);
  out.height = static_cast<int>(*h);
  out.mean.resize(pixels);
  const double scale = 255.0 / static_cast<double>(*maxval);
  for (std::size_t k = 0; k < pixels; ++k) {
    const auto v = static_cast<unsigned char>(b[at + k]);
    if (v > *maxval) fail("a PGM pixel exceeds the maximum value " + std::to_string(*maxval));
    out.mean[k] = *maxval == 255 ? v : std::round(v * scale);
  }
  return out;
}

/// The first PNG chunk (after the 8-byte signature) whose length runs past the end of `b`, as a
/// message, or "" when every chunk up to IEND (or the end) fits. stb_image sizes its buffers from
/// these lengths: a few bytes claiming a gigabyte chunk would make it allocate one.
std::string png_chunk_overrun(const std::string& b) {
  std::size_t at = 8;
  while (at + 8 <= b.size()) {
    std::uint32_t length = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      length = (length << 8) | static_cast<unsigned char>(b[at + k]);
    }
    const std::string type = b.substr(at + 4, 4);
    if (length > b.size() - at - 8 || b.size() - at - 8 - length < 4) {
      std::string shown;
      for (const char c : type) shown += std::isalpha(static_cast<unsigned char>(c)) ? c : '?';
      return "cannot read the PNG: its " + shown + " chunk claims " + std::to_string(length) +
             " bytes, more than the file holds";
    }
    if (type == "IEND") return "";
    at += 12 + length;
  }
  return "";
}

GreyImage decode_png(const std::string& b, const std::string& file, long line) {
  const auto fail = [&](const std::string& what) {
    throw InputError(file, line, "image: " + what);
  };
  if (b.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) fail("too large");
  if (const std::string overrun = png_chunk_overrun(b); !overrun.empty()) fail(overrun);
  const auto* data = reinterpret_cast<const stbi_uc*>(b.data());
  const int size = static_cast<int>(b.size());
  int w = 0, h = 0, channels = 0;
  if (stbi_info_from_memory(data, size, &w, &h, &channels) == 0) {
    fail(std::string("cannot read the PNG: ") + stbi_failure_reason());
  }
  if (static_cast<std::int64_t>(w) * h > kMaxMapPixels) {
    fail("the image has " + std::to_string(w) + " × " + std::to_string(h) +
         " pixels; at most 2^24 (16,777,216) are allowed");
  }
  if (stbi_is_16_bit_from_memory(data, size) != 0) {
    fail("a 16-bit PNG is not supported; save the map as an 8-bit PNG or PGM");
  }
  stbi_uc* pixels = stbi_load_from_memory(data, size, &w, &h, &channels, 0);
  if (pixels == nullptr) fail(std::string("cannot decode the PNG: ") + stbi_failure_reason());
  const std::unique_ptr<stbi_uc, void (*)(void*)> owner(pixels, &stbi_image_free);
  GreyImage out;
  out.width = w;
  out.height = h;
  const auto count = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  out.mean.resize(count);
  // Grey and grey + alpha: the grey value; RGB and RGBA: the mean of R, G and B.
  const int colours = channels >= 3 ? 3 : 1;
  for (std::size_t k = 0; k < count; ++k) {
    const stbi_uc* p = pixels + k * static_cast<std::size_t>(channels);
    int sum = 0;
    for (int c = 0; c < colours; ++c) sum += p[c];
    out.mean[k] = static_cast<double>(sum) / colours;
  }
  return out;
}

}  // namespace

PixelClass classify_pixel(double mean_value, bool negate, double occupied_thresh,
                          double free_thresh) {
  const double p = negate ? mean_value / 255.0 : (255.0 - mean_value) / 255.0;
  if (p > occupied_thresh) return PixelClass::occupied;
  if (p < free_thresh) return PixelClass::free;
  return PixelClass::unknown;
}

std::string read_regular_file(const std::string& path, std::size_t max_bytes,
                              const std::string& file, long line) {
  const auto fail = [&](const std::string& what) {
    throw InputError(file, line, "image " + path + ": " + what);
  };
  // Non-blocking, so opening a FIFO returns at once; fstat then refuses it like any device.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) fail("cannot open: " + errno_text(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) fail("cannot stat: " + errno_text(errno));
  if (!S_ISREG(st.st_mode)) fail("is not a regular file");
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    fail("is larger than " + std::to_string(max_bytes >> 20) + " MiB");
  }
  std::string bytes(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("cannot read: " + errno_text(errno));
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  bytes.resize(got);
  return bytes;
}

MapYaml read_map_yaml(const std::string& path) {
  std::string text;
  try {
    text = read_regular_file(path, kMaxYamlBytes, path, 0);
  } catch (const InputError& e) {
    // Name the YAML itself rather than "image".
    std::string what = e.what();
    const std::string prefix = "image " + path + ": ";
    if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
    // A YAML that cannot be opened is reported by the file that names it, as for XML.
    if (what.rfind("cannot open", 0) == 0) throw UnreadableFile(path, what);
    throw InputError(path, 0, what);
  }
  FlatMappingHandler handler;
  std::istringstream in(text);
  try {
    YAML::Parser parser(in);
    if (!parser.HandleNextDocument(handler)) throw InputError(path, 0, "the YAML is empty");
  } catch (const YamlRefusal& r) {
    throw InputError(path, r.line, r.message);
  } catch (const YAML::Exception& e) {
    throw InputError(path, e.mark.is_null() ? 0 : e.mark.line + 1L, "not valid YAML: " + e.msg);
  }
  long lines = 1;
  for (char c : text) lines += c == '\n';
  const Keys keys(path, std::move(handler.values), lines);

  MapYaml m;
  const std::string image = std::string(trim_xml_space(keys.scalar("image", "the image's path")));
  if (image.empty()) keys.fail("image", "must be the image's path");
  m.image = (fs::path(path).parent_path() / fs::path(image)).lexically_normal().string();
  m.image_line = keys.line("image");

  m.resolution = keys.number("resolution", "a finite number > 0");
  if (!(m.resolution > 0.0) || m.resolution > kMaxMagnitude) {
    keys.fail("resolution", "must be a finite number > 0 and at most 1000000, got " +
                                quote(keys.scalar("resolution", "")));
  }

  const YamlValue& origin = keys.get("origin");
  if (!origin.is_sequence || origin.items.size() != 3) {
    keys.fail("origin", "must be a list of three numbers [x, y, yaw]");
  }
  double xyz[3];
  for (int k = 0; k < 3; ++k) {
    const std::optional<double> v = parse_finite(origin.items[static_cast<std::size_t>(k)]);
    if (!v || std::abs(*v) > kMaxMagnitude) {
      keys.fail("origin", "must be three finite numbers [x, y, yaw] within ±1000000, got " +
                              quote(origin.items[static_cast<std::size_t>(k)]));
    }
    xyz[k] = *v;
  }
  if (xyz[2] != 0.0) {
    keys.fail("origin", "a yaw other than 0 (" + origin.items[2] +
                            ") is not supported; rotate the image instead");
  }
  m.origin_x = xyz[0];
  m.origin_y = xyz[1];

  if (keys.has("negate")) {
    const std::string v(trim_xml_space(keys.scalar("negate", "0 or 1")));
    if (v != "0" && v != "1") keys.fail("negate", "must be 0 or 1, got " + quote(v));
    m.negate = v == "1";
  }
  if (keys.has("mode")) {
    const std::string v(trim_xml_space(keys.scalar("mode", "trinary or scale")));
    if (v != "trinary" && v != "scale")
      keys.fail("mode", "must be trinary or scale, got " + quote(v));
  }
  m.occupied_thresh = keys.number("occupied_thresh", "a number in [0, 1]");
  m.free_thresh = keys.number("free_thresh", "a number in [0, 1]");
  for (const char* key : {"occupied_thresh", "free_thresh"}) {
    const double v = std::string(key) == "free_thresh" ? m.free_thresh : m.occupied_thresh;
    if (!(v >= 0.0 && v <= 1.0)) {
      keys.fail(key, "must be a number in [0, 1], got " + quote(keys.scalar(key, "")));
    }
  }
  if (!(m.free_thresh < m.occupied_thresh)) {
    keys.fail("free_thresh", "must be less than occupied_thresh (" +
                                 keys.scalar("occupied_thresh", "") + "), got " +
                                 keys.scalar("free_thresh", ""));
  }
  return m;
}

GreyImage decode_map_image(const std::string& bytes, const std::string& file, long line) {
  if (bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] == '5') return decode_pgm(bytes, file, line);
  if (bytes.size() >= 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) {
    return decode_png(bytes, file, line);
  }
  if (bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] == '2') {
    throw InputError(file, line, "image: an ASCII PGM (P2) is not supported; save it as binary P5");
  }
  throw InputError(file, line, "image: not a PGM (P5) or PNG image");
}

ObstacleBitmap load_map(const std::string& yaml_path, UnknownPixels unknown) {
  const MapYaml m = read_map_yaml(yaml_path);
  const GreyImage image = decode_map_image(
      read_regular_file(m.image, kMaxImageBytes, yaml_path, m.image_line), yaml_path, m.image_line);
  ObstacleBitmap out;
  out.columns = image.width;
  out.rows = image.height;
  out.resolution = m.resolution;
  out.origin = {m.origin_x, m.origin_y};
  if (std::abs(m.origin_x) + out.width() > kMaxMagnitude ||
      std::abs(m.origin_y) + out.height() > kMaxMagnitude) {
    throw InputError(yaml_path, m.image_line,
                     "the map's extent reaches beyond ±1000000 units; check resolution");
  }
  out.obstacle.resize(image.mean.size());
  const auto w = static_cast<std::size_t>(image.width);
  for (std::size_t j = 0; j < static_cast<std::size_t>(image.height); ++j) {
    const std::size_t b = static_cast<std::size_t>(image.height) - 1 - j;
    for (std::size_t i = 0; i < w; ++i) {
      const PixelClass c =
          classify_pixel(image.mean[j * w + i], m.negate, m.occupied_thresh, m.free_thresh);
      const bool obstacle = c == PixelClass::occupied ||
                            (c == PixelClass::unknown && unknown == UnknownPixels::obstacle);
      out.obstacle[b * w + i] = obstacle ? 1 : 0;
    }
  }
  return out;
}

}  // namespace scout::io
