// Evaluation with training's exploration noise: the means of the wrapped controller plus
// std * N(0, 1), one stream per env, so an env's draws do not depend on how many envs run.
#include "rl/sampled_action_controller.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "common/error.hpp"

using namespace ogmp;
using namespace ogmp::rl;
using Catch::Matchers::Contains;

namespace {

// Fixed means: action a of env e is 10 a + e; counts the resets it is passed on.
class FixedMeans final : public Controller {
 public:
  void act(const StepBatch& batch, Eigen::MatrixXf& actions) override {
    const auto n = batch.obs.cols();
    actions.resize(2, n);
    for (Eigen::Index e = 0; e < n; ++e) actions.col(e) << 0.0f + e, 10.0f + e;
  }
  void reset(const Mask&) override { ++resets; }
  void reset_all() override { ++resets; }
  int resets = 0;
};

StepBatch batch_of(int envs) {
  StepBatch b;
  b.obs = Eigen::MatrixXf::Zero(3, envs);
  return b;
}

}  // namespace

TEST_CASE("sampled actions spread around the means with the policy's deviations",
          "[rl][evaluation]") {
  FixedMeans means;
  const Eigen::Vector2f std(0.5f, 2.0f);
  SampledActionController c(means, std, 7);
  const int n = 20000;
  Eigen::MatrixXf a;
  c.act(batch_of(n), a);
  REQUIRE(a.rows() == 2);
  for (int k = 0; k < 2; ++k) {
    double sum = 0, sq = 0;
    for (int e = 0; e < n; ++e) {
      const double z = (a(k, e) - (10.0 * k + e)) / std[k];
      sum += z;
      sq += z * z;
    }
    // 20 000 standard normals: mean within 4 / sqrt(n) = 0.028, variance within 5 %.
    CHECK(std::abs(sum / n) < 0.03);
    CHECK(sq / n == Approx(1.0).epsilon(0.05));
  }
  // A deviation of zero leaves the means as they are; resets reach the wrapped controller.
  SampledActionController none(means, Eigen::Vector2f::Zero(), 7);
  none.act(batch_of(3), a);
  CHECK(a.col(2) == Eigen::Vector2f(2.0f, 12.0f));
  none.reset(Mask::Ones(3));
  none.reset_all();
  CHECK(means.resets == 2);
}

TEST_CASE("sampled actions: an env's draws depend on the seed and its index, not the env count",
          "[rl][evaluation]") {
  FixedMeans means;
  const Eigen::Vector2f std(1.0f, 1.0f);
  Eigen::MatrixXf few, many, other;
  SampledActionController a(means, std, 3), b(means, std, 3), c(means, std, 4);
  for (int step = 0; step < 3; ++step) {  // the streams go on from step to step
    a.act(batch_of(4), few);
    b.act(batch_of(64), many);
    c.act(batch_of(4), other);
    CHECK(few == many.leftCols(4));
    CHECK(few != other);
  }
}

TEST_CASE("sampled actions refuse deviations that are not finite values >= 0",
          "[rl][evaluation][bad_input]") {
  FixedMeans means;
  CHECK_THROWS_WITH(SampledActionController(means, Eigen::Vector2f(1.0f, NAN), 1),
                    Contains("action 1") && Contains("not a finite value"));
  CHECK_THROWS_WITH(SampledActionController(means, Eigen::Vector2f(-1.0f, 1.0f), 1),
                    Contains("action 0"));
  SampledActionController three(means, Eigen::Vector3f(1, 1, 1), 1);
  Eigen::MatrixXf a;
  CHECK_THROWS_WITH(three.act(batch_of(2), a), Contains("2 actions for 3 deviations"));
}
