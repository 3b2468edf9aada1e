#include "core/geometry/polygon.h"

#include <gtest/gtest.h>

#include <vector>

namespace scout {
namespace {

using V = std::vector<Vec2>;

TEST(Polygon, SignedAreaFollowsOrientation) {
  const V ccw{{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  EXPECT_EQ(signed_area(ccw), 12.0);
  const V cw{{0, 0}, {0, 3}, {4, 3}, {4, 0}};
  EXPECT_EQ(signed_area(cw), -12.0);
}

TEST(Polygon, ValidPolygonsHaveNoDefect) {
  EXPECT_FALSE(polygon_defect(V{{0, 0}, {1, 0}, {0, 1}}));
  EXPECT_FALSE(polygon_defect(V{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}));
  // A vertex in the middle of a straight edge is allowed.
  EXPECT_FALSE(polygon_defect(V{{0, 0}, {1, 0}, {2, 0}, {2, 2}}));
}

TEST(Polygon, DefectsAreNamed) {
  EXPECT_NE(polygon_defect(V{{0, 0}, {1, 0}})->find("at least 3"), std::string::npos);
  EXPECT_NE(polygon_defect(V{{0, 0}, {1, 1}, {2, 2}})->find("zero area"), std::string::npos);
  EXPECT_NE(polygon_defect(V{{0, 0}, {4, 4}, {4, 0}, {0, 2}})->find("not simple"),
            std::string::npos);  // bow-tie
  EXPECT_NE(polygon_defect(V{{0, 0}, {1, 0}, {1, 0}, {0, 1}})->find("coincide"), std::string::npos);
  EXPECT_NE(polygon_defect(V{{0, 0}, {NAN, 0}, {0, 1}})->find("finite"), std::string::npos);
  // A spike folding back along its own edge.
  EXPECT_NE(polygon_defect(V{{0, 0}, {4, 0}, {4, 2}, {4, 1}, {0, 2}})->find("not simple"),
            std::string::npos);
  // A vertex touching a non-adjacent edge.
  EXPECT_NE(polygon_defect(V{{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}})->find("not simple"),
            std::string::npos);
}

TEST(Polygon, StrictlyInsideExcludesBoundary) {
  const V u{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};  // a U
  EXPECT_TRUE(strictly_inside(u, {0.5, 2}));
  EXPECT_FALSE(strictly_inside(u, {1.5, 2}));  // in the pocket
  EXPECT_FALSE(strictly_inside(u, {0, 1}));    // on an edge
  EXPECT_FALSE(strictly_inside(u, {3, 3}));    // on a vertex
  EXPECT_TRUE(strictly_inside(u, {1.5, 0.5}));
  EXPECT_FALSE(strictly_inside(u, {1.5, 1}));  // on the pocket's floor
}

TEST(Polygon, IntersectionAreaOfSquares) {
  const V a{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const V b{{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  EXPECT_DOUBLE_EQ(intersection_area(b, a), 1.0);
  const V far{{5, 5}, {6, 5}, {6, 6}};
  EXPECT_EQ(intersection_area(far, a), 0.0);
  // Concave subject: a U over a square covering its pocket. U area 7, the square [1,2]x[1,3] is
  // the pocket itself, so the overlap is 0; the square [0,3]x[2,3] overlaps both arms: 2.
  const V u{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_NEAR(intersection_area(u, V{{1, 1}, {2, 1}, {2, 3}, {1, 3}}), 0.0, 1e-15);
  EXPECT_NEAR(intersection_area(u, V{{0, 2}, {3, 2}, {3, 3}, {0, 3}}), 2.0, 1e-15);
}

bool overlaps(const V& convex, const V& poly) {
  return convex_overlaps(convex, bounds_of(convex), poly, bounds_of(poly));
}

TEST(ConvexOverlaps, GeneralCases) {
  const V r{{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_TRUE(overlaps(r, V{{1, 0.5}, {3, 0.5}, {3, 3}}));          // corner crossing
  EXPECT_TRUE(overlaps(r, V{{0.5, 0.2}, {0.6, 0.2}, {0.6, 0.3}}));  // contained
  EXPECT_TRUE(overlaps(r, V{{-1, -1}, {5, -1}, {5, 5}, {-1, 5}}));  // contains the robot
  EXPECT_FALSE(overlaps(r, V{{3, 0}, {4, 0}, {4, 1}}));             // apart
}

TEST(ConvexOverlaps, ThinObstacleCrossingWithNoVertexInside) {
  // The seed's vertex-containment test misses this: a sliver crossing the whole robot.
  const V r{{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  const V sliver{{0.9, -1}, {1.1, -1}, {1.1, 2}, {0.9, 2}};
  EXPECT_TRUE(overlaps(r, sliver));
}

TEST(ConvexOverlaps, TouchingIsNotOverlap) {
  const V r{{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_FALSE(overlaps(r, V{{2, 0}, {3, 0}, {3, 1}, {2, 1}}));          // shared edge
  EXPECT_FALSE(overlaps(r, V{{2, 1}, {3, 1}, {3, 2}}));                  // shared corner
  EXPECT_FALSE(overlaps(r, V{{1, 1}, {1.5, 2}, {0.5, 2}}));              // vertex on an edge
  EXPECT_FALSE(overlaps(r, V{{2, 0.2}, {3, 0.2}, {3, 0.8}, {2, 0.8}}));  // partial edge contact
}

TEST(ConvexOverlaps, DegenerateOverlaps) {
  const V r{{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_TRUE(overlaps(r, r));                          // identical
  EXPECT_TRUE(overlaps(r, V{{0, 0}, {2, 0}, {2, 1}}));  // shares the diagonal
  EXPECT_TRUE(overlaps(r, V{{0, 0}, {2, 1}, {0, 1}}));
  EXPECT_TRUE(overlaps(r, V{{0, 0}, {2, 0}, {2, 2}, {0, 2}}));  // shares three edges
}

}  // namespace
}  // namespace scout
