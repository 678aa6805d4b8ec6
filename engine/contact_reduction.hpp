#pragma once
// Contact reduction for flat soles (`env.contact_reduction`, ogmp contact solver only).
//
// A box sole on the ground gives a manifold of up to four points, and every point costs three
// solver rows (a normal and two friction directions). What carries the robot is the support
// polygon: the convex hull of the points that touch. This picks the points to keep:
// - if no point touches (all are farther apart than `touch`), every point stays: those rows
//   are what stops the approaching sole on touchdown;
// - otherwise the points that do not touch are dropped (a sole resting on an edge or a corner
//   is carried by that edge or corner; a raised point gets its rows back once it comes within
//   `touch`), and of the touching ones a point is dropped while it lies within `touch` of the
//   convex hull of the others (a duplicate, a point on an edge or inside): the kept points span
//   the same support polygon to within `touch`.
// Points are compared in the plane normal to `normal` (the manifold's contact normal).
#include <LinearMath/btVector3.h>

#include <cstdint>

namespace ogmp::engine {

// A manifold point touches when its distance (negative: penetration) is at most this, and a
// point within this of the others' support polygon adds no support (m).
constexpr btScalar kContactSupportTolerance = btScalar(0.001);

// Bit i set: keep point i (count <= 32).
std::uint32_t support_points(const btVector3* positions, const btScalar* distances, int count,
                             const btVector3& normal, btScalar touch = kContactSupportTolerance);

}  // namespace ogmp::engine
