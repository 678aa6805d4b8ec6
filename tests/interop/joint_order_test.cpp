// Isaac Lab's joint order (breadth-first over the tree) against ours (depth-first), on the
// authors' Berkeley Humanoid: every joint mapped exactly once, and the default pose of their
// configuration lands on ours.
#include "interop/joint_order.hpp"

#include <catch2/catch.hpp>

#include "common/error.hpp"
#include "interop/run_deployment.hpp"
#include "tasks/task_factory.hpp"

#ifdef OGMP_HAVE_ENGINE
#include "engine/robot_model.hpp"
#endif

using namespace ogmp::interop;
using Catch::Matchers::Contains;

TEST_CASE("breadth-first order of a small tree and the permutation between two orders",
          "[interop][joints]") {
  // root -> a -> b, root -> c -> d, a -> e: depth-first a b e c d; breadth-first a c b e d.
  const std::vector<std::string> dfs{"a", "b", "e", "c", "d"};
  const std::vector<int> parent{-1, 0, 0, -1, 3};
  const auto bfs = breadth_first_order(dfs, parent);
  CHECK(bfs == std::vector<std::string>{"a", "c", "b", "e", "d"});
  const auto perm = joint_permutation(bfs, dfs, "test");
  CHECK(perm == std::vector<int>{0, 2, 3, 1, 4});  // dfs[k] = bfs[perm[k]]
  CHECK_THROWS_WITH(joint_permutation({"a", "a"}, {"a", "b"}, "dup"),
                    Contains("dup") && Contains("'a' appears twice"));
  CHECK_THROWS_WITH(joint_permutation({"a", "b"}, {"a", "c"}, "gap"),
                    Contains("gap") && Contains("'b' has no place"));
  CHECK_THROWS_WITH(joint_permutation({"a"}, {"a", "c"}, "short"), Contains("'c' is missing"));
}

#ifdef OGMP_HAVE_ENGINE
TEST_CASE("the authors' Berkeley Humanoid joint order maps onto ours, every joint exactly once",
          "[interop][joints]") {
  // Isaac Lab's order as the authors' released env.yaml lists the default pose
  // (scene.robot.init_state.joint_pos), with those values.
  const std::vector<std::string> isaac{"LL_HR",  "LR_HR",  "LL_HAA", "LR_HAA", "LL_HFE", "LR_HFE",
                                       "LL_KFE", "LR_KFE", "LL_FFE", "LR_FFE", "LL_FAA", "LR_FAA"};
  const std::vector<double> isaac_default{-0.071, 0.071, 0.103, -0.103, -0.463, -0.463,
                                          0.983,  0.983, -0.35, -0.35,  0.126,  -0.126};
  CHECK(breadth_first_joint_names("berkeley_humanoid") == isaac);
  const auto robot = ogmp::engine::load_robot("berkeley_humanoid");
  const auto perm = joint_permutation(isaac, robot->joint_names, "berkeley_humanoid");
  REQUIRE(perm.size() == 12);
  std::vector<int> seen(12, 0);
  for (int k : perm) seen.at(static_cast<size_t>(k)) += 1;
  CHECK(seen == std::vector<int>(12, 1));
  for (size_t k = 0; k < perm.size(); ++k) {
    CHECK(robot->joint_names[k] == isaac[static_cast<size_t>(perm[k])]);
    CHECK(robot->default_joint_pos[static_cast<Eigen::Index>(k)] ==
          Approx(isaac_default[static_cast<size_t>(perm[k])]));
  }
  // Ours is depth-first: the left leg, then the right.
  CHECK(robot->joint_names[1] == "LL_HAA");
  CHECK(robot->joint_names[6] == "LR_HR");
}
#endif

#ifdef OGMP_HAVE_ENGINE
namespace {

// Sees the observations it is given and answers with its joint-position rows (obs rows 5..16).
class EchoJoints : public ogmp::rl::InferencePolicy {
 public:
  explicit EchoJoints(Eigen::MatrixXf* seen) : seen_(seen) {}
  void act(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override {
    *seen_ = obs;
    actions = obs.middleRows(5, 12);
  }
  void reset(const ogmp::rl::Mask&) override {}
  void reset_all() override {}

 private:
  Eigen::MatrixXf* seen_;
};

}  // namespace

TEST_CASE("a policy in Isaac Lab's joint order sees its joints in its order and drives ours",
          "[interop][joints]") {
  ogmp::Config config = ogmp::tasks::load_task_config("soccer-kick");
  config.set("robot=berkeley_humanoid");
  Eigen::MatrixXf seen;
  auto policy = in_isaac_lab_joint_order(std::make_unique<EchoJoints>(&seen), config);
  Eigen::MatrixXf obs = Eigen::MatrixXf::Zero(41, 2), actions;
  for (int i = 0; i < 41; ++i)
    obs.row(i).setConstant(static_cast<float>(100 + i));  // row i holds 100 + i
  policy->act(obs, actions);
  // Policy row 6 is Isaac Lab's second joint, LR_HR, our joint 6 (env row 5 + 6); its
  // velocity row 11 + 12 + 1 is our qdot row 11 + 12 + 6. Non-joint rows stay.
  CHECK(seen(0, 0) == 100.0f);
  CHECK(seen(5, 0) == 105.0f);
  CHECK(seen(6, 0) == 111.0f);
  CHECK(seen(24, 1) == 100.0f + 23 + 6);
  CHECK(seen(40, 0) == 140.0f);
  // Echoed back through the inverse permutation, every joint gets its own position.
  for (int k = 0; k < 12; ++k) CHECK(actions(k, 0) == static_cast<float>(105 + k));
}
#endif

TEST_CASE("the deployment sidecar carries the gains of the run's actuator profile",
          "[interop][joints]") {
  ogmp::Config config = ogmp::tasks::load_task_config("soccer-kick");
  config.set("robot=berkeley_humanoid");
  ogmp::rl::ActorCriticSpec spec;
  spec.obs_dim = 41;
  spec.action_dim = 12;
  const auto ours = ogmp::interop::run_deployment_info(config, spec);
  config.set("env.actuators=\"reference\"");
  const auto ref = ogmp::interop::run_deployment_info(config, spec);
  REQUIRE(ref.kp.size() == 12);
  REQUIRE(ref.joint_names[3] == "LL_KFE");
  CHECK(ours.kp[3] == 100.0);  // our knee
  CHECK(ref.kp[3] == 15.0);    // the reference's knee
  CHECK(ref.kd[5] == 0.01);    // the reference's ankle roll
  CHECK(ref.effort_limit == ours.effort_limit);
}
