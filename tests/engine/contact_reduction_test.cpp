// Contact reduction (engine/contact_reduction.hpp): the points kept span the support polygon of
// the touching points, for a box flat on a plane (the measured manifold of a standing Berkeley
// Humanoid sole), on a tilted plane, and for a tilted box resting on an edge or a corner;
// duplicates and points inside are dropped, and an approaching box keeps every point.
#include "engine/contact_reduction.hpp"

#include <LinearMath/btQuaternion.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using namespace ogmp::engine;

namespace {

int kept_count(std::uint32_t mask) {
  int n = 0;
  for (; mask; mask &= mask - 1) ++n;
  return n;
}

// Corners of the bottom face of a box of half extents (hx, hy), centre c, rotated by `tilt`
// about the y axis through the edge x = +hx (the box rests on that edge), then by `roll` about
// the x axis through the same edge's corner y = +hy. Distances are the corners' heights above
// the plane z = 0 (the edge touches: 0).
struct Sole {
  std::vector<btVector3> points;
  std::vector<btScalar> distances;
};

Sole tilted_box(btScalar hx, btScalar hy, btScalar tilt, btScalar roll = 0) {
  Sole s;
  const btVector3 pivot(hx, hy, 0);
  const btQuaternion q =
      btQuaternion(btVector3(1, 0, 0), roll) * btQuaternion(btVector3(0, 1, 0), tilt);
  for (btScalar x : {hx, -hx})
    for (btScalar y : {-hy, hy}) {
      const btVector3 p = pivot + quatRotate(q, btVector3(x, y, 0) - pivot);
      s.points.push_back(p);
      s.distances.push_back(p.z());
    }
  return s;
}

}  // namespace

TEST_CASE("reduction keeps the four corners of a box flat on a plane", "[contact]") {
  // The manifold of a standing Berkeley Humanoid's sole: four corners, distances +-1e-5 m.
  const std::vector<btVector3> p = {
      {0.117f, 0.083f, 0}, {-0.043f, 0.138f, 0}, {0.117f, 0.138f, 0}, {-0.043f, 0.083f, 0}};
  const std::vector<btScalar> d = {1e-5f, -1e-5f, -2e-5f, 0};
  CHECK(support_points(p.data(), d.data(), 4, btVector3(0, 0, 1)) == 0xFu);
}

TEST_CASE("reduction drops a duplicate and a point inside the support polygon", "[contact]") {
  // Three corners of a 16 x 5.5 cm sole, a point 0.5 mm from the first, the centre (on the
  // diagonal) and a point on an edge: the three corners span the polygon.
  const std::vector<btVector3> p = {{0.08f, 0.0275f, 0},   {0.0805f, 0.0275f, 0},
                                    {-0.08f, 0.0275f, 0},  {0, 0, 0},
                                    {-0.08f, -0.0275f, 0}, {-0.08f, 0, 0}};
  const std::vector<btScalar> d = {0, 0, 0, 0, 0, 0};
  const std::uint32_t keep = support_points(p.data(), d.data(), 6, btVector3(0, 0, 1));
  CHECK(keep == 0b010101u);  // points 0, 2 and 4

  // On an edge: the midpoint of two corners goes, the corners stay.
  const std::vector<btVector3> q = {{0.08f, 0.0275f, 0}, {0, 0.0275f, 0}, {-0.08f, 0.0275f, 0}};
  CHECK(support_points(q.data(), d.data(), 3, btVector3(0, 0, 1)) == 0b101u);
}

TEST_CASE("reduction keeps the support polygon on a tilted plane", "[contact]") {
  // The flat box on a plane inclined 20 degrees about x: compared in the plane, not in x-y.
  const btQuaternion q(btVector3(1, 0, 0), 0.35f);
  std::vector<btVector3> p;
  for (btScalar x : {0.08f, -0.08f})
    for (btScalar y : {-0.0275f, 0.0275f}) p.push_back(quatRotate(q, btVector3(x, y, 0)));
  const std::vector<btScalar> d = {0, 0, 0, 0};
  CHECK(support_points(p.data(), d.data(), 4, quatRotate(q, btVector3(0, 0, 1))) == 0xFu);
}

TEST_CASE("reduction keeps the edge a tilted box rests on, and drops the raised corners",
          "[contact]") {
  // Tilted 5 degrees onto its front edge (x = +hx): the rear corners are 14 mm up.
  const Sole edge = tilted_box(0.08f, 0.0275f, 0.0873f);
  const std::uint32_t keep =
      support_points(edge.points.data(), edge.distances.data(), 4, btVector3(0, 0, 1));
  CHECK(keep == 0b0011u);  // the two front corners: the support polygon is that edge
  for (int i = 0; i < 2; ++i) CHECK(std::fabs(edge.distances[size_t(i)]) < 1e-6f);
  CHECK(edge.distances[2] > 0.01f);

  // Also rolled 3 degrees about x: it rests on one corner, which is what carries it.
  const Sole corner = tilted_box(0.08f, 0.0275f, 0.0873f, -0.0524f);
  const std::uint32_t one =
      support_points(corner.points.data(), corner.distances.data(), 4, btVector3(0, 0, 1));
  REQUIRE(kept_count(one) == 1);
  for (int i = 0; i < 4; ++i)
    if (one & (1u << i)) CHECK(corner.distances[size_t(i)] <= kContactSupportTolerance);

  // Tilted by less than the tolerance over its length, the box is flat: all four stay.
  const Sole flat = tilted_box(0.08f, 0.0275f, 0.004f);  // rear corners 0.6 mm up
  CHECK(support_points(flat.points.data(), flat.distances.data(), 4, btVector3(0, 0, 1)) == 0xFu);
}

TEST_CASE("an approaching box keeps every point", "[contact]") {
  const Sole s = tilted_box(0.08f, 0.0275f, 0.0873f);
  std::vector<btScalar> d = s.distances;
  for (btScalar& x : d) x += 0.005f;  // 5 mm above: nothing touches yet
  CHECK(support_points(s.points.data(), d.data(), 4, btVector3(0, 0, 1)) == 0xFu);
  CHECK(support_points(s.points.data(), d.data(), 1, btVector3(0, 0, 1)) == 0x1u);
}
