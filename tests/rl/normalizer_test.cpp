#include "rl/normalizer.hpp"

#include <catch2/catch.hpp>

using ogmp::rl::Normalizer;

TEST_CASE("normaliser statistics equal those of all batches together", "[rl][normalizer]") {
  Eigen::MatrixXf a(2, 3), b(2, 2), all(2, 5);
  a << 1, 2, 3, -1, 0, 4;
  b << 10, 0, 2, 2;
  all << a, b;
  Normalizer n(2);
  n.update(a);
  n.update(b);
  const Eigen::VectorXd mean = all.cast<double>().rowwise().mean();
  const Eigen::VectorXd var =
      (all.cast<double>().colwise() - mean).array().square().rowwise().mean();
  CHECK(n.mean()[0] == Approx(mean[0]));
  CHECK(n.mean()[1] == Approx(mean[1]));
  CHECK(n.var()[0] == Approx(var[0]));
  CHECK(n.var()[1] == Approx(var[1]));
  CHECK(n.count() == 5);
  Eigen::MatrixXf out;
  n.normalize(all, out);
  CHECK(out(0, 0) == Approx((1 - mean[0]) / (std::sqrt(var[0]) + 1e-2)).epsilon(1e-5));
}

TEST_CASE("normaliser: blocks' moments merged in order are the blocks' updates, bit for bit",
          "[rl][normalizer]") {
  // What data-parallel ranks do (rl/runner.cpp): each block's moments, merged in block order
  // on every rank, whoever computed them.
  Eigen::MatrixXf a(2, 3), b(2, 2);
  a << 1, 2, 3, -1, 0, 4;
  b << 10, 0, 2, 2;
  Normalizer updated(2), merged(2);
  updated.update(a);
  updated.update(b);
  const Normalizer::Moments ma = Normalizer::moments(a), mb = Normalizer::moments(b);
  CHECK(ma.count == 3);
  CHECK(ma.mean[0] == 2.0);
  CHECK(ma.var[1] == Approx(17.0 / 3.0 - 1.0));  // row -1, 0, 4: E[x^2] - mean^2
  merged.merge(ma);
  merged.merge(mb);
  CHECK(merged.mean() == updated.mean());
  CHECK(merged.var() == updated.var());
  CHECK(merged.applied_inv_std() == updated.applied_inv_std());
}
