#include "rl/gaussian.hpp"

#include <catch2/catch.hpp>

using namespace ogmp::rl;

TEST_CASE("Gaussian log-probability, entropy and KL against closed forms", "[rl][gaussian]") {
  Eigen::MatrixXf a(2, 1), mu(2, 1);
  a << 0.5f, -1.0f;
  mu << 0.0f, 0.5f;
  Eigen::VectorXf log_std(2);
  log_std << std::log(0.5f), std::log(2.0f);
  Eigen::VectorXf lp;
  gaussian_log_prob(a, mu, log_std, lp);
  // Independent N(0, 0.5^2) at 0.5 and N(0.5, 2^2) at -1.
  const double expected = (-0.5 * 1.0 - std::log(0.5) - 0.5 * std::log(2 * M_PI)) +
                          (-0.5 * 0.5625 - std::log(2.0) - 0.5 * std::log(2 * M_PI));
  CHECK(lp[0] == Approx(expected).epsilon(1e-5));
  CHECK(gaussian_entropy(log_std) ==
        Approx(2 * (0.5 + 0.5 * std::log(2 * M_PI)) + std::log(0.5) + std::log(2.0)).epsilon(1e-5));
  // KL of identical distributions is 0; KL(N(0,1) || N(1,1)) = 1/2 per dim.
  Eigen::VectorXf zero = Eigen::VectorXf::Zero(2), one = Eigen::VectorXf::Ones(2);
  CHECK(gaussian_kl(zero, zero, zero, zero) == Approx(0.0).margin(1e-7));
  CHECK(gaussian_kl(zero, zero, one, zero) == Approx(1.0).epsilon(1e-6));
}
