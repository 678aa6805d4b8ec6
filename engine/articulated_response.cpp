#include "engine/articulated_response.hpp"

#include <algorithm>
#include <cmath>

namespace ogmp::engine {
namespace {

using Mat3 = std::array<double, 9>;  // row-major

Mat3 to_mat3(const btMatrix3x3& m) {
  Mat3 out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[size_t(3 * r + c)] = double(m[r][c]);
  return out;
}

Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += a[size_t(3 * r + k)] * b[size_t(3 * k + c)];
      out[size_t(3 * r + c)] = s;
    }
  return out;
}

// R^T v: `rot` maps world vectors into the local frame, so its transpose maps them back.
std::array<double, 3> transpose_times(const Mat3& rot, const btVector3& v) {
  std::array<double, 3> out{};
  for (int c = 0; c < 3; ++c)
    out[size_t(c)] = rot[size_t(c)] * double(v.x()) + rot[size_t(3 + c)] * double(v.y()) +
                     rot[size_t(6 + c)] * double(v.z());
  return out;
}

std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Spatial inertia about `origin` (world) of a body of mass m, principal inertia `diag` in the
// local frame `rot` (world -> local), COM at `com`: [[I - m[r]x^2, m[r]x], [-m[r]x, m 1]] in
// the [angular; linear] order of the motions.
std::array<double, 36> spatial_inertia(double m, const btVector3& diag, const Mat3& rot,
                                       const std::array<double, 3>& com,
                                       const std::array<double, 3>& origin) {
  std::array<double, 36> out{};
  const double d[3] = {double(diag.x()), double(diag.y()), double(diag.z())};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double s = 0;  // (R^T diag R)_rc
      for (int k = 0; k < 3; ++k) s += rot[size_t(3 * k + r)] * d[k] * rot[size_t(3 * k + c)];
      out[size_t(6 * r + c)] = s;
    }
  const double x = com[0] - origin[0], y = com[1] - origin[1], z = com[2] - origin[2];
  const double X[9] = {0, -z, y, z, 0, -x, -y, x, 0};  // [r]x
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double xx = 0;
      for (int k = 0; k < 3; ++k) xx += X[3 * r + k] * X[3 * k + c];
      out[size_t(6 * r + c)] -= m * xx;
      out[size_t(6 * r + c + 3)] = m * X[3 * r + c];
      out[size_t(6 * (r + 3) + c)] = -m * X[3 * r + c];
      out[size_t(6 * (r + 3) + c + 3)] = r == c ? m : 0.0;
    }
  return out;
}

}  // namespace

bool ArticulatedResponse::supports(const btMultiBody& mb) {
  for (int i = 0; i < mb.getNumLinks(); ++i) {
    const auto type = mb.getLink(i).m_jointType;
    if (type != btMultibodyLink::eRevolute && type != btMultibodyLink::ePrismatic &&
        type != btMultibodyLink::eFixed)
      return false;
  }
  return true;
}

void ArticulatedResponse::update(const btMultiBody& mb) {
  build(mb);
  factor();
}

void ArticulatedResponse::joint_space_inertia(const btMultiBody& mb, std::vector<double>& out) {
  build(mb);
  out = mass_matrix_;
  factor();
}

void ArticulatedResponse::build(const btMultiBody& mb) {
  body_ = &mb;
  num_links_ = mb.getNumLinks();
  ndof_ = mb.getNumDofs();
  fixed_base_ = mb.hasFixedBase();
  const int n = 6 + ndof_;
  const auto bodies = size_t(num_links_ + 1);
  parent_.resize(size_t(num_links_));
  dof_offset_.resize(size_t(num_links_));
  dof_count_.resize(size_t(num_links_));
  motion_.resize(size_t(ndof_));
  composite_.resize(bodies);
  mass_matrix_.assign(size_t(n * n), 0.0);
  response_.resize(bodies * size_t(n) * 6);
  solved_.assign(bodies, 0);
  links_solved_ = 0;

  // Kinematics as fillConstraintJacobianMultiDof walks it: rot maps world -> local (COM frame).
  rot_.resize(bodies);
  com_.resize(bodies);
  std::vector<Mat3>& rot = rot_;
  std::vector<Vec3>& com = com_;
  rot[0] = to_mat3(btMatrix3x3(mb.getWorldToBaseRot()));
  const btVector3& base = mb.getBasePos();
  com[0] = {double(base.x()), double(base.y()), double(base.z())};
  origin_ = com[0];
  composite_[0] =
      spatial_inertia(double(mb.getBaseMass()), mb.getBaseInertia(), rot[0], com[0], origin_);
  for (int i = 0; i < num_links_; ++i) {
    const btMultibodyLink& link = mb.getLink(i);
    const auto b = size_t(i + 1);
    const auto p = size_t(link.m_parent + 1);
    parent_[size_t(i)] = link.m_parent;
    dof_offset_[size_t(i)] = link.m_dofOffset;
    dof_count_[size_t(i)] = link.m_dofCount;
    rot[b] = mul(to_mat3(btMatrix3x3(link.m_cachedRotParentToThis)), rot[p]);
    const Vec3 r = transpose_times(rot[b], link.m_cachedRVector);
    com[b] = {com[p][0] + r[0], com[p][1] + r[1], com[p][2] + r[2]};
    composite_[b] =
        spatial_inertia(double(link.m_mass), link.m_inertiaLocal, rot[b], com[b], origin_);
    // The dof's motion: angular = axis, linear at the origin = velocity of the COM (bottom)
    // plus axis x (origin - COM).
    const Vec3 to_origin = {origin_[0] - com[b][0], origin_[1] - com[b][1], origin_[2] - com[b][2]};
    for (int k = 0; k < link.m_dofCount; ++k) {
      const Vec3 top = transpose_times(rot[b], link.getAxisTop(k));
      const Vec3 bottom = transpose_times(rot[b], link.getAxisBottom(k));
      const Vec3 lever = cross(top, to_origin);
      motion_[size_t(link.m_dofOffset + k)] = {
          top[0], top[1], top[2], bottom[0] + lever[0], bottom[1] + lever[1], bottom[2] + lever[2]};
    }
  }
  // Parent of each generalised velocity in the tree: the base's six form a chain, a joint dof
  // hangs from the previous dof of its link or the last dof of the nearest ancestor with dofs.
  dof_parent_.resize(size_t(n));
  for (int k = 0; k < 6; ++k) dof_parent_[size_t(k)] = k - 1;
  for (int i = 0; i < num_links_; ++i) {
    int above = 5;
    for (int j = parent_[size_t(i)]; j >= 0; j = parent_[size_t(j)])
      if (dof_count_[size_t(j)] > 0) {
        above = 6 + dof_offset_[size_t(j)] + dof_count_[size_t(j)] - 1;
        break;
      }
    for (int k = 0; k < dof_count_[size_t(i)]; ++k)
      dof_parent_[size_t(6 + dof_offset_[size_t(i)] + k)] =
          k == 0 ? above : 6 + dof_offset_[size_t(i)] + k - 1;
  }
  // Composite inertias: Bullet numbers a parent before its children.
  for (int i = num_links_ - 1; i >= 0; --i) {
    auto& into = composite_[size_t(parent_[size_t(i)] + 1)];
    const auto& from = composite_[size_t(i + 1)];
    for (size_t k = 0; k < 36; ++k) into[k] += from[k];
  }

  // M: base block = the whole robot's inertia; column of a dof d of link i = Ic_i s_d against
  // the base motions (identity) and the motions of i and its ancestors.
  auto M = [&](int r, int c) -> double& { return mass_matrix_[size_t(r * n + c)]; };
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c)
      M(r, c) = fixed_base_ ? (r == c ? 1.0 : 0.0) : composite_[0][size_t(6 * r + c)];
  for (int i = 0; i < num_links_; ++i) {
    const auto& Ic = composite_[size_t(i + 1)];
    for (int k = 0; k < dof_count_[size_t(i)]; ++k) {
      const int d = dof_offset_[size_t(i)] + k;
      const Motion& s = motion_[size_t(d)];
      Motion F{};
      for (int r = 0; r < 6; ++r) {
        double acc = 0;
        for (int c = 0; c < 6; ++c) acc += Ic[size_t(6 * r + c)] * s[size_t(c)];
        F[size_t(r)] = acc;
      }
      if (!fixed_base_)
        for (int r = 0; r < 6; ++r) M(r, 6 + d) = M(6 + d, r) = F[size_t(r)];
      for (int j = i; j >= 0; j = parent_[size_t(j)]) {
        for (int e = dof_offset_[size_t(j)]; e < dof_offset_[size_t(j)] + dof_count_[size_t(j)];
             ++e) {
          double acc = 0;
          for (int c = 0; c < 6; ++c) acc += motion_[size_t(e)][size_t(c)] * F[size_t(c)];
          M(6 + e, 6 + d) = M(6 + d, 6 + e) = acc;
        }
      }
    }
  }
}

void ArticulatedResponse::factor() {
  // M = L^T L in place (Featherstone's LTL factorisation, "Rigid Body Dynamics Algorithms"
  // §6.5): for a tree, M(i, j) != 0 only where one dof is an ancestor of the other, and
  // eliminating from the leaves up keeps that pattern, so no fill-in and O(n depth^2) work
  // instead of a dense Cholesky's O(n^3). M is positive definite for positive masses and
  // inertias; a non-positive pivot (a degenerate model, which Bullet's own pass would not
  // handle either) is clamped rather than refused.
  const int n = 6 + ndof_;
  double* a = mass_matrix_.data();
  const int* parent = dof_parent_.data();
  for (int k = n - 1; k >= 0; --k) {
    const double d = std::sqrt(a[k * n + k] > 1e-300 ? a[k * n + k] : 1e-300);
    a[k * n + k] = d;
    for (int i = parent[k]; i >= 0; i = parent[i]) a[k * n + i] /= d;
    for (int i = parent[k]; i >= 0; i = parent[i])
      for (int j = i; j >= 0; j = parent[j]) a[i * n + j] -= a[k * n + i] * a[k * n + j];
  }
}

void ArticulatedResponse::solve_link(int link) {
  // The six right-hand sides S^T e_k are solved together, as one (6 + ndof) x 6 block in
  // place in Y: each pass then runs six independent multiply-adds per matrix entry, which the
  // compiler vectorises, instead of six passes over the factor. Same operations in the same
  // order per column as one solve at a time, so the same bits.
  const int n = 6 + ndof_;
  const double* a = mass_matrix_.data();
  const int* parent = dof_parent_.data();
  double* Y = &response_[size_t(link + 1) * size_t(n) * 6];
  std::fill(Y, Y + size_t(n) * 6, 0.0);
  // S^T: the generalised forces of the six unit spatial forces on the link, nonzero only on
  // the base and the link's chain. `top` is the deepest of those dofs.
  int top = 5;
  if (!fixed_base_)
    for (int k = 0; k < 6; ++k) Y[k * 6 + k] = 1.0;
  for (int j = link; j >= 0; j = parent_[size_t(j)])
    for (int e = dof_offset_[size_t(j)]; e < dof_offset_[size_t(j)] + dof_count_[size_t(j)]; ++e) {
      top = std::max(top, 6 + e);
      for (int k = 0; k < 6; ++k) Y[(6 + e) * 6 + k] = motion_[size_t(e)][size_t(k)];
    }
  // L^T y = b from the leaves up: only the chain of `top` carries load.
  for (int i = top; i >= 0; i = parent[i]) {
    double* yi = Y + i * 6;
    const double d = a[i * n + i];
    for (int k = 0; k < 6; ++k) yi[k] /= d;
    for (int j = parent[i]; j >= 0; j = parent[j]) {
      double* yj = Y + j * 6;
      const double l = a[i * n + j];
      for (int k = 0; k < 6; ++k) yj[k] -= l * yi[k];
    }
  }
  // L x = y from the root down.
  for (int i = 0; i < n; ++i) {
    double s[6];
    double* xi = Y + i * 6;
    for (int k = 0; k < 6; ++k) s[k] = xi[k];
    for (int j = parent[i]; j >= 0; j = parent[j]) {
      const double* xj = Y + j * 6;
      const double l = a[i * n + j];
      for (int k = 0; k < 6; ++k) s[k] -= l * xj[k];
    }
    const double d = a[i * n + i];
    for (int k = 0; k < 6; ++k) xi[k] = s[k] / d;
  }
  if (fixed_base_) std::fill(Y, Y + 36, 0.0);
  solved_[size_t(link + 1)] = 1;
  ++links_solved_;
}

void ArticulatedResponse::row(int link, const btVector3& point, const btVector3& dir, btScalar* jac,
                              btScalar* delta) {
  if (!solved_[size_t(link + 1)]) solve_link(link);
  const int n = 6 + ndof_;
  const Vec3 lever = {double(point.x()) - origin_[0], double(point.y()) - origin_[1],
                      double(point.z()) - origin_[2]};
  const Vec3 d = {double(dir.x()), double(dir.y()), double(dir.z())};
  const Vec3 torque = cross(lever, d);
  const double f[6] = {torque[0], torque[1], torque[2], d[0], d[1], d[2]};
  for (int i = 0; i < 6; ++i) jac[i] = btScalar(f[i]);
  for (int i = 6; i < n; ++i) jac[i] = 0;
  for (int j = link; j >= 0; j = parent_[size_t(j)])
    for (int e = dof_offset_[size_t(j)]; e < dof_offset_[size_t(j)] + dof_count_[size_t(j)]; ++e) {
      double acc = 0;
      for (int c = 0; c < 6; ++c) acc += motion_[size_t(e)][size_t(c)] * f[c];
      jac[6 + e] = btScalar(acc);
    }
  const double* Y = &response_[size_t(link + 1) * size_t(n) * 6];
  for (int i = 0; i < n; ++i) {
    double acc = 0;
    for (int k = 0; k < 6; ++k) acc += Y[i * 6 + k] * f[k];
    delta[i] = btScalar(acc);
  }
}

}  // namespace ogmp::engine
