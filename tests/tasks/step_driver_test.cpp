// The shared task step (tasks/step_driver.hpp) on a hand-made task: a counter per env that the
// actions move, with a stub oracle, so that every stage's order and outcome is known on paper.
#include "tasks/step_driver.hpp"

#include <catch2/catch.hpp>
#include <limits>
#include <vector>

using namespace ogmp;
using Catch::Matchers::Contains;

namespace {

// The oracle interface the driver uses: phase, reference, modes, preference, update.
struct StubOracle {
  struct Automaton {
    StubOracle* o;
    const Eigen::ArrayXi& mode() const { return o->mode; }
    void preference(Eigen::ArrayXf& out) const { out = -o->mode.cast<float>(); }  // -1 in mode 1
  };
  Eigen::ArrayXi mode, phase;
  Eigen::MatrixXf reference;  // 1 x N: the phase as a float
  std::vector<std::string>* log;

  void advance_phase() {
    phase += 1;
    log->push_back("advance_phase");
  }
  const Eigen::MatrixXf& current_reference() {
    reference = phase.cast<float>().matrix().transpose();
    return reference;
  }
  Automaton automaton() { return {this}; }
  // Mode 1 where the counter has passed 2.
  void update(const Eigen::VectorXf& x) {
    for (Eigen::Index e = 0; e < x.size(); ++e) mode[e] = x[e] > 2.0f ? 1 : 0;
    log->push_back("update");
  }
};

class CounterTask {
 public:
  CounterTask(int n, int max_steps) : driver_("counter", n, 1, max_steps, 2) {
    oracle_.mode = oracle_.phase = Eigen::ArrayXi::Zero(n);
    oracle_.log = &log;
    x_ = Eigen::VectorXf::Zero(n);
    batch.obs = Eigen::MatrixXf::Zero(1, n);
    batch.reward = Eigen::VectorXf::Zero(n);
    batch.reward_terms = Eigen::MatrixXf::Zero(2, n);
    batch.terminated = batch.truncated = rl::Mask::Zero(n);
    batch.mode_from = batch.mode_to = batch.mode = Eigen::ArrayXi::Zero(n);
    batch.episode_metrics = Eigen::MatrixXf::Zero(1, n);
    batch.end_cause = Eigen::ArrayXi::Constant(n, -1);
    seen_ref = Eigen::VectorXf::Zero(n);
  }
  void step(const Eigen::MatrixXf& a) { driver_.step(*this, a, batch); }

  rl::StepBatch batch;
  std::vector<std::string> log;
  Eigen::VectorXf seen_ref;  // the reference sample each env's kernel saw
  tasks::StepDriver driver_;
  StubOracle oracle_;
  Eigen::VectorXf x_;

 private:
  friend class ogmp::tasks::StepDriver;
  void simulate(const Eigen::MatrixXf& a) {
    x_ += a.row(0).transpose();
    log.push_back("simulate");
  }
  void prepare() { log.push_back("prepare"); }
  StubOracle& oracle_for_step() { return oracle_; }
  const Eigen::VectorXf& feedback() const { return x_; }
  // Terminates past 10; the reward terms are the counter and the preference.
  bool kernel(int e, Eigen::MatrixXf::ConstColXpr ref, int mode, float preference) {
    seen_ref[e] = ref[0];
    batch.reward_terms(0, e) = x_[e];
    batch.reward_terms(1, e) = preference;
    batch.reward[e] = x_[e] + preference + 0.0f * static_cast<float>(mode);
    return x_[e] > 10.0f;
  }
  void end_episode(int e, Eigen::MatrixXf::ColXpr metrics) const { metrics[0] = x_[e]; }
  // 1: terminated by the counter, 0: the time limit or a mode change (as the batch says).
  int end_cause(int e, const rl::StepBatch& b) const { return b.terminated[e] != 0 ? 1 : 0; }
  void begin_episodes(const rl::Mask& envs) {
    for (Eigen::Index e = 0; e < envs.size(); ++e) {
      if (!envs[e]) continue;
      x_[e] = 0.0f;
      driver_.episode_step[e] = 0;
      oracle_.phase[e] = 0;
    }
    log.push_back("begin_episodes");
  }
  void write_observations() {
    batch.obs.row(0) = x_.transpose();
    log.push_back("write_observations");
  }
  // When end_env_on_transition >= 0, that env's episode ends (truncated) as soon as its mode
  // changes.
  void end_on_transition(rl::StepBatch& b, rl::Mask& done) {
    if (end_env_on_transition >= 0 &&
        b.mode_from[end_env_on_transition] != b.mode_to[end_env_on_transition]) {
      b.truncated[end_env_on_transition] = 1;
      done[end_env_on_transition] = 1;
    }
  }

 public:
  int end_env_on_transition = -1;
};

}  // namespace

TEST_CASE("step driver: the stages run in the oracle's order", "[tasks][step_driver]") {
  CounterTask task(3, 100);
  task.step(Eigen::MatrixXf::Ones(1, 3));
  CHECK(task.log == std::vector<std::string>{"simulate", "prepare", "advance_phase", "update",
                                             "write_observations"});
  // The kernel saw the reference at the advanced phase (1), and the preference before the update.
  CHECK(task.seen_ref == Eigen::VectorXf::Ones(3));
  CHECK(task.batch.obs == Eigen::MatrixXf::Ones(1, 3));
  CHECK(task.driver_.episode_step.isApproxToConstant(1));
  CHECK(task.driver_.timing.physics >= 0.0);
  CHECK(task.driver_.timing.task >= 0.0);
}

TEST_CASE("step driver: modes before and after the oracle's update", "[tasks][step_driver]") {
  CounterTask task(2, 100);
  Eigen::MatrixXf a(1, 2);
  a << 3.0f, 1.0f;  // env 0 passes 2 in the first step, env 1 does not
  task.step(a);
  CHECK(task.batch.mode_from[0] == 0);
  CHECK(task.batch.mode_to[0] == 1);
  CHECK(task.batch.mode_to[1] == 0);
  CHECK(task.batch.reward_terms(1, 0) == 0.0f);  // the preference of the mode during the step
  task.step(a);
  CHECK(task.batch.mode_from[0] == 1);
  CHECK(task.batch.reward_terms(1, 0) == -1.0f);
  CHECK(task.batch.reward[0] == 6.0f - 1.0f);
}

TEST_CASE("step driver: terminations, truncation and same-step reset", "[tasks][step_driver]") {
  CounterTask task(2, 3);
  Eigen::MatrixXf a(1, 2);
  a << 6.0f, 1.0f;  // env 0 terminates in its second step (12 > 10); env 1 runs to the limit (3)
  task.step(a);
  CHECK(task.batch.terminated[0] == 0);
  task.log.clear();
  task.step(a);
  CHECK(task.batch.terminated[0] == 1);
  CHECK(task.batch.truncated[0] == 0);
  CHECK(task.batch.episode_metrics(0, 0) ==
        12.0f);                         // written from the final state, before the reset
  CHECK(task.batch.end_cause[0] == 1);  // asked of the task for the ended env only
  CHECK(task.batch.end_cause[1] == -1);
  CHECK(task.batch.obs(0, 0) == 0.0f);  // the new episode's first observation
  CHECK(task.driver_.episode_step[0] == 0);
  CHECK(task.log == std::vector<std::string>{"simulate", "prepare", "advance_phase", "update",
                                             "begin_episodes", "write_observations"});
  task.step(a);
  CHECK(task.batch.truncated[1] == 1);  // the third step of env 1
  CHECK(task.batch.terminated[1] == 0);
  CHECK(task.batch.truncated[0] == 0);  // env 0 is one step into its second episode
  CHECK(task.batch.episode_metrics(0, 1) == 3.0f);
  CHECK(task.batch.end_cause[1] == 0);  // the time limit
  CHECK(task.driver_.done[1] == 1);
  CHECK(task.driver_.done[0] == 0);
}

TEST_CASE(
    "step driver: a task may end an episode on its mode change, and batch.mode is after the resets",
    "[tasks][step_driver]") {
  CounterTask task(2, 100);
  task.end_env_on_transition = 0;
  Eigen::MatrixXf a(1, 2);
  a << 3.0f, 3.0f;  // both pass 2 in the first step: mode 0 -> 1
  task.step(a);
  CHECK(task.batch.mode_to[0] == 1);
  CHECK(task.batch.truncated[0] == 1);  // ended on the change, counted, reset
  CHECK(task.batch.episode_metrics(0, 0) == 3.0f);
  CHECK(task.batch.truncated[1] == 0);  // env 1 goes on in mode 1
  CHECK(task.batch.mode[1] == 1);
  CHECK(task.log == std::vector<std::string>{"simulate", "prepare", "advance_phase", "update",
                                             "begin_episodes", "write_observations"});
}

TEST_CASE("step driver: a termination on the last step is not a truncation",
          "[tasks][step_driver]") {
  CounterTask task(1, 2);
  task.step(Eigen::MatrixXf::Constant(1, 1, 6.0f));
  task.step(Eigen::MatrixXf::Constant(1, 1, 6.0f));  // step 2 = the limit, and 12 > 10
  CHECK(task.batch.terminated[0] == 1);
  CHECK(task.batch.truncated[0] == 0);
}

TEST_CASE("step driver: bad actions are refused with the task and env named",
          "[tasks][step_driver][bad_input]") {
  CounterTask task(3, 10);
  CHECK_THROWS_WITH(task.step(Eigen::MatrixXf::Zero(2, 3)),
                    Contains("counter") && Contains("1 x 3") && Contains("got 2 x 3"));
  Eigen::MatrixXf a = Eigen::MatrixXf::Zero(1, 3);
  a(0, 2) = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_WITH(task.step(a), Contains("counter: env 2") && Contains("non-finite action"));
  CHECK(task.log.empty());  // nothing was stepped
}
