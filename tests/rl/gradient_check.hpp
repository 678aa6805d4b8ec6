#pragma once
// Central finite differences on float parameters, compared entry by entry with an analytic
// gradient. Float32 networks: step 1e-2 keeps rounding error small against truncation error.
#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <functional>

#include "common/rng.hpp"

namespace ogmp::test {

inline Eigen::MatrixXf random_matrix(int rows, int cols, Rng& rng, float scale = 1.0f) {
  Eigen::MatrixXf m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = scale * rng.normal();
  return m;
}

inline void check_gradient(Eigen::VectorXf& params, const std::function<double()>& loss,
                           const Eigen::VectorXf& analytic, double step = 1e-2,
                           double tolerance = 2e-2) {
  REQUIRE(analytic.size() == params.size());
  const double scale = std::max(1e-3, static_cast<double>(analytic.cwiseAbs().maxCoeff()));
  double worst = 0;
  Eigen::Index worst_index = 0;
  for (Eigen::Index i = 0; i < params.size(); ++i) {
    const float saved = params[i];
    params[i] = saved + static_cast<float>(step);
    const double up = loss();
    params[i] = saved - static_cast<float>(step);
    const double down = loss();
    params[i] = saved;
    const double numeric = (up - down) / (2 * step);
    const double err = std::abs(numeric - analytic[i]) / scale;
    if (err > worst) {
      worst = err;
      worst_index = i;
    }
  }
  INFO("worst relative error " << worst << " at parameter " << worst_index << " (analytic "
                               << analytic[worst_index] << ", max |g| " << scale << ")");
  CHECK(worst < tolerance);
}

}  // namespace ogmp::test
