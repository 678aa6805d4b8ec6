#include "engine/contact_reduction.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace ogmp::engine {
namespace {

struct P2 {
  double x = 0, y = 0;
};

double cross(const P2& o, const P2& a, const P2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

double distance_to_segment(const P2& p, const P2& a, const P2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
  return std::sqrt(ex * ex + ey * ey);
}

// Convex hull (Andrew's monotone chain), counter-clockwise, collinear points left out.
std::vector<P2> hull(std::vector<P2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](const P2& a, const P2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (pts.size() < 3) return pts;
  std::vector<P2> h(2 * pts.size());
  size_t k = 0;
  for (const P2& p : pts) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p) <= 0) --k;
    h[k++] = p;
  }
  for (size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

// Distance from p to the convex hull of `pts` (0 inside).
double distance_to_hull(const P2& p, const std::vector<P2>& pts) {
  const std::vector<P2> h = hull(pts);
  if (h.empty()) return 1e300;
  if (h.size() == 1) return std::hypot(p.x - h[0].x, p.y - h[0].y);
  bool inside = h.size() >= 3;
  double best = 1e300;
  for (size_t i = 0; i < h.size(); ++i) {
    const P2& a = h[i];
    const P2& b = h[(i + 1) % h.size()];
    if (cross(a, b, p) < 0) inside = false;
    best = std::min(best, distance_to_segment(p, a, b));
    if (h.size() == 2) break;  // a segment: one edge
  }
  return inside ? 0.0 : best;
}

}  // namespace

std::uint32_t support_points(const btVector3* positions, const btScalar* distances, int count,
                             const btVector3& normal, btScalar touch) {
  count = std::min(count, 32);
  const std::uint32_t all = count == 32 ? ~0u : (1u << count) - 1u;
  std::uint32_t keep = 0;
  for (int i = 0; i < count; ++i)
    if (distances[i] <= touch) keep |= 1u << i;
  if (keep == 0) return all;  // approaching: every row guards the touchdown

  btVector3 u, v;
  btPlaneSpace1(normal, u, v);
  std::array<P2, 32> flat{};
  for (int i = 0; i < count; ++i)
    flat[size_t(i)] = {double(positions[i].dot(u)), double(positions[i].dot(v))};
  // Drop, one at a time, a touching point within `touch` of the others' hull; the last of the
  // points wins ties, so of two duplicates the first stays.
  for (bool dropped = true; dropped;) {
    dropped = false;
    for (int i = count - 1; i >= 0 && !dropped; --i) {
      if (!(keep & (1u << i))) continue;
      std::vector<P2> others;
      for (int j = 0; j < count; ++j)
        if (j != i && (keep & (1u << j))) others.push_back(flat[size_t(j)]);
      if (others.empty()) break;
      if (distance_to_hull(flat[size_t(i)], others) <= double(touch)) {
        keep &= ~(1u << i);
        dropped = true;
      }
    }
  }
  return keep;
}

}  // namespace ogmp::engine
