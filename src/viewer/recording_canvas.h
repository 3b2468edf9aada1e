#pragma once

// Test support: a Canvas that records what it was asked to draw, for the viewer's no-GL tests
// (scene_test.cpp, map_scene_test.cpp, strategy_overlays_test.cpp).

#include <algorithm>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/draw/recording_draw.h"
#include "viewer/canvas.h"

namespace scout::viewer {

/// Records every call, in order, as the core's RecordingDraw does; a map tile is a "map" shape
/// with points lo, hi and its index as text.
class RecordingCanvas final : public Canvas {
 public:
  using Shape = RecordingDraw::Shape;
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
  void map_tile(std::size_t index, const MapTile& tile, Rgba c) override {
    const Vec2 pts[] = {tile.lo, tile.hi};
    add("map", pts, c);
    shapes.back().text = std::to_string(index);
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

}  // namespace scout::viewer
