#include "rl/runner.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "common/error.hpp"
#include "rl/checkpoint.hpp"
#include "rl/gae.hpp"
#include "rl/gaussian.hpp"
#include "rl/policy.hpp"

namespace ogmp::rl {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

Runner::Runner(VecEnv& env, const ActorCriticSpec& model_spec, const PpoConfig& ppo,
               const RunnerConfig& cfg)
    : env_(env),
      cfg_(cfg),
      model_(model_spec, cfg.seed),
      ppo_(model_, ppo, cfg.seed),
      normalizer_(model_spec.obs_dim),
      buffer_(cfg.steps_per_env, env.spec().num_envs, model_spec.obs_dim, model_spec.action_dim),
      episodes_(env.spec(), cfg.episode_window) {
  const EnvSpec& s = env.spec();
  if (s.obs_dim != model_spec.obs_dim || s.action_dim != model_spec.action_dim) {
    throw Error("policy dimensions do not match the task's observation/action sizes");
  }
  if (static_cast<long long>(cfg.steps_per_env) * s.num_envs < ppo.num_mini_batches) {
    throw Error("rollout (steps_per_env x num_envs) is smaller than the number of minibatches");
  }
  if (model_spec.memory != MemoryKind::kNone && s.num_envs < ppo.num_mini_batches) {
    throw Error("a recurrent policy's minibatches are whole envs: ppo.num_mini_batches (" +
                std::to_string(ppo.num_mini_batches) + ") exceeds env.num_envs (" +
                std::to_string(s.num_envs) + ")");
  }
  for (int e = 0; e < s.num_envs; ++e)
    action_rng_.push_back(
        Rng::stream(cfg.seed, StreamFamily::kActionNoise, static_cast<uint64_t>(e)));
  const int chunks = (s.num_envs + cfg.inference_chunk - 1) / cfg.inference_chunk;
  workspaces_.resize(static_cast<size_t>(chunks));
  actions_.resize(s.action_dim, s.num_envs);
  if (model_.recurrent()) {
    actor_state_.setZero(model_.actor_state_rows(), s.num_envs);
    critic_state_.setZero(model_.critic_state_rows(), s.num_envs);
    buffer_.allocate_states(model_.actor_state_rows(), model_.critic_state_rows());
  }
  env_.reset(cfg.seed);
}

void Runner::act(const Eigen::MatrixXf& obs_norm, int t) {
  const int n = env_.spec().num_envs;
  const int chunk = cfg_.inference_chunk;
  const float* p = model_.params().data();
  const Eigen::VectorXf log_std = model_.log_std(p);
  const Eigen::ArrayXf std = log_std.array().exp();
  const float log_norm = -log_std.sum() - static_cast<float>(log_std.size()) * kHalfLog2Pi;
  const bool recurrent = model_.recurrent();
  tbb::parallel_for(
      tbb::blocked_range<int>(0, static_cast<int>(workspaces_.size()), 1),
      [&](const tbb::blocked_range<int>& r) {
        for (int k = r.begin(); k < r.end(); ++k) {
          const int begin = k * chunk;
          const int count = std::min(chunk, n - begin);
          ActorCritic::Workspace& ws = workspaces_[static_cast<size_t>(k)];
          const auto obs = obs_norm.middleCols(begin, count);
          Recurrence actor_rec, critic_rec;
          if (recurrent) {
            // Store the states the actions are taken from (rsl_rl stores them before act).
            for (int j = 0; j < count; ++j) {
              buffer_.actor_state.col(buffer_.index(t, begin + j)) = actor_state_.col(begin + j);
              buffer_.critic_state.col(buffer_.index(t, begin + j)) = critic_state_.col(begin + j);
            }
            actor_rec = {count, actor_state_.col(begin).data(), nullptr};
            critic_rec = {count, critic_state_.col(begin).data(), nullptr};
          }
          const Eigen::MatrixXf& mu = model_.actor_forward(p, obs, ws, actor_rec);
          const Eigen::MatrixXf& v = model_.critic_forward(p, obs, ws, critic_rec);
          if (recurrent) {
            model_.actor_final_state(ws, actor_state_.middleCols(begin, count));
            model_.critic_final_state(ws, critic_state_.middleCols(begin, count));
          }
          for (int j = 0; j < count; ++j) {
            const int e = begin + j;
            const Eigen::Index i = buffer_.index(t, e);
            Rng& rng = action_rng_[static_cast<size_t>(e)];
            float sq = 0.0f;
            for (Eigen::Index a = 0; a < mu.rows(); ++a) {
              const float z = rng.normal();
              actions_(a, e) = mu(a, j) + std[a] * z;
              sq += z * z;
            }
            buffer_.obs.col(i) = obs.col(j);
            buffer_.actions.col(i) = actions_.col(e);
            buffer_.mu.col(i) = mu.col(j);
            buffer_.log_prob[i] = -0.5f * sq + log_norm;
            buffer_.values[i] = v(0, j);
          }
        }
      },
      tbb::simple_partitioner());
}

// What the algorithm keeps of a step: the reward with the time-out bootstrap, the episode ends,
// and a zero memory for every env whose episode ended.
void Runner::store_step(const StepBatch& b, int t) {
  const float gamma = ppo_.config().gamma;
  for (int e = 0; e < env_.spec().num_envs; ++e) {
    const Eigen::Index i = buffer_.index(t, e);
    float r = b.reward[e];
    // Time-out bootstrapping (rsl_rl): a truncated episode still had value left.
    if (b.truncated[e]) r += gamma * buffer_.values[i];
    buffer_.rewards[i] = r;
    buffer_.dones[i] = (b.terminated[e] || b.truncated[e]) ? 1 : 0;
    // A new episode starts from a zero memory (rsl_rl's reset(dones)).
    if (buffer_.dones[i] && model_.recurrent()) {
      actor_state_.col(e).setZero();
      critic_state_.col(e).setZero();
    }
  }
}

// Values of the states after the last step, for bootstrapping the advantages.
void Runner::bootstrap_values() {
  const int n = env_.spec().num_envs;
  const Eigen::MatrixXf& obs = env_.batch().obs;
  normalizer_.normalize(obs, obs_norm_);
  const float* p = model_.params().data();
  const int chunk = cfg_.inference_chunk;
  tbb::parallel_for(
      tbb::blocked_range<int>(0, static_cast<int>(workspaces_.size()), 1),
      [&](const tbb::blocked_range<int>& r) {
        for (int k = r.begin(); k < r.end(); ++k) {
          const int begin = k * chunk;
          const int count = std::min(chunk, n - begin);
          // The critic's memory state is read, not advanced: the next rollout starts from it.
          const Recurrence rec{
              count, critic_state_.size() > 0 ? critic_state_.col(begin).data() : nullptr, nullptr};
          const Eigen::MatrixXf& v = model_.critic_forward(
              p, obs_norm_.middleCols(begin, count), workspaces_[static_cast<size_t>(k)], rec);
          buffer_.last_values.segment(begin, count) = v.row(0).transpose();
        }
      },
      tbb::simple_partitioner());
}

void Runner::collect() {
  buffer_.log_std = model_.log_std(model_.params().data());
  episodes_.begin_iteration();
  for (int t = 0; t < cfg_.steps_per_env; ++t) {
    auto t0 = Clock::now();
    const Eigen::MatrixXf& obs = env_.batch().obs;
    if (cfg_.empirical_normalization) normalizer_.update(obs);
    normalizer_.normalize(obs, obs_norm_);
    act(obs_norm_, t);
    seconds_inference_ += seconds_since(t0);

    t0 = Clock::now();
    env_.step(actions_);
    seconds_env_ += seconds_since(t0);

    store_step(env_.batch(), t);
    episodes_.record(env_.batch());
  }
  const auto t0 = Clock::now();
  bootstrap_values();
  seconds_inference_ += seconds_since(t0);
  env_steps_ += static_cast<long long>(env_.spec().num_envs) * cfg_.steps_per_env;
}

IterationLog Runner::iterate() {
  const auto t_start = Clock::now();
  seconds_env_ = seconds_inference_ = 0;
  const EnvTiming timing_start = env_.timing();
  collect();
  auto t0 = Clock::now();
  compute_advantages(buffer_, ppo_.config().gamma, ppo_.config().lam);
  normalize_advantages(buffer_);
  IterationLog log;
  log.update = ppo_.update(buffer_);
  log.seconds_learner = seconds_since(t0);
  ++iteration_;

  const EnvSpec& s = env_.spec();
  log.iteration = iteration_;
  log.env_steps = env_steps_;
  log.seconds_env = seconds_env_;
  log.seconds_physics = env_.timing().physics - timing_start.physics;
  log.seconds_task = env_.timing().task - timing_start.task;
  log.seconds_inference = seconds_inference_;
  log.seconds_total = seconds_since(t_start);
  log.steps_per_s =
      static_cast<double>(s.num_envs) * cfg_.steps_per_env / std::max(1e-9, log.seconds_total);
  EpisodeSummary episodes =
      episodes_.summary(static_cast<long long>(s.num_envs) * cfg_.steps_per_env);
  log.mean_return = episodes.mean_return;
  log.mean_length = episodes.mean_length;
  log.episodes_finished = episodes.episodes_finished;
  log.episode_metrics = std::move(episodes.episode_metrics);
  log.reward_terms = std::move(episodes.reward_terms);
  return log;
}

void Runner::save(const std::filesystem::path& file, const std::string& config_toml) {
  Checkpoint ck;
  write_policy_sections(ck, model_, normalizer_);
  ck.put("config", config_toml);
  // Optimiser and schedule.
  Ppo& ppo = ppo_;
  ck.put_array("adam.m", ppo.optimizer().first_moment());
  ck.put_array("adam.v", ppo.optimizer().second_moment());
  Eigen::Matrix<long long, 3, 1> counters(ppo.optimizer().steps(),
                                          static_cast<long long>(ppo.updates_done()), iteration_);
  ck.put_array("counters", counters);
  Eigen::Matrix<long long, 1, 1> steps(env_steps_);
  ck.put_array("env_steps", steps);
  Eigen::Matrix<float, 1, 1> lr(ppo_.learning_rate());
  ck.put_array("learning_rate", lr);
  // Random streams and episode bookkeeping.
  Eigen::Matrix<uint64_t, Eigen::Dynamic, 1> rng(2 * action_rng_.size());
  for (size_t e = 0; e < action_rng_.size(); ++e) {
    rng[static_cast<Eigen::Index>(2 * e)] = action_rng_[e].state();
    rng[static_cast<Eigen::Index>(2 * e + 1)] = action_rng_[e].increment();
  }
  ck.put_array("action_rng", rng);
  episodes_.save(ck);
  if (model_.recurrent()) {
    ck.put_array("memory.actor_state", actor_state_);
    ck.put_array("memory.critic_state", critic_state_);
  }
  ck.put("env_state", env_.save_state());
  ck.write(file);
}

std::string Runner::load(const std::filesystem::path& file) {
  const Checkpoint ck = Checkpoint::read(file);
  read_policy_sections(ck, model_, normalizer_);
  ck.get_array("adam.m", ppo_.optimizer().first_moment());
  ck.get_array("adam.v", ppo_.optimizer().second_moment());
  Eigen::Matrix<long long, 3, 1> counters;
  ck.get_array("counters", counters);
  ppo_.optimizer().steps() = counters[0];
  ppo_.updates_done() = static_cast<uint64_t>(counters[1]);
  iteration_ = static_cast<int>(counters[2]);
  Eigen::Matrix<long long, 1, 1> steps;
  ck.get_array("env_steps", steps);
  env_steps_ = steps[0];
  Eigen::Matrix<float, 1, 1> lr;
  ck.get_array("learning_rate", lr);
  ppo_.set_learning_rate(lr[0]);
  Eigen::Matrix<uint64_t, Eigen::Dynamic, 1> rng(2 * action_rng_.size());
  ck.get_array("action_rng", rng);
  for (size_t e = 0; e < action_rng_.size(); ++e) {
    action_rng_[e].restore(rng[static_cast<Eigen::Index>(2 * e)],
                           rng[static_cast<Eigen::Index>(2 * e + 1)]);
  }
  episodes_.load(ck);
  if (model_.recurrent()) {
    ck.get_array("memory.actor_state", actor_state_);
    ck.get_array("memory.critic_state", critic_state_);
  }
  const std::string not_restored = env_.load_state(ck.get("env_state"));
  if (!not_restored.empty()) {
    // The episodes in progress are gone: what the learner carried of them goes too.
    actor_state_.setZero();
    critic_state_.setZero();
    episodes_.forget_running_episodes();
  }
  return not_restored;
}

}  // namespace ogmp::rl
