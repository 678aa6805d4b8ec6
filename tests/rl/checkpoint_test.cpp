#include "rl/checkpoint.hpp"

#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "rl/actor_critic.hpp"
#include "rl/normalizer.hpp"
#include "rl/policy.hpp"
#include "rl/rollout_buffer.hpp"
#include "tests/support/temp_dir.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;

namespace {

std::filesystem::path scratch_dir() {
  return ogmp::test::fresh_dir("checkpoint");
}

rl::ActorCriticSpec small_spec(int obs, int actions) {
  rl::ActorCriticSpec s;
  s.obs_dim = obs;
  s.action_dim = actions;
  s.actor_hidden = {8};
  s.critic_hidden = {8};
  s.init_noise_std = 1.0f;
  return s;
}

// A checkpoint as training writes it, for `task` on `robot`.
std::filesystem::path write_policy(const std::filesystem::path& dir,
                                   const rl::ActorCriticSpec& spec, const std::string& config) {
  rl::Checkpoint ck;
  rl::write_policy_sections(ck, rl::ActorCritic(spec, 1), rl::Normalizer(spec.obs_dim));
  ck.put("config", config);
  const auto file = dir / "policy.ckpt";
  ck.write(file);
  return file;
}

}  // namespace

TEST_CASE("checkpoints round-trip and reject damage", "[rl][checkpoint]") {
  const auto dir = scratch_dir();
  const auto file = dir / "a.ckpt";
  rl::Checkpoint ck;
  Eigen::VectorXf v(3);
  v << 1.5f, -2.0f, 3.25f;
  ck.put_array("v", v);
  ck.put("text", "hello");
  ck.write(file);
  CHECK_FALSE(std::filesystem::exists(file.string() + ".tmp"));

  const rl::Checkpoint back = rl::Checkpoint::read(file);
  Eigen::VectorXf w(3);
  back.get_array("v", w);
  CHECK(w == v);
  CHECK(back.get("text") == "hello");
  CHECK_THROWS_WITH(back.get("missing"), Contains("no section 'missing'"));
  Eigen::VectorXf wrong(4);
  CHECK_THROWS_WITH(back.get_array("v", wrong), Contains("section 'v'") && Contains("expected 16"));

  std::string bytes = read_file(file);
  write_file_atomic(dir / "truncated.ckpt", bytes.substr(0, bytes.size() - 5));
  CHECK_THROWS_WITH(rl::Checkpoint::read(dir / "truncated.ckpt"),
                    Contains("truncated.ckpt") && Contains("truncated"));
  bytes[bytes.size() / 2] ^= 0x40;
  write_file_atomic(dir / "corrupt.ckpt", bytes);
  CHECK_THROWS_WITH(rl::Checkpoint::read(dir / "corrupt.ckpt"), Contains("corrupt"));
  write_file_atomic(dir / "other.ckpt", "not a checkpoint at all");
  CHECK_THROWS_WITH(rl::Checkpoint::read(dir / "other.ckpt"), Contains("not an ogmp checkpoint"));
  CHECK_THROWS_WITH(rl::Checkpoint::read(dir / "absent.ckpt"), Contains("absent.ckpt"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a checkpoint path that is not a small regular file is refused before reading",
          "[rl][checkpoint]") {
  const auto dir = scratch_dir();
  // A directory used to read as "is truncated".
  CHECK_THROWS_WITH(rl::Checkpoint::read(dir),
                    Contains("checkpoint '" + dir.string() + "' is a directory, not a file"));
  REQUIRE(mkfifo((dir / "pipe.ckpt").c_str(), 0600) == 0);
  CHECK_THROWS_WITH(rl::Checkpoint::read(dir / "pipe.ckpt"),
                    Contains("is a FIFO (named pipe), not a file"));
  CHECK_THROWS_WITH(rl::Checkpoint::read(dir / "absent.ckpt"), Contains("absent.ckpt' not found"));
  // A 3 GB sparse file used to be read whole first; its size alone refuses it now.
  { std::ofstream(dir / "huge.ckpt") << "OGMPCKPT"; }
  std::filesystem::resize_file(dir / "huge.ckpt", uint64_t(3) << 30);
  CHECK_THROWS_WITH(
      rl::Checkpoint::read(dir / "huge.ckpt"),
      Contains("huge.ckpt' is 3221225472 bytes, more than the 2147483648 a checkpoint can be"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a checkpoint of another task says which task, robot and shape it holds",
          "[rl][checkpoint]") {
  const auto dir = scratch_dir();
  const auto file = write_policy(dir, small_spec(5, 3),
                                 "task = \"soccer-kick\"\nrobot = \"berkeley_humanoid\"\n");
  // Evaluating it on an env of other sizes: named before any step (it failed deep inside the
  // env with "actions must be 2 x 100").
  rl::Policy policy(file);
  rl::EnvSpec env;
  env.obs_dim = 4;
  env.action_dim = 2;
  CHECK_THROWS_WITH(policy.check_env(env, "task 'reach-avoid'"),
                    Contains("checkpoint '" + file.string() +
                             "' (task 'soccer-kick', robot 'berkeley_humanoid') holds a "
                             "policy with 5 observations and 3 actions; task 'reach-avoid' has 4 "
                             "observations and 2 actions"));
  Eigen::MatrixXf obs = Eigen::MatrixXf::Zero(4, 2), actions;
  CHECK_THROWS_WITH(policy.act(obs, actions),
                    Contains("(task 'soccer-kick', robot 'berkeley_humanoid') holds a policy for 5 "
                             "observations, given 4"));
  // Loading it into a network of another shape (resume, --init-from).
  rl::ActorCritic other(small_spec(4, 2), 1);
  rl::Normalizer normalizer(4);
  CHECK_THROWS_WITH(rl::read_policy_sections(rl::Checkpoint::read(file), other, normalizer),
                    Contains("(task 'soccer-kick', robot 'berkeley_humanoid') holds a network of "
                             "another shape (obs 5, actions 3") &&
                        Contains("than the configured one (obs 4, actions 2"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a network or rollout too large for memory is refused with its estimate",
          "[rl][memory]") {
  // Both used to end in "unexpected error: std::bad_alloc".
  rl::ActorCriticSpec huge = small_spec(10, 2);
  huge.actor_hidden = {1 << 30, 1 << 30};
  CHECK_THROWS_WITH(rl::ActorCritic(huge, 1),
                    Contains("the policy network (policy.actor_hidden, policy.critic_hidden, "
                             "policy.memory_hidden) needs about") &&
                        Contains("GiB of memory"));
  CHECK_THROWS_WITH(
      rl::RolloutBuffer(100000, 1 << 20, 1000, 20),
      Contains("the rollout buffer (train.steps_per_env x env.num_envs) needs about") &&
          Contains("100000 steps x 1048576 envs x 1000 observations"));
  CHECK_NOTHROW(rl::RolloutBuffer(32, 64, 10, 2));
}

TEST_CASE("a policy spec with impossible sizes is refused before a network is built",
          "[rl][checkpoint]") {
  const auto dir = scratch_dir();
  const auto with_spec = [&](const std::string& spec) {
    rl::Checkpoint ck;
    ck.put("policy.spec", spec);
    ck.write(dir / "spec.ckpt");
    return rl::read_policy_spec(rl::Checkpoint::read(dir / "spec.ckpt"));
  };
  CHECK(with_spec("obs_dim 3\naction_dim 2\nactor_hidden 4\ncritic_hidden 4\ninit_noise_std 1\n")
            .actor_hidden == std::vector<int>{4});
  CHECK_THROWS_WITH(
      with_spec("obs_dim 3\naction_dim 2\nactor_hidden -4\ncritic_hidden 4\ninit_noise_std 1\n"),
      Contains("malformed policy.spec (hidden layer sizes must be in [1, 2^20])"));
  CHECK_THROWS_WITH(
      with_spec(
          "obs_dim 3\naction_dim 2000000000\nactor_hidden 4\ncritic_hidden 4\ninit_noise_std 1\n"),
      Contains("obs_dim and action_dim must be in [1, 2^20]"));
  CHECK_THROWS_WITH(
      with_spec("obs_dim 3\naction_dim 2\nactor_hidden 4\ncritic_hidden 4\ninit_noise_std 0\n"),
      Contains("init_noise_std must be positive and finite"));
  CHECK_THROWS_WITH(with_spec("obs_dim 3\naction_dim 2\nactor_hidden 4\ncritic_hidden "
                              "4\ninit_noise_std 1\nmemory gru\nmemory_hidden 0\n"),
                    Contains("memory_hidden must be in [1, 4096]"));
  std::filesystem::remove_all(dir);
}
