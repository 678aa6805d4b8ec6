#include "rl/runner.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstring>

#include "common/bytes.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/rng_states.hpp"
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

template <typename T>
std::string to_bytes(const T* p, size_t n) {
  return std::string(reinterpret_cast<const char*>(p), n * sizeof(T));
}
template <typename T>
std::vector<T> from_bytes(const std::string& s) {
  std::vector<T> v(s.size() / sizeof(T));
  std::memcpy(v.data(), s.data(), v.size() * sizeof(T));
  return v;
}

// Where this rank's envs sit among all ranks' (rank order), checked against the blocks: every
// rank but the last holds whole blocks, so that the blocks are the same as in one process.
EnvBlocks rank_blocks(Communicator& comm, int local_envs, int block_envs,
                      std::vector<int>& rank_envs) {
  // Checked here, before anything divides by it (the constructor checks the rest).
  if (block_envs < 1) throw Error("train.inference_chunk must be >= 1");
  rank_envs.clear();
  for (const std::string& s : comm.all_gather(to_bytes(&local_envs, 1)))
    rank_envs.push_back(from_bytes<int>(s).at(0));
  EnvBlocks b;
  b.local_envs = local_envs;
  b.block_envs = block_envs;
  for (int r = 0; r < comm.size(); ++r) {
    const int n = rank_envs[static_cast<size_t>(r)];
    if (r + 1 < comm.size() && (n < 1 || n % block_envs != 0)) {
      throw Error("rank " + std::to_string(r) + " of " + std::to_string(comm.size()) + " holds " +
                  std::to_string(n) + " envs: every rank but the last must hold a multiple of " +
                  std::to_string(block_envs) +
                  " envs (the reduction block), so env.num_envs should be at least that many "
                  "per rank");
    }
    if (r < comm.rank()) b.first_env += n;
    b.total_envs += n;
  }
  return b;
}

}  // namespace

Runner::Runner(VecEnv& env, const ActorCriticSpec& model_spec, const PpoConfig& ppo,
               const RunnerConfig& cfg, Communicator* comm)
    : env_(env),
      cfg_(cfg),
      comm_(comm != nullptr ? *comm : single_),
      blocks_(rank_blocks(comm_, env.spec().num_envs, cfg.inference_chunk, rank_envs_)),
      model_(model_spec, cfg.seed),
      ppo_(model_, ppo, cfg.seed, blocks_, &comm_),
      normalizer_(model_spec.obs_dim),
      buffer_(cfg.steps_per_env, env.spec().num_envs, model_spec.obs_dim, model_spec.action_dim),
      episodes_(env.spec(), cfg.episode_window, blocks_, &comm_) {
  const EnvSpec& s = env.spec();
  if (cfg.steps_per_env < 1 || cfg.inference_chunk < 1 || cfg.episode_window < 1)
    throw Error("train.steps_per_env, inference_chunk and episode_window must be >= 1");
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
  // Rank 0's initial parameters on every rank (the same seed gives the same ones; this makes it
  // so whatever the ranks' builds).
  std::string params =
      to_bytes(model_.params().data(), static_cast<size_t>(model_.params().size()));
  comm_.broadcast(params);
  std::memcpy(model_.params().data(), params.data(), params.size());
  // By global env index: env e of this rank is env first_env + e of the run.
  for (int e = 0; e < s.num_envs; ++e)
    action_rng_.push_back(Rng::stream(cfg.seed, StreamFamily::kActionNoise,
                                      static_cast<uint64_t>(blocks_.first_env + e)));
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
    if (cfg_.empirical_normalization) update_normalizer(obs);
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
  env_steps_ += static_cast<long long>(blocks_.total_envs) * cfg_.steps_per_env;
}

// Every block's statistics (of every rank), merged in block order: rsl_rl's normaliser on the
// whole run's batch, the same on every rank.
void Runner::update_normalizer(const Eigen::MatrixXf& obs) {
  std::vector<double> mine;
  for (int blk = 0; blk < blocks_.local_blocks(); ++blk) {
    const Normalizer::Moments m =
        Normalizer::moments(obs.middleCols(blocks_.block_begin(blk), blocks_.block_size(blk)));
    mine.push_back(m.count);
    mine.insert(mine.end(), m.mean.data(), m.mean.data() + m.mean.size());
    mine.insert(mine.end(), m.var.data(), m.var.data() + m.var.size());
  }
  const Eigen::Index dim = obs.rows();
  for (const std::string& part : comm_.all_gather(to_bytes(mine.data(), mine.size()))) {
    const std::vector<double> v = from_bytes<double>(part);
    for (size_t at = 0; at + 1 + 2 * static_cast<size_t>(dim) <= v.size(); at += 1 + 2 * dim) {
      Normalizer::Moments m;
      m.count = v[at];
      m.mean = Eigen::Map<const Eigen::VectorXd>(v.data() + at + 1, dim);
      m.var = Eigen::Map<const Eigen::VectorXd>(v.data() + at + 1 + dim, dim);
      normalizer_.merge(m);
    }
  }
}

void Runner::check_ranks_agree() {
  if (comm_.size() == 1) return;
  // FNV-1a of the parameters and the learning rate.
  uint64_t h = 1469598103934665603ULL;
  const auto mix = [&h](const void* p, size_t n) {
    for (size_t i = 0; i < n; ++i) {
      h ^= static_cast<const unsigned char*>(p)[i];
      h *= 1099511628211ULL;
    }
  };
  mix(model_.params().data(), sizeof(float) * static_cast<size_t>(model_.params().size()));
  const float lr = ppo_.learning_rate();
  mix(&lr, sizeof(lr));
  const std::vector<std::string> all = comm_.all_gather(to_bytes(&h, 1));
  for (size_t r = 1; r < all.size(); ++r) {
    if (all[r] != all[0]) {
      comm_.abort("after iteration " + std::to_string(iteration_) + " the parameters of rank " +
                  std::to_string(r) +
                  " differ from rank 0's: the ranks must run the same ogmp build on CPUs of the "
                  "same instruction set (-DOGMP_ARCH, README)");
    }
  }
}

IterationLog Runner::iterate() {
  const auto t_start = Clock::now();
  seconds_env_ = seconds_inference_ = 0;
  const EnvTiming timing_start = env_.timing();
  collect();
  auto t0 = Clock::now();
  compute_advantages(buffer_, ppo_.config().gamma, ppo_.config().lam);
  normalize_advantages(buffer_, blocks_, comm_);
  IterationLog log;
  log.update = ppo_.update(buffer_);
  check_ranks_agree();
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
  const long long steps = static_cast<long long>(blocks_.total_envs) * cfg_.steps_per_env;
  log.steps_per_s = static_cast<double>(steps) / std::max(1e-9, log.seconds_total);
  if (comm_.size() > 1) {
    // Each rank's own rollout rate (its env steps over its env and inference time).
    const double mine = static_cast<double>(s.num_envs) * cfg_.steps_per_env /
                        std::max(1e-9, log.seconds_env + log.seconds_inference);
    for (const std::string& r : comm_.all_gather(to_bytes(&mine, 1)))
      log.rank_steps_per_s.push_back(from_bytes<double>(r).at(0));
  }
  EpisodeSummary episodes = episodes_.summary(steps);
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
  // Optimiser and schedule (the same on every rank).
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
  episodes_.save_window(ck);

  // The per-env state of every rank, joined in rank order on rank 0: random streams, running
  // episodes, memory states, the env's own state.
  const Eigen::Index s_actor = actor_state_.rows(), s_critic = critic_state_.rows();
  ByteWriter w;
  w.array(pack_rngs(action_rng_))
      .array(episodes_.running_return())
      .array(episodes_.running_length());
  if (model_.recurrent()) w.array(actor_state_).array(critic_state_);
  const std::vector<std::string> parts = comm_.gather(std::move(w).str());
  const std::vector<std::string> env_parts = comm_.gather(env_.save_state());
  if (!comm_.is_root()) return;
  const Eigen::Index total = blocks_.total_envs;
  RngStates all_rng(2 * total);
  Eigen::VectorXd all_return(total);
  Eigen::VectorXi all_length(total);
  Eigen::MatrixXf all_actor(s_actor, total), all_critic(s_critic, total);
  Eigen::Index first = 0;
  for (size_t r = 0; r < parts.size(); ++r) {
    const Eigen::Index n = rank_envs_[r];
    ByteReader in(parts[r], "rank " + std::to_string(r) + "'s state");
    RngStates part_rng(2 * n);
    Eigen::VectorXd part_return(n);
    Eigen::VectorXi part_length(n);
    in.array(part_rng).array(part_return).array(part_length);
    all_rng.segment(2 * first, 2 * n) = part_rng;
    all_return.segment(first, n) = part_return;
    all_length.segment(first, n) = part_length;
    if (model_.recurrent()) {
      Eigen::MatrixXf a(s_actor, n), c(s_critic, n);
      in.array(a).array(c);
      all_actor.middleCols(first, n) = a;
      all_critic.middleCols(first, n) = c;
    }
    first += n;
  }
  ck.put_array("action_rng", all_rng);
  ck.put_array("running_return", all_return);
  ck.put_array("running_length", all_length);
  if (model_.recurrent()) {
    ck.put_array("memory.actor_state", all_actor);
    ck.put_array("memory.critic_state", all_critic);
  }
  ck.put("env_state", env_.merge_states(env_parts, rank_envs_));
  ck.write(file);
}

std::string Runner::load(const std::filesystem::path& file) {
  // Rank 0 reads (and checks) the file; every rank parses the same bytes.
  Checkpoint ck;
  if (comm_.size() == 1) {
    ck = Checkpoint::read(file);
  } else {
    std::string bytes;
    if (comm_.is_root()) {
      (void)Checkpoint::read(file);
      bytes = read_file(file);
    }
    comm_.broadcast(bytes);
    ck = Checkpoint::parse(bytes, file);
  }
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
  episodes_.load_window(ck);

  // The whole run's per-env state; this rank takes its envs' share.
  const Eigen::Index total = blocks_.total_envs, first = blocks_.first_env, n = blocks_.local_envs;
  RngStates rng(2 * total);
  ck.get_array("action_rng", rng);
  unpack_rngs(rng.segment(2 * first, 2 * n), action_rng_);
  Eigen::VectorXd running_return(total);
  Eigen::VectorXi running_length(total);
  ck.get_array("running_return", running_return);
  ck.get_array("running_length", running_length);
  episodes_.running_return() = running_return.segment(first, n);
  episodes_.running_length() = running_length.segment(first, n);
  if (model_.recurrent()) {
    Eigen::MatrixXf a(actor_state_.rows(), total), c(critic_state_.rows(), total);
    ck.get_array("memory.actor_state", a);
    ck.get_array("memory.critic_state", c);
    actor_state_ = a.middleCols(first, n);
    critic_state_ = c.middleCols(first, n);
  }
  const std::string not_restored = env_.load_state(env_.slice_state(
      ck.get("env_state"), static_cast<int>(total), static_cast<int>(first), static_cast<int>(n)));
  if (!not_restored.empty()) {
    // The episodes in progress are gone: what the learner carried of them goes too.
    actor_state_.setZero();
    critic_state_.setZero();
    episodes_.forget_running_episodes();
  }
  return not_restored;
}

}  // namespace ogmp::rl
