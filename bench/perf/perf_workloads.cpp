// Fixed workloads for instruction-count regression checks. Each runs single-threaded on fixed
// inputs, and only its measured part is counted (callgrind client requests around it), so
// the count is the same on every run of the same binary.
//
//   ogmp_perf --list            the workload names
//   ogmp_perf WORKLOAD          runs one (under `valgrind --tool=callgrind --instr-atstart=no`)
#include <tbb/global_control.h>
#include <valgrind/callgrind.h>

#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <string>

#include "app/learner_settings.hpp"
#include "bench/runs/bench_scene.hpp"
#include "common/rng.hpp"
#include "engine/scene.hpp"
#include "engine/world_pool.hpp"
#include "oracle/reach_manipulate_detach.hpp"
#include "rl/ppo.hpp"
#include "tasks/loco_manipulation/loco_manipulation_settings.hpp"
#include "tasks/reach_avoid/reach_avoid_env.hpp"
#include "tasks/task_factory.hpp"

using namespace ogmp;

namespace {

// Only the code while a Measured is alive is counted.
struct Measured {
  Measured() { CALLGRIND_START_INSTRUMENTATION; }
  ~Measured() { CALLGRIND_STOP_INSTRUMENTATION; }
};

// Berkeley Humanoid soccer-kick's resolved settings (assets/tasks/loco_manipulation.toml under
// soccer-kick.toml): the oracle, network and PPO settings of the workloads below.
const Config& soccer_kick_config() {
  static const Config c = tasks::load_task_config("soccer-kick");
  return c;
}

// 32 envs x 40 control steps (160 substeps each) at the default pose with a fixed wobble.
void engine_workload(const std::string& robot) {
  engine::WorldPool pool(bench::bench_scene(robot, "soccer_ball"), 32, 1);
  const int j = pool.num_joints();
  const Eigen::VectorXf q0 = pool.robot().default_joint_pos.cast<float>();
  Rng rng(3, 3);
  std::vector<Eigen::MatrixXf> plan(40, Eigen::MatrixXf(j, 32));
  for (auto& p : plan) {
    for (int e = 0; e < 32; ++e) {
      for (int k = 0; k < j; ++k) p(k, e) = q0[k] + 0.05f * rng.normal();
    }
  }
  Measured m;
  for (const auto& p : plan) pool.step(p.data());
}

// The loco-manipulation oracle kernel on 4096 envs for 60 steps of scripted feedback, with
// Berkeley Humanoid soccer-kick's oracle settings as `ogmp train` reads them.
void oracle_workload() {
  const int n = 4096;
  const oracle::RmdParams params =
      tasks::LocoManipulationSettings::from_config(soccer_kick_config()).oracle;
  oracle::ReachManipulateDetachOracle o(params, n);
  Eigen::MatrixXf robot = Eigen::MatrixXf::Zero(3, n), object = Eigen::MatrixXf::Zero(3, n),
                  target(2, n);
  Eigen::ArrayXf yaw = Eigen::ArrayXf::Zero(n), heading = Eigen::ArrayXf::Zero(n);
  Rng rng(5, 5);
  for (int e = 0; e < n; ++e) {
    object.col(e) << 1.0f + 0.5f * rng.uniform(), 0.2f * rng.normal(), 0.07f;
    target.col(e) << 3.0f, 0.0f;
    robot(2, e) = 0.5f;
  }
  o.begin(oracle::Mask::Ones(n), {robot, yaw, object, target, heading});
  Measured m;
  for (int t = 0; t < 60; ++t) {
    robot.row(0).array() += 0.05f;  // walk toward the ball and on to the target
    o.advance_phase();
    (void)o.current_reference();
    o.update({robot, yaw, object, target, heading});
  }
}

// One PPO minibatch (forward, losses, backward, fixed-order reduction) of 2048 samples on
// the paper's MLP head sizes (soccer-kick's network without its memory).
void ppo_workload() {
  rl::ActorCriticSpec spec = app::policy_spec_from(soccer_kick_config(), 41, 12);
  spec.memory = rl::MemoryKind::kNone;
  rl::ActorCritic model(spec, 1);
  rl::RolloutBuffer b(32, 64, 41, 12);
  Rng rng(9, 9);
  for (Eigen::Index i = 0; i < b.obs.size(); ++i) b.obs.data()[i] = rng.normal();
  for (Eigen::Index i = 0; i < b.actions.size(); ++i) b.actions.data()[i] = rng.normal();
  b.mu.setZero();
  b.log_std = model.log_std(model.params().data());
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    b.log_prob[i] = -12.0f;
    b.values[i] = rng.normal();
    b.returns[i] = rng.normal();
    b.advantages[i] = rng.normal();
  }
  const rl::PpoConfig cfg = app::ppo_config_from(soccer_kick_config());
  rl::Ppo ppo(model, cfg, 1);
  std::vector<Eigen::Index> idx(static_cast<size_t>(b.size()));
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<Eigen::Index>(i);
  Eigen::VectorXf grad;
  Measured m;
  ppo.minibatch_gradient(b, idx.data(), b.size(), grad);
}

// One recurrent PPO minibatch of the paper's network (LSTM-128 + MLP [200, 100], separate
// actor and critic memories): 16 envs x 32 steps, BPTT over the whole rollout.
void recurrent_ppo_workload() {
  const rl::ActorCriticSpec spec = app::policy_spec_from(soccer_kick_config(), 41, 12);
  rl::ActorCritic model(spec, 1);
  rl::RolloutBuffer b(32, 16, 41, 12);
  b.allocate_states(model.actor_state_rows(), model.critic_state_rows());
  Rng rng(11, 11);
  for (Eigen::Index i = 0; i < b.obs.size(); ++i) b.obs.data()[i] = rng.normal();
  for (Eigen::Index i = 0; i < b.actions.size(); ++i) b.actions.data()[i] = rng.normal();
  b.mu.setZero();
  b.dones.setZero();
  for (int e = 0; e < 16; e += 3) b.dones[b.index(10 + e, e)] = 1;  // some episodes end inside
  b.log_std = model.log_std(model.params().data());
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    b.log_prob[i] = -12.0f;
    b.values[i] = rng.normal();
    b.returns[i] = rng.normal();
    b.advantages[i] = rng.normal();
  }
  const rl::PpoConfig cfg = app::ppo_config_from(soccer_kick_config());
  rl::Ppo ppo(model, cfg, 1);
  Eigen::VectorXf grad;
  Measured m;
  ppo.recurrent_minibatch_gradient(b, 0, 16, grad);
}

// 1024 reach-avoid envs x 50 steps: the double integrator, its oracle, rewards, observations.
void reach_avoid_workload() {
  const Config c = tasks::load_task_config("reach-avoid");
  tasks::ReachAvoidSettings s = tasks::ReachAvoidSettings::from_config(c);
  s.num_envs = 1024;
  tasks::ReachAvoidEnv env(s);
  env.reset(1);
  Eigen::MatrixXf a(2, 1024);
  Rng rng(2, 2);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = rng.normal();
  Measured m;
  for (int t = 0; t < 50; ++t) env.step(a);
}

const std::map<std::string, std::function<void()>>& workloads() {
  static const std::map<std::string, std::function<void()>> w = {
      {"engine-hector_v1", [] { engine_workload("hector_v1"); }},
      {"engine-berkeley_humanoid", [] { engine_workload("berkeley_humanoid"); }},
      {"engine-unitree_g1", [] { engine_workload("unitree_g1"); }},
      {"engine-unitree_h1", [] { engine_workload("unitree_h1"); }},
      {"oracle-reach-manipulate-detach", oracle_workload},
      {"ppo-minibatch", ppo_workload},
      {"ppo-recurrent-minibatch", recurrent_ppo_workload},
      {"reach-avoid-step", reach_avoid_workload},
  };
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: ogmp_perf --list | WORKLOAD\n");
    return 2;
  }
  if (std::strcmp(argv[1], "--list") == 0) {
    for (const auto& [name, fn] : workloads()) std::printf("%s\n", name.c_str());
    return 0;
  }
  auto it = workloads().find(argv[1]);
  if (it == workloads().end()) {
    std::fprintf(stderr, "ogmp_perf: unknown workload '%s' (see --list)\n", argv[1]);
    return 2;
  }
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  try {
    it->second();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ogmp_perf: %s: %s\n", argv[1], e.what());
    return 1;
  }
  return 0;
}
