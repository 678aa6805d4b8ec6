// The rho bound (paper eq. 2) on hand-made deviations: one meaning of a zero bound (unchecked).
#include "oracle/rho_bound.hpp"

#include <catch2/catch.hpp>

using ogmp::oracle::rho_violated;

TEST_CASE("rho bound: a deviation beyond the bound on any checked axis violates it",
          "[oracle][rho]") {
  const Eigen::Vector3f ref(1.0f, 2.0f, 0.5f);
  const Eigen::Vector3f rho(0.4f, 0.4f, 0.2f);
  CHECK_FALSE(rho_violated(Eigen::Vector3f(1.0f, 2.0f, 0.5f), ref, rho));  // on the reference
  CHECK_FALSE(
      rho_violated(Eigen::Vector3f(1.25f, 1.75f, 0.375f), ref, rho));  // 0.25, 0.25, 0.125 inside
  CHECK(rho_violated(Eigen::Vector3f(1.5f, 2.0f, 0.5f), ref, rho));    // x off by 0.5 > 0.4
  CHECK(rho_violated(Eigen::Vector3f(1.0f, 1.5f, 0.5f), ref,
                     rho));  // y off by -0.5: the bound is on |.|
  CHECK(rho_violated(Eigen::Vector3f(1.0f, 2.0f, 0.75f), ref, rho));  // z off by 0.25 > 0.2
}

TEST_CASE("rho bound: a deviation equal to the bound is inside it", "[oracle][rho]") {
  // 0.5 and 0.25 are exact in binary, so |x - ref| == rho exactly.
  const Eigen::Vector2f rho(0.5f, 0.25f);
  CHECK_FALSE(rho_violated(Eigen::Vector2f(0.5f, -0.25f), Eigen::Vector2f::Zero(), rho));
  CHECK(rho_violated(Eigen::Vector2f(0.5f, -0.375f), Eigen::Vector2f::Zero(), rho));
}

TEST_CASE("rho bound: an axis with bound 0 is unchecked", "[oracle][rho]") {
  const Eigen::Vector3f ref = Eigen::Vector3f::Zero();
  // z unchecked: any height passes, x and y still count.
  const Eigen::Vector3f xy_only(0.4f, 0.4f, 0.0f);
  CHECK_FALSE(rho_violated(Eigen::Vector3f(0.1f, -0.1f, 100.0f), ref, xy_only));
  CHECK(rho_violated(Eigen::Vector3f(0.5f, 0.0f, 100.0f), ref, xy_only));
  // Every bound 0: nothing is checked, not "any deviation violates".
  CHECK_FALSE(rho_violated(Eigen::Vector3f(5.0f, -5.0f, 5.0f), ref, Eigen::Vector3f::Zero()));
}

TEST_CASE("rho bound: works on column slices of batch arrays", "[oracle][rho]") {
  // The tasks pass a column of a 2 x N state and a slice of the reference sample.
  Eigen::MatrixXf state(2, 3), ref = Eigen::MatrixXf::Zero(4, 3);
  state << 0.1f, 0.7f, 0.0f, 0.0f, 0.0f, -0.7f;
  const Eigen::Vector2f rho(0.5f, 0.5f);
  CHECK_FALSE(rho_violated(state.col(0), ref.col(0).head<2>(), rho));
  CHECK(rho_violated(state.col(1), ref.col(1).head<2>(), rho));
  CHECK(rho_violated(state.col(2), ref.col(2).head<2>(), rho));
}

TEST_CASE("rho bound: the first violated axis names why an episode ended", "[oracle][rho]") {
  using ogmp::oracle::first_rho_violation;
  const Eigen::Vector3f ref(1.0f, 2.0f, 0.5f);
  const Eigen::Vector3f rho(0.4f, 0.4f, 0.2f);
  CHECK(first_rho_violation(Eigen::Vector3f(1.0f, 2.0f, 0.5f), ref, rho) == -1);
  CHECK(first_rho_violation(Eigen::Vector3f(1.5f, 2.0f, 0.5f), ref, rho) == 0);   // x by 0.5
  CHECK(first_rho_violation(Eigen::Vector3f(1.0f, 1.5f, 0.5f), ref, rho) == 1);   // y by -0.5
  CHECK(first_rho_violation(Eigen::Vector3f(1.0f, 2.0f, 0.25f), ref, rho) == 2);  // z by -0.25
  // Several axes outside: the lowest one is named.
  CHECK(first_rho_violation(Eigen::Vector3f(1.0f, 1.5f, 0.0f), ref, rho) == 1);
  // An unchecked axis is never named, however far off.
  CHECK(first_rho_violation(Eigen::Vector3f(9.0f, 2.0f, 0.0f), ref,
                            Eigen::Vector3f(0.0f, 0.4f, 0.2f)) == 2);
}
