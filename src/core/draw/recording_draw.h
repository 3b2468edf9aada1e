#pragma once

// Test support: a DebugDraw that records what it was asked to draw, for the no-GL tests of the
// strategies' overlays and the viewer's scene.

#include <algorithm>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/draw/draw.h"

namespace scout {

/// Records every call, in order.
class RecordingDraw final : public DebugDraw {
 public:
  /// One recorded call.
  struct Shape {
    std::string
        kind;  ///< "convex", "rect" (points lo, hi), "loop", "line", "dot", "text" or "label"
    std::vector<Vec2> points;
    Rgba colour;
    std::string text;  ///< For "text" and "label".
  };
  std::vector<Shape> shapes;

  void fill_convex(std::span<const Vec2> v, Rgba c) override { add("convex", v, c); }
  void fill_rect(Vec2 lo, Vec2 hi, Rgba c) override {
    const Vec2 pts[] = {lo, hi};
    add("rect", pts, c);
  }
  void polyline(std::span<const Vec2> v, Rgba c, float, bool closed) override {
    add(closed ? "loop" : "line", v, c);
  }
  void dot(Vec2 p, float, Rgba c) override {
    const Vec2 pts[] = {p};
    add("dot", pts, c);
  }
  void text(Vec2 p, std::string_view s, Rgba c) override {
    const Vec2 pts[] = {p};
    add("text", pts, c);
    shapes.back().text = std::string(s);
  }
  void label(Vec2 p, std::string_view s, Rgba c) override {
    const Vec2 pts[] = {p};
    add("label", pts, c);
    shapes.back().text = std::string(s);
  }
  /// How many shapes have colour `c`.
  std::size_t count(Rgba c) const {
    return static_cast<std::size_t>(
        std::count_if(shapes.begin(), shapes.end(), [&](const Shape& s) { return s.colour == c; }));
  }
  /// The shapes of one colour, in drawing order.
  std::vector<Shape> of(Rgba c) const {
    std::vector<Shape> out;
    for (const Shape& s : shapes)
      if (s.colour == c) out.push_back(s);
    return out;
  }

 private:
  void add(const char* kind, std::span<const Vec2> v, Rgba c) {
    shapes.push_back({kind, {v.begin(), v.end()}, c, {}});
  }
};

}  // namespace scout
