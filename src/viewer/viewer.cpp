// The interactive viewer: GLFW window, OpenGL 3.3 core context, Dear ImGui. Everything it shows
// comes from SimController and the pure scene code; this file only wires them to the window.
#include "viewer/viewer.h"

#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/behaviour/behaviour.h"
#include "core/sim/simulation.h"
#include "io/atomic_file.h"
#include "io/map.h"
#include "viewer/annotations.h"
#include "viewer/recording.h"
#include "viewer/scene.h"
#include "viewer/screenshot.h"
#include "viewer/session.h"
#include "viewer/view_math.h"

namespace scout::viewer {
namespace {

/// The debug and graph panels float over the world: translucent enough that the robot and the
/// overlays beneath them still show.
constexpr float kPanelAlpha = 0.4f;

ImU32 to_imgui(Rgba c) {
  return IM_COL32(c.r, c.g, c.b, c.a);
}

/// The OpenGL textures of a scene's map tiles, each uploaded when first drawn; deleted with this
/// object, which must go before the window's context does.
class MapTextures {
 public:
  MapTextures() = default;
  MapTextures(const MapTextures&) = delete;
  MapTextures& operator=(const MapTextures&) = delete;
  ~MapTextures() {
    if (!ids_.empty()) glDeleteTextures(static_cast<GLsizei>(ids_.size()), ids_.data());
  }

  /// The texture of tile `index`. Sampled nearest when magnified, so each map pixel stays a
  /// sharp square; linearly when minified, so a one-pixel wall fades rather than vanishes.
  GLuint get(std::size_t index, const MapTile& tile) {
    if (index >= ids_.size()) ids_.resize(index + 1, 0);
    if (ids_[index] == 0) {
      glGenTextures(1, &ids_[index]);
      glBindTexture(GL_TEXTURE_2D, ids_[index]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, tile.columns, tile.rows, 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, tile.rgba.data());
    }
    return ids_[index];
  }

 private:
  std::vector<GLuint> ids_;
};

/// The Canvas on an ImGui draw list, through a world→pixel map.
class ImGuiCanvas final : public Canvas {
 public:
  /// Draws on `list` through `map` into a display of width × height pixels, map tiles with
  /// `textures`.
  ImGuiCanvas(ImDrawList* list, const WorldToPixel& map, int width, int height,
              MapTextures& textures)
      : list_(list),
        map_(map),
        textures_(textures),
        width_(width),
        height_(height),
        dotted_(static_cast<std::size_t>(std::max(width, 0)) *
                static_cast<std::size_t>(std::max(height, 0))) {}

  void fill_convex(std::span<const Vec2> vertices, Rgba colour) override {
    points(vertices);
    // ImGui wants clockwise order on screen for its anti-aliased fringe; the y flip reverses
    // the world's orientation, so reverse counter-clockwise-on-screen input.
    double area = 0;
    for (std::size_t i = 0; i < buffer_.size(); ++i) {
      const ImVec2 a = buffer_[i], b = buffer_[(i + 1) % buffer_.size()];
      area += static_cast<double>(a.x) * b.y - static_cast<double>(b.x) * a.y;
    }
    if (area < 0) std::reverse(buffer_.begin(), buffer_.end());
    list_->AddConvexPolyFilled(buffer_.data(), static_cast<int>(buffer_.size()), to_imgui(colour));
  }
  void fill_rect(Vec2 lo, Vec2 hi, Rgba colour) override {
    const Vec2 a = map_.to_pixel({lo.x, hi.y}), b = map_.to_pixel({hi.x, lo.y});
    list_->AddRectFilled(ImVec2(static_cast<float>(a.x), static_cast<float>(a.y)),
                         ImVec2(static_cast<float>(b.x), static_cast<float>(b.y)),
                         to_imgui(colour));
  }
  void polyline(std::span<const Vec2> pts, Rgba colour, float width_px, bool closed) override {
    if (pts.size() < 2) return;
    points(pts);
    // Long paths hold several points per pixel: keep a point only once it is a pixel from the
    // last kept one (and always the last), which looks the same and tessellates far less.
    std::size_t kept = 1;
    for (std::size_t i = 1; i < buffer_.size(); ++i) {
      const ImVec2 d(buffer_[i].x - buffer_[kept - 1].x, buffer_[i].y - buffer_[kept - 1].y);
      if (d.x * d.x + d.y * d.y >= 1.0f || i + 1 == buffer_.size()) buffer_[kept++] = buffer_[i];
    }
    buffer_.resize(kept);
    if (buffer_.size() < 2) return;
    list_->AddPolyline(buffer_.data(), static_cast<int>(buffer_.size()), to_imgui(colour),
                       closed ? ImDrawFlags_Closed : ImDrawFlags_None, width_px);
  }
  void dot(Vec2 centre, float radius_px, Rgba colour) override {
    const Vec2 p = map_.to_pixel(centre);
    const ImVec2 c(static_cast<float>(p.x), static_cast<float>(p.y));
    const int px = static_cast<int>(std::floor(c.x)), py = static_cast<int>(std::floor(c.y));
    if (px < 0 || py < 0 || px >= width_ || py >= height_) return;  // off screen
    if (radius_px <= 2.0f) {
      // Small dots (mapped points, tens of thousands late in a run) are squares, four vertices
      // and no fringe, and one per pixel: a second square on the same pixel would not show.
      const std::size_t at = static_cast<std::size_t>(py) * static_cast<std::size_t>(width_) +
                             static_cast<std::size_t>(px);
      if (dotted_[at]) return;
      dotted_[at] = true;
      list_->AddRectFilled(ImVec2(c.x - radius_px, c.y - radius_px),
                           ImVec2(c.x + radius_px, c.y + radius_px), to_imgui(colour));
    } else {
      list_->AddCircleFilled(c, radius_px, to_imgui(colour), 8);
    }
  }
  void text(Vec2 at, std::string_view s, Rgba colour) override {
    const Vec2 p = map_.to_pixel(at);
    list_->AddText(ImVec2(static_cast<float>(p.x) + 2, static_cast<float>(p.y) + 1),
                   to_imgui(colour), s.data(), s.data() + s.size());
  }
  void label(Vec2 at, std::string_view s, Rgba colour) override {
    const Vec2 p = map_.to_pixel(at);
    const ImVec2 size = ImGui::CalcTextSize(s.data(), s.data() + s.size());
    const ImVec2 lo(static_cast<float>(p.x) - size.x / 2, static_cast<float>(p.y) - size.y - 2);
    list_->AddRectFilled(ImVec2(lo.x - 3, lo.y - 1), ImVec2(lo.x + size.x + 3, lo.y + size.y + 1),
                         to_imgui(palette::kLabelBox), 3.0f);
    list_->AddText(lo, to_imgui(colour), s.data(), s.data() + s.size());
  }
  void map_tile(std::size_t index, const MapTile& tile, Rgba colour) override {
    // The image's top row at the tile's top edge: the image is stored top row first.
    const Vec2 a = map_.to_pixel({tile.lo.x, tile.hi.y}), b = map_.to_pixel({tile.hi.x, tile.lo.y});
    const auto texture = static_cast<std::intptr_t>(textures_.get(index, tile));
    list_->AddImage(reinterpret_cast<ImTextureID>(texture),
                    ImVec2(static_cast<float>(a.x), static_cast<float>(a.y)),
                    ImVec2(static_cast<float>(b.x), static_cast<float>(b.y)), ImVec2(0, 0),
                    ImVec2(1, 1), to_imgui(colour));
  }

 private:
  ImDrawList* list_;
  const WorldToPixel& map_;
  MapTextures& textures_;
  int width_, height_;
  std::vector<bool> dotted_;  ///< Pixels holding a small square already this frame.
  std::vector<ImVec2> buffer_;

  void points(std::span<const Vec2> pts) {
    buffer_.clear();
    for (Vec2 v : pts) {
      const Vec2 p = map_.to_pixel(v);
      buffer_.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
    }
  }
};

int key_from_glfw(int key) {
  if ((key >= GLFW_KEY_A && key <= GLFW_KEY_Z) || (key >= GLFW_KEY_0 && key <= GLFW_KEY_9))
    return key;
  switch (key) {
    case GLFW_KEY_SPACE:
      return kKeySpace;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
      return '=';
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
      return '-';
    case GLFW_KEY_ESCAPE:
      return kKeyEscape;
    case GLFW_KEY_ENTER:
      return kKeyEnter;
    case GLFW_KEY_BACKSPACE:
      return kKeyBackspace;
    case GLFW_KEY_LEFT:
      return kKeyLeft;
    case GLFW_KEY_RIGHT:
      return kKeyRight;
    case GLFW_KEY_UP:
      return kKeyUp;
    case GLFW_KEY_DOWN:
      return kKeyDown;
    case GLFW_KEY_F5:
      return kKeyF5;
    case GLFW_KEY_F12:
      return kKeyF12;
    default:
      return -1;
  }
}

/// Keys pressed since the last frame, filled by the GLFW callback.
struct KeyQueue {
  std::vector<int> keys;
};

void on_key(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard) return;
  auto* queue = static_cast<KeyQueue*>(glfwGetWindowUserPointer(window));
  if (const int k = key_from_glfw(key); k >= 0) queue->keys.push_back(k);
}

/// Owns GLFW, the window and the ImGui context for the viewer's lifetime.
class Window {
 public:
  Window(int width, int height, const std::string& title, KeyQueue* keys) {
    glfwSetErrorCallback([](int, const char* description) { last_error() = description; });
    if (!glfwInit())
      throw std::runtime_error(
          "no display for the viewer (" + last_error() +
          "); run it under xvfb-run -a, or without the viewer: scout run --headless");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    // A <display> larger than the screen would make the X server and the GL driver allocate
    // buffers of that size (gigabytes): the window is clamped to the screen, then to what the
    // GL implementation can draw into.
    const WindowSize requested{width, height};
    WindowSize screen;
    if (GLFWmonitor* monitor = glfwGetPrimaryMonitor()) {
      if (const GLFWvidmode* mode = glfwGetVideoMode(monitor)) {
        screen = {mode->width, mode->height};
      }
    }
    WindowSize size = clamp_window(requested, screen);
    window_ = glfwCreateWindow(size.width, size.height, title.c_str(), nullptr, nullptr);
    if (!window_) {
      glfwTerminate();
      throw std::runtime_error("no OpenGL 3.3 core context for the viewer (" + last_error() + ")");
    }
    glfwMakeContextCurrent(window_);
    GLint viewport[2] = {0, 0};
    GLint texture = 0;
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
    const WindowSize gl_limit{std::min(viewport[0], texture), std::min(viewport[1], texture)};
    const WindowSize fitted = clamp_window(size, gl_limit);
    if (fitted != size) {
      glfwSetWindowSize(window_, fitted.width, fitted.height);
      size = fitted;
    }
    if (size != requested) {
      std::fprintf(stderr,
                   "scout: view: <display> %d × %d is larger than the display supports (screen "
                   "%d × %d, GL %d × %d); the window is %d × %d\n",
                   requested.width, requested.height, screen.width, screen.height, gl_limit.width,
                   gl_limit.height, size.width, size.height);
    }
    glfwSetWindowUserPointer(window_, keys);
    glfwSetKeyCallback(window_, on_key);  // before ImGui's backend, which chains to it
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsLight();
    // Obstacles are drawn as triangles; anti-aliased fills would leave seams between them.
    ImGui::GetStyle().AntiAliasedFill = false;
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
  }
  ~Window() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;
  GLFWwindow* get() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
  static std::string& last_error() {
    static std::string e = "unknown GLFW error";
    return e;
  }
};

/// The back buffer just rendered, as a PNG.
std::string capture_png(int width, int height) {
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) *
                                   static_cast<std::size_t>(height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  return encode_png(pixels, width, height, true);
}

/// Places a floating panel `margin` pixels from the window's top-left (or bottom-left) corner,
/// and keeps it off the robot: while it would hide the robot there and the mirrored corner on
/// the right would not, it moves there, and back likewise (panel_on_right). Once the user drags
/// it elsewhere (or resizes a panel that does not size itself) it stays as they left it.
class PanelPlacer {
 public:
  /// `first_height`: the height the panel is first given (bottom panels start above it);
  /// `auto_size`: the panel sizes itself to its contents, so a new size is not the user's.
  PanelPlacer(float margin, bool bottom, float first_height, bool auto_size)
      : margin_(margin), bottom_(bottom), first_height_(first_height), auto_size_(auto_size) {}

  /// Before the panel's Begin.
  void place(const PixelRect& robot) {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    if (!known_) {
      ImGui::SetNextWindowPos(
          ImVec2(margin_, bottom_ ? display.y - first_height_ - margin_ : margin_),
          ImGuiCond_FirstUseEver);
      return;
    }
    if (user_moved_) return;
    const ImVec2 left = corner(display, false), right = corner(display, true);
    const bool on_right = panel_on_right(right_, rect(left), rect(right), robot);
    const ImVec2 want = on_right ? right : left;
    if (on_right != right_ || want.x != placed_.x || want.y != placed_.y) {
      ImGui::SetNextWindowPos(want, ImGuiCond_Always);
      placed_ = want;
      right_ = on_right;
    }
  }
  /// Inside the panel, after its Begin: where and how large ImGui made it.
  void record() {
    const ImVec2 pos = ImGui::GetWindowPos();
    const ImVec2 size = ImGui::GetWindowSize();
    if (known_ && (std::abs(pos.x - placed_.x) > 0.5f || std::abs(pos.y - placed_.y) > 0.5f))
      user_moved_ = true;
    if (known_ && !auto_size_ &&
        (std::abs(size.x - size_.x) > 0.5f || std::abs(size.y - size_.y) > 0.5f))
      user_moved_ = true;
    if (!known_) placed_ = pos;
    known_ = true;
    size_ = size;
    shown_ = {pos.x, pos.y, size.x, size.y};
  }
  /// Where the panel was last drawn (after record()).
  const PixelRect& shown() const { return shown_; }

 private:
  float margin_;
  bool bottom_;
  float first_height_;
  bool auto_size_;
  bool known_ = false, user_moved_ = false, right_ = false;
  ImVec2 placed_, size_;
  PixelRect shown_;

  ImVec2 corner(const ImVec2& display, bool right) const {
    return ImVec2(right ? display.x - size_.x - margin_ : margin_,
                  bottom_ ? display.y - size_.y - margin_ : margin_);
  }
  PixelRect rect(const ImVec2& at) const { return {at.x, at.y, size_.x, size_.y}; }
};

/// The robot's box on screen, true and believed footprints, with a few pixels to spare.
PixelRect robot_box(const Pose& pose, const Pose& belief, const RobotParams& robot,
                    const WorldToPixel& map) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Pose& p : {pose, belief}) {
    for (Vec2 v : footprint(p, robot.width, robot.height)) {
      const Vec2 q = map.to_pixel(v);
      x0 = std::min(x0, q.x), y0 = std::min(y0, q.y);
      x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
    }
  }
  constexpr double kSpare = 6;
  return {x0 - kSpare, y0 - kSpare, x1 - x0 + 2 * kSpare, y1 - y0 + 2 * kSpare};
}

constexpr float kGraphWidth = 340, kGraphHeight = 200;

void draw_graph(std::span<const MapSample> samples, PanelPlacer& placer, const PixelRect& robot) {
  placer.place(robot);
  ImGui::SetNextWindowSize(ImVec2(kGraphWidth, kGraphHeight), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(kPanelAlpha);
  if (!ImGui::Begin("Graph: completeness, accuracy, coverage")) {
    ImGui::End();
    return;
  }
  placer.record();
  const GraphAxis x_axis = graph_x_axis(samples.empty() ? 0.0 : samples.back().time);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float left = 34, bottom = 30, top = 16;
  const ImVec2 p0(origin.x + left, origin.y + top);
  const ImVec2 p1(origin.x + avail.x - 6, origin.y + avail.y - bottom);
  if (p1.x > p0.x + 10 && p1.y > p0.y + 10) {
    const ImU32 axis = IM_COL32(60, 60, 60, 255), faint = IM_COL32(200, 200, 200, 255);
    auto px = [&](double t) { return p0.x + static_cast<float>(t / x_axis.max) * (p1.x - p0.x); };
    auto py = [&](double v) { return p1.y - static_cast<float>(v) * (p1.y - p0.y); };
    char label[32];
    for (int k = 0; k <= 4; ++k) {
      const double v = k * 0.25;
      dl->AddLine(ImVec2(p0.x, py(v)), ImVec2(p1.x, py(v)), faint);
      std::snprintf(label, sizeof label, "%.2g", v);
      dl->AddText(ImVec2(origin.x, py(v) - 7), axis, label);
    }
    for (double t = 0; t <= x_axis.max + 1e-9; t += x_axis.tick) {
      dl->AddLine(ImVec2(px(t), p1.y), ImVec2(px(t), p1.y + 4), axis);
      std::snprintf(label, sizeof label, "%g", t);
      dl->AddText(ImVec2(px(t) - 6, p1.y + 5), axis, label);
    }
    dl->AddRect(p0, p1, axis);
    dl->AddText(ImVec2((p0.x + p1.x) / 2 - 40, p1.y + 16), axis, "simulated time (s)");
    std::vector<ImVec2> c, a, v;
    for (const MapSample& s : samples) {
      c.emplace_back(px(s.time), py(s.completeness));
      a.emplace_back(px(s.time), py(s.accuracy));
      v.emplace_back(px(s.time), py(s.coverage));
    }
    dl->AddPolyline(c.data(), static_cast<int>(c.size()), to_imgui(palette::kCompleteness), 0, 2);
    dl->AddPolyline(a.data(), static_cast<int>(a.size()), to_imgui(palette::kAccuracy), 0, 2);
    dl->AddPolyline(v.data(), static_cast<int>(v.size()), to_imgui(palette::kCoverage), 0, 2);
    dl->AddText(ImVec2(p0.x + 4, origin.y), to_imgui(palette::kCompleteness), "completeness");
    dl->AddText(ImVec2(p0.x + 110, origin.y), to_imgui(palette::kAccuracy), "accuracy");
    dl->AddText(ImVec2(p0.x + 190, origin.y), to_imgui(palette::kCoverage), "coverage");
  }
  ImGui::Dummy(avail);
  ImGui::End();
}

void draw_debug(const SimController& controller, PanelPlacer& placer, const PixelRect& robot) {
  placer.place(robot);
  ImGui::SetNextWindowBgAlpha(kPanelAlpha);
  if (ImGui::Begin("Debug", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    placer.record();
    for (const std::string& line : debug_lines(controller)) ImGui::TextUnformatted(line.c_str());
  }
  ImGui::End();
}

ImVec2 im(double x, double y) {
  return ImVec2(static_cast<float>(x), static_cast<float>(y));
}

/// The title strip and the legend with its scale bar (docs/viewer.md), each where it covers
/// neither the robot nor a panel in `avoid` (or, failing that, not the robot), on the
/// foreground so screenshots hold them.
void draw_annotations(const TitleInfo& title, const OverlaySet& on, const WorldToPixel& map,
                      const PixelRect& viewport, const PixelRect& robot,
                      std::vector<PixelRect> avoid) {
  const StrategyInfo* strategy = find_strategy(title.strategy);
  const std::span<const DrawLayer> layers =
      strategy ? std::span<const DrawLayer>(strategy->layers) : std::span<const DrawLayer>();
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const ImGuiIO& io = ImGui::GetIO();
  const ImU32 box = to_imgui(palette::kAnnotationBox), ink = to_imgui(palette::kAnnotationText);
  const float line = ImGui::GetTextLineHeight();
  constexpr double kMargin = 6, kPad = 5;
  if (on.on(Overlay::title)) {
    const std::string text = title_text(title);
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    const auto at = place_annotation(
        title_candidates(viewport, size.x + 2 * kPad, size.y + 2 * kPad, kMargin), robot, avoid);
    if (at) {
      dl->AddRectFilled(im(at->x, at->y), im(at->x + at->width, at->y + at->height), box, 3.0f);
      dl->AddText(im(at->x + kPad, at->y + kPad), ink, text.c_str());
      avoid.push_back(*at);
    }
  }
  if (!on.on(Overlay::legend)) return;
  const std::vector<LegendEntry> entries = legend_entries(on, layers);
  constexpr double kSwatch = 12, kBarMax = 120;
  const double row = line + 3;
  double label_width = 0;
  for (const LegendEntry& e : entries)
    label_width =
        std::max(label_width, static_cast<double>(ImGui::CalcTextSize(e.label.c_str()).x));
  const auto bar = scale_bar(map.scale(), kBarMax);
  const double width = std::max(kSwatch + 6 + label_width, bar ? kBarMax : 0.0) + 2 * kPad;
  const double height =
      static_cast<double>(entries.size()) * row + (bar ? line + 10 : 0.0) + 2 * kPad;
  const auto at = place_annotation(
      legend_candidates(io.DisplaySize.x, io.DisplaySize.y, width, height, kMargin), robot, avoid);
  if (!at) return;
  dl->AddRectFilled(im(at->x, at->y), im(at->x + width, at->y + height), box, 3.0f);
  double y = at->y + kPad;
  const double x = at->x + kPad;
  for (const LegendEntry& e : entries) {
    const double cy = y + line / 2;
    const ImU32 c = to_imgui(e.colour);
    switch (e.swatch) {
      case Swatch::fill:
        dl->AddRectFilled(im(x, cy - kSwatch / 2), im(x + kSwatch, cy + kSwatch / 2), c);
        break;
      case Swatch::outline:
        dl->AddRect(im(x + 1, cy - kSwatch / 2 + 1), im(x + kSwatch - 1, cy + kSwatch / 2 - 1), c,
                    0.0f, 0, 2.0f);
        break;
      case Swatch::line:
        dl->AddLine(im(x, cy), im(x + kSwatch, cy), c, 2.0f);
        break;
      case Swatch::dot:
        dl->AddCircleFilled(im(x + kSwatch / 2, cy), 3.0f, c, 8);
        break;
      case Swatch::none:
        break;
    }
    dl->AddText(im(x + kSwatch + 6, y), ink, e.label.c_str());
    y += row;
  }
  if (bar) {
    const std::string text = scale_label(bar->units);
    dl->AddText(im(x, y), ink, text.c_str());
    const double by = y + line + 4;
    dl->AddLine(im(x, by), im(x + bar->pixels, by), ink, 2.0f);
    dl->AddLine(im(x, by - 4), im(x, by + 2), ink, 1.0f);
    dl->AddLine(im(x + bar->pixels, by - 4), im(x + bar->pixels, by + 2), ink, 1.0f);
  }
}

/// The replay's panel: where it is in the trace, a slider to seek, pause, step and speed.
void draw_replay_panel(ReplayController& replay, PanelPlacer& placer, const PixelRect& robot) {
  placer.place(robot);
  ImGui::SetNextWindowBgAlpha(kPanelAlpha);
  if (ImGui::Begin("Replay", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    placer.record();
    for (const std::string& line : replay_lines(replay)) ImGui::TextUnformatted(line.c_str());
    std::uint64_t at = replay.position();
    const std::uint64_t lo = 0, hi = replay.last();
    ImGui::SetNextItemWidth(260);
    if (ImGui::SliderScalar("step", ImGuiDataType_U64, &at, &lo, &hi)) replay.seek(at);
    if (ImGui::Button(replay.paused() ? "Play" : "Pause")) replay.toggle_pause();
    ImGui::SameLine();
    if (ImGui::Button("Step")) {
      replay.set_paused(true);
      replay.single_step();
    }
    for (Speed sp : {Speed::x1, Speed::x2, Speed::x5, Speed::x10, Speed::max}) {
      ImGui::SameLine();
      if (ImGui::RadioButton(std::string(label(sp)).c_str(), replay.speed() == sp))
        replay.set_speed(sp);
    }
  }
  ImGui::End();
}

/// The right-click menu: every control and overlay, each with its key.
void context_menu(ViewerSession& session) {
  if (!ImGui::BeginPopupContextVoid("menu")) return;
  SimController& controller = session.controller();
  auto item = [&](const char* text, Action a, bool selected = false, bool enabled = true,
                  Speed s = Speed::x1) {
    if (ImGui::MenuItem(text, std::string(shortcut_label(a, s)).c_str(), selected, enabled))
      session.apply(KeyBinding{a, s});
  };
  item(controller.paused() ? "Resume" : "Pause", Action::toggle_pause);
  item("Single step", Action::single_step, false, controller.paused());
  item("Restart test", Action::restart);
  item("Next test", Action::next_test);
  if (ImGui::BeginMenu("Speed")) {
    for (Speed s : {Speed::x1, Speed::x2, Speed::x5, Speed::x10, Speed::max})
      item(std::string(label(s)).c_str(), Action::set_speed, controller.speed() == s, true, s);
    ImGui::EndMenu();
  }
  ImGui::Separator();
  for (const OverlayInfo& o : overlay_table()) {
    const char key[2] = {o.key, 0};
    if (ImGui::MenuItem(std::string(o.label).c_str(), key, session.overlays().on(o.overlay)))
      session.apply(KeyBinding{Action::toggle_overlay, Speed::x1, o.overlay});
  }
  ImGui::Separator();
  item("Screenshot", Action::screenshot);
  item("Export map", Action::export_map);
  item("Reset view", Action::reset_view);
  item("Quit", Action::quit);
  ImGui::EndPopup();
}

}  // namespace

bool display_available() {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  if (!(x && *x) && !(w && *w)) return false;
  // A variable naming no reachable server is no display either: try to connect.
  glfwSetErrorCallback(nullptr);
  if (!glfwInit()) return false;
  glfwTerminate();
  return true;
}

namespace {

/// The simulated seconds a frame advances: a recording's fixed interval (after a few frames at
/// the start for ImGui to size its panels, which advance nothing), else the wall time since the
/// last frame (none for the first). `frames` counts the frames before this one.
double frame_interval(const Recorder* recorder, std::uint64_t frames, int settle_frames, double now,
                      double last) {
  if (recorder)
    return frames <= static_cast<std::uint64_t>(settle_frames) ? 0.0 : recorder->interval();
  return frames == 0 ? 0.0 : now - last;
}

/// The mouse's wheel zooms the camera about the pointer and a left drag pans it, unless ImGui
/// has the mouse.
void mouse_camera(const ImGuiIO& io, const PixelRect& viewport, Camera& camera, double world_w,
                  double world_h, Vec2 lower_left, Vec2 world_centre) {
  if (io.WantCaptureMouse || viewport.width <= 0) return;
  const WorldToPixel map(viewport, world_w, world_h, camera, lower_left);
  if (io.MouseWheel != 0) {
    const Vec2 anchor = map.to_world({io.MousePos.x, io.MousePos.y});
    camera.zoom_about(std::pow(1.15, io.MouseWheel), anchor, world_centre);
  }
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    camera.pan.x -= io.MouseDelta.x / map.scale();
    camera.pan.y += io.MouseDelta.y / map.scale();
  }
}

/// Starts the world's drawing on ImGui's background list: clipped to the viewport, on the
/// background colour. end_world() pops the clip.
void begin_world(ImDrawList* bg, const PixelRect& viewport) {
  const ImVec2 v0(static_cast<float>(viewport.x), static_cast<float>(viewport.y));
  const ImVec2 v1(static_cast<float>(viewport.x + viewport.width),
                  static_cast<float>(viewport.y + viewport.height));
  bg->PushClipRect(v0, v1, false);
  bg->AddRectFilled(v0, v1, to_imgui(palette::kBackground));
}
void end_world(ImDrawList* bg) {
  bg->PopClipRect();
}

/// Renders the frame ImGui built into the window's framebuffer, letterbox first; returns the
/// framebuffer's size in pixels.
std::pair<int, int> render_frame(GLFWwindow* window) {
  ImGui::Render();
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(window, &fb_w, &fb_h);
  glViewport(0, 0, fb_w, fb_h);
  const Rgba bar = palette::kLetterbox;
  glClearColor(bar.r / 255.0f, bar.g / 255.0f, bar.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return {fb_w, fb_h};
}

/// Saves the framebuffer as PNG `path` (an F12 screenshot) and says so on stdout.
void save_screenshot(const std::string& path, int fb_w, int fb_h) {
  write_png(path, capture_png(fb_w, fb_h));
  std::printf("screenshot: %s\n", path.c_str());
  std::fflush(stdout);
}

/// The viewer on a recorded trace (docs/viewer.md#replay): the same window, canvas, overlays,
/// annotations and graph, the state read from the trace by a ReplayController.
int run_replay(const ViewerOptions& options, Recorder* recorder) {
  const io::Config& config = options.config;
  const auto spec = std::make_shared<const ScenarioSpec>(config.scenario);
  const auto env = build_environment(spec->environment);
  const double world_w = spec->environment.width, world_h = spec->environment.height;
  const Vec2 lower_left = env->lower_left();
  const Vec2 world_centre{lower_left.x + world_w / 2, lower_left.y + world_h / 2};
  std::optional<io::AtomicFile> shot;
  if (!options.screenshot.empty()) shot.emplace(options.screenshot);

  KeyQueue keys;
  const std::string title = "Scout — replay of " + options.replay->path + " — " + spec->strategy;
  Window window(config.display.width, config.display.height, title, &keys);
  const bool batch = options.at || recorder != nullptr;
  glfwSwapInterval(batch ? 0 : 1);

  ReplayController replay(options.replay, *spec);
  replay.set_speed(recorder ? Speed::x1 : options.speed);
  OverlaySet overlays = options.overlays.value_or(OverlaySet::from_config(config.display.overlays));
  Camera camera;
  const SceneCache cache(*env);
  MapTextures map_textures;
  PanelPlacer debug_panel(10, false, 0, true), graph_panel(10, true, kGraphHeight, false);
  int screenshots = 0;
  const std::uint64_t end =
      options.at ? static_cast<std::uint64_t>(std::llround(*options.at * spec->step_rate))
                 : replay.last();
  if (options.at && !recorder) {
    replay.seek(static_cast<std::uint64_t>(std::llround(*options.at * spec->step_rate)));
    replay.set_paused(true);
  }
  const auto wall_start = std::chrono::steady_clock::now();
  std::uint64_t frames = 0;
  int settled = 0;
  constexpr int kSettleFrames = 2;
  double last = glfwGetTime();
  bool quit = false;
  while (!glfwWindowShouldClose(window.get()) && !quit) {
    glfwPollEvents();
    const double now = glfwGetTime();
    const double frame_seconds = frame_interval(recorder, frames, kSettleFrames, now, last);
    last = now;
    ++frames;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const ImGuiIO& io = ImGui::GetIO();
    const PixelRect viewport = fit_aspect(io.DisplaySize.x, io.DisplaySize.y, world_w, world_h);
    bool screenshot = false;
    if (!batch) {
      for (int k : keys.keys) {
        const auto b = binding_for_key(k);
        if (!b) continue;
        if (apply_camera(b->action, camera, world_w, world_h, world_centre)) continue;
        switch (b->action) {
          case Action::toggle_pause:
            replay.toggle_pause();
            break;
          case Action::single_step:
            replay.single_step();
            break;
          case Action::restart:
            replay.seek(0);
            break;
          case Action::set_speed:
            replay.set_speed(b->speed);
            break;
          case Action::toggle_overlay:
            overlays.toggle(b->overlay);
            break;
          case Action::screenshot:
            screenshot = true;
            break;
          case Action::quit:
            quit = true;
            break;
          default:  // next test and map export: a trace holds one test and no map
            break;
        }
      }
      mouse_camera(io, viewport, camera, world_w, world_h, lower_left, world_centre);
    }
    keys.keys.clear();
    replay.frame(frame_seconds);
    if (recorder && replay.position() > end) replay.seek(end);

    ImDrawList* bg = ImGui::GetBackgroundDrawList();
    begin_world(bg, viewport);
    const WorldToPixel map(viewport, world_w, world_h, camera, lower_left);
    ImGuiCanvas canvas(bg, map, static_cast<int>(io.DisplaySize.x),
                       static_cast<int>(io.DisplaySize.y), map_textures);
    draw_replay(replay, *env, *spec, overlays, cache, canvas);
    end_world(bg);
    const PixelRect robot = robot_box(replay.pose(), replay.belief(), spec->robot, map);
    std::vector<PixelRect> panels;
    if (overlays.on(Overlay::debug)) {
      draw_replay_panel(replay, debug_panel, robot);
      panels.push_back(debug_panel.shown());
    }
    if (overlays.on(Overlay::graph)) {
      draw_graph(replay.samples(), graph_panel, robot);
      panels.push_back(graph_panel.shown());
    }
    const TitleInfo title_info{"replay of " + options.replay->path, spec->strategy, spec->base_seed,
                               options.first_test, replay.time()};
    draw_annotations(title_info, replay_drawn(overlays), map, viewport, robot, std::move(panels));

    const auto [fb_w, fb_h] = render_frame(window.get());
    if (screenshot) {
      save_screenshot("scout-replay-step" + std::to_string(replay.position()) + "-" +
                          std::to_string(screenshots++) + ".png",
                      fb_w, fb_h);
    }
    bool finished = false;
    if (recorder) {
      if (frames > kSettleFrames) recorder->write(capture_png(fb_w, fb_h));
      finished = frames > kSettleFrames && replay.position() >= std::min(end, replay.last());
    } else {
      finished = options.at && ++settled > kSettleFrames;
    }
    if (finished) {
      if (shot) {
        shot->write(capture_png(fb_w, fb_h));
        shot->commit();
      }
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      std::printf(
          "view: replay at step %llu of %llu (%.3f s simulated), %llu frames in %.3f s "
          "wall, %d × %d pixels\n",
          static_cast<unsigned long long>(replay.position()),
          static_cast<unsigned long long>(replay.last()), replay.time(),
          static_cast<unsigned long long>(frames), wall, fb_w, fb_h);
      std::fflush(stdout);
      break;
    }
    glfwSwapBuffers(window.get());
  }
  return 0;
}

/// The viewer on a live run (docs/viewer.md).
int run_live(const ViewerOptions& options, Recorder* recorder) {
  const io::Config& config = options.config;
  // The occupancy overlay and the export key need the map whatever the run reads.
  ScenarioSpec viewed = config.scenario;
  viewed.build_occupancy = true;
  const auto spec = std::make_shared<const ScenarioSpec>(std::move(viewed));
  const auto env = build_environment(spec->environment);
  const double world_w = spec->environment.width, world_h = spec->environment.height;
  const Vec2 lower_left = env->lower_left();  // a map world's origin; (0, 0) for polygons
  const Vec2 world_centre{lower_left.x + world_w / 2, lower_left.y + world_h / 2};

  // Opened first, so an unwritable path fails before any window appears and a failed run leaves
  // no partial file.
  std::optional<io::AtomicFile> shot;
  if (!options.screenshot.empty()) shot.emplace(options.screenshot);

  KeyQueue keys;
  const std::string title = "Scout — " + config.path + " — " + spec->strategy;
  Window window(config.display.width, config.display.height, title, &keys);
  // A run to a time or a recording is a batch job: no vsync, no input.
  const bool batch = options.at || recorder != nullptr;
  glfwSwapInterval(batch ? 0 : 1);

  ViewerSession session(SimController(spec, env, options.first_test),
                        options.overlays.value_or(OverlaySet::from_config(config.display.overlays)),
                        world_w, world_h, lower_left);
  SimController& controller = session.controller();
  const SceneCache cache(*env);
  MapTextures map_textures;  // after the window: deleted while its context still exists
  PanelPlacer debug_panel(10, false, 0, true), graph_panel(10, true, kGraphHeight, false);
  int screenshots = 0;
  controller.set_speed(recorder ? Speed::x1 : options.speed);
  const std::optional<std::uint64_t> stop_step =
      options.at
          ? std::optional(static_cast<std::uint64_t>(std::llround(*options.at * spec->step_rate)))
          : std::nullopt;
  controller.stop_at(stop_step);

  const auto wall_start = std::chrono::steady_clock::now();
  std::uint64_t frames = 0;
  int settled = 0;
  constexpr int kSettleFrames = 2;
  double last = glfwGetTime();
  while (!glfwWindowShouldClose(window.get()) && !session.quit_requested()) {
    glfwPollEvents();
    const double now = glfwGetTime();
    // A recording's frames are a fixed simulated interval apart, never the wall clock's.
    const double frame_seconds = frame_interval(recorder, frames, kSettleFrames, now, last);
    last = now;
    ++frames;

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const ImGuiIO& io = ImGui::GetIO();
    const PixelRect viewport = fit_aspect(io.DisplaySize.x, io.DisplaySize.y, world_w, world_h);

    // A run to a time (--at) is a batch job: it takes no input, so nothing can stop it early.
    if (!batch) {
      for (int k : keys.keys) session.press(k);
    }
    keys.keys.clear();
    if (!batch)
      mouse_camera(io, viewport, session.camera(), world_w, world_h, lower_left, world_centre);
    if (!batch) context_menu(session);

    controller.frame(frame_seconds);
    if (frames % 30 == 0) {
      // The speed and the real-time factor achieved, visible whatever overlays are on.
      char status[128];
      std::snprintf(status, sizeof status, " — test %llu — %s%s, %s",
                    static_cast<unsigned long long>(controller.test_index()),
                    std::string(label(controller.speed())).c_str(),
                    controller.paused() ? " paused" : "", controller.rates().text().c_str());
      glfwSetWindowTitle(window.get(), (title + status).c_str());
    }
    const Simulation& sim = controller.sim();
    if (!batch && sim.finished() && !controller.paused() &&
        controller.test_index() + 1 < static_cast<std::uint64_t>(config.tests)) {
      controller.next_test();  // the seed's automation: the config's tests in sequence
    }

    ImDrawList* bg = ImGui::GetBackgroundDrawList();
    begin_world(bg, viewport);
    const WorldToPixel map(viewport, world_w, world_h, session.camera(), lower_left);
    ImGuiCanvas canvas(bg, map, static_cast<int>(io.DisplaySize.x),
                       static_cast<int>(io.DisplaySize.y), map_textures);
    draw_world(controller, session.overlays(), cache, canvas);
    end_world(bg);
    const PixelRect robot =
        robot_box(controller.sim().pose(), controller.sim().behaviour().belief(), spec->robot, map);
    std::vector<PixelRect> panels;
    if (session.overlays().on(Overlay::debug)) {
      draw_debug(controller, debug_panel, robot);
      panels.push_back(debug_panel.shown());
    }
    if (session.overlays().on(Overlay::graph)) {
      draw_graph(controller.sim().samples(), graph_panel, robot);
      panels.push_back(graph_panel.shown());
    }
    const TitleInfo title_info{config.path, spec->strategy, spec->base_seed,
                               controller.test_index(), controller.sim().metrics().sim_time};
    draw_annotations(title_info, session.overlays(), map, viewport, robot, std::move(panels));

    const auto [fb_w, fb_h] = render_frame(window.get());

    const Simulation& shown = controller.sim();
    // ImGui sizes a new window during its first frames: a run to a time renders a few frames
    // more (paused, so the simulation stays where it is) before it captures.
    const bool done = (stop_step && shown.metrics().steps >= *stop_step) || shown.finished();
    if (stop_step && done) ++settled;
    bool at_reached = settled > kSettleFrames;
    if (recorder) {
      if (frames > kSettleFrames) recorder->write(capture_png(fb_w, fb_h));
      at_reached = frames > kSettleFrames && done;
    }
    if (session.take_screenshot_request()) {
      save_screenshot("scout-test" + std::to_string(controller.test_index()) + "-step" +
                          std::to_string(shown.metrics().steps) + "-" +
                          std::to_string(screenshots++) + ".png",
                      fb_w, fb_h);
    }
    if (session.take_map_export_request()) {
      // The run's maps as `run --map-out` writes them (docs/formats.md), in the working folder.
      const std::string prefix = "scout-test" + std::to_string(controller.test_index()) + "-step" +
                                 std::to_string(shown.metrics().steps) + "-map";
      io::write_map(prefix, shown);
      std::printf("map: %s.json, %s.pgm, %s.yaml\n", prefix.c_str(), prefix.c_str(),
                  prefix.c_str());
      std::fflush(stdout);
    }
    if (at_reached) {
      if (shot) {
        shot->write(capture_png(fb_w, fb_h));
        shot->commit();
      }
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      const double simulated = shown.metrics().sim_time;
      std::printf(
          "view: %llu frames in %.3f s wall (%.1f fps), %.3f s simulated (%.1f× real time), "
          "speed %s, %d × %d pixels\n",
          static_cast<unsigned long long>(frames), wall,
          wall > 0 ? static_cast<double>(frames) / wall : 0.0, simulated,
          wall > 0 ? simulated / wall : 0.0, std::string(label(controller.speed())).c_str(), fb_w,
          fb_h);
      std::fflush(stdout);
      break;
    }
    glfwSwapBuffers(window.get());
  }
  return 0;
}

}  // namespace

int run_viewer(const ViewerOptions& options) {
  // Checked before any window opens: ffmpeg for an MP4, a new or empty folder for frames.
  std::optional<Recorder> recorder;
  if (!options.record.empty()) recorder.emplace(options.record, options.record_fps);
  const int code = options.replay ? run_replay(options, recorder ? &*recorder : nullptr)
                                  : run_live(options, recorder ? &*recorder : nullptr);
  if (recorder) {
    recorder->finish();
    std::printf("record: %llu frames at %d per simulated second in %s\n",
                static_cast<unsigned long long>(recorder->frames()), recorder->fps(),
                recorder->target().c_str());
    std::fflush(stdout);
  }
  return code;
}

}  // namespace scout::viewer
