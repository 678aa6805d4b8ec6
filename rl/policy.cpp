#include "rl/policy.hpp"

#include <cstdio>
#include <sstream>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "common/error.hpp"
#include "rl/checkpoint_files.hpp"

namespace ogmp::rl {
namespace {

std::string join(const std::vector<int>& v) {
  std::ostringstream s;
  for (int x : v) s << ' ' << x;
  return s.str();
}

}  // namespace

void write_policy_sections(Checkpoint& ck, const ActorCritic& model, const Normalizer& normalizer) {
  const ActorCriticSpec& s = model.spec();
  std::ostringstream spec;
  spec.precision(9);
  spec << "obs_dim " << s.obs_dim << "\naction_dim " << s.action_dim << "\nactor_hidden" << join(s.actor_hidden)
       << "\ncritic_hidden" << join(s.critic_hidden) << "\ninit_noise_std " << s.init_noise_std << "\n";
  // Written only for recurrent networks, so feedforward checkpoints stay byte-identical.
  if (s.memory != MemoryKind::kNone) spec << "memory " << memory_kind_name(s.memory) << "\nmemory_hidden " << s.memory_hidden << "\n";
  ck.put("policy.spec", spec.str());
  ck.put_array("policy.params", model.params().values());
  ck.put_array("normalizer.mean", normalizer.mean());
  ck.put_array("normalizer.var", normalizer.var());
  Eigen::Matrix<double, 1, 1> count(normalizer.count());
  ck.put_array("normalizer.count", count);
}

ActorCriticSpec read_policy_spec(const Checkpoint& ck) {
  std::istringstream in(ck.get("policy.spec"));
  ActorCriticSpec s;
  s.actor_hidden.clear();
  s.critic_hidden.clear();
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "obs_dim") ls >> s.obs_dim;
    else if (key == "action_dim") ls >> s.action_dim;
    else if (key == "init_noise_std") ls >> s.init_noise_std;
    else if (key == "memory_hidden") ls >> s.memory_hidden;
    else if (key == "memory") {
      std::string kind;
      ls >> kind;
      try {
        s.memory = memory_kind_from_name(kind);
      } catch (const Error& e) {
        throw Error("checkpoint '" + ck.source().string() + "': " + e.what());
      }
    }
    else if (key == "actor_hidden" || key == "critic_hidden") {
      auto& v = key == "actor_hidden" ? s.actor_hidden : s.critic_hidden;
      for (int x; ls >> x;) v.push_back(x);
    }
  }
  if (s.obs_dim < 1 || s.action_dim < 1) throw Error("checkpoint '" + ck.source().string() + "' has a malformed policy.spec");
  return s;
}

void read_policy_sections(const Checkpoint& ck, ActorCritic& model, Normalizer& normalizer) {
  const ActorCriticSpec s = read_policy_spec(ck);
  const ActorCriticSpec& m = model.spec();
  if (s.obs_dim != m.obs_dim || s.action_dim != m.action_dim || s.actor_hidden != m.actor_hidden ||
      s.critic_hidden != m.critic_hidden || s.memory != m.memory ||
      (s.memory != MemoryKind::kNone && s.memory_hidden != m.memory_hidden)) {
    throw Error("checkpoint '" + ck.source().string() + "' holds a network of another shape (obs " +
                std::to_string(s.obs_dim) + ", actions " + std::to_string(s.action_dim) + ", memory " +
                memory_kind_name(s.memory) + ") than the configured one (obs " + std::to_string(m.obs_dim) + ", actions " +
                std::to_string(m.action_dim) + ", memory " + memory_kind_name(m.memory) + ")");
  }
  ck.get_array("policy.params", model.params().values());
  Eigen::VectorXd mean(s.obs_dim), var(s.obs_dim);
  Eigen::Matrix<double, 1, 1> count;
  ck.get_array("normalizer.mean", mean);
  ck.get_array("normalizer.var", var);
  ck.get_array("normalizer.count", count);
  normalizer.restore(mean, var, count[0]);
}

Policy::Policy(const std::filesystem::path& checkpoint) : Policy(read_policy_spec(Checkpoint::read(checkpoint)), Eigen::VectorXf(), Normalizer()) {
  const Checkpoint ck = Checkpoint::read(checkpoint);
  normalizer_ = Normalizer(model_.spec().obs_dim);
  read_policy_sections(ck, model_, normalizer_);
  if (ck.has("config")) config_toml_ = ck.get("config");
}

Policy::Policy(const ActorCriticSpec& spec, const Eigen::VectorXf& params, const Normalizer& normalizer)
    : model_(spec, 0), normalizer_(normalizer) {
  if (params.size() == model_.params().size()) model_.params().values() = params;
}

void Policy::act(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) {
  const int n = static_cast<int>(obs.cols());
  normalizer_.normalize(obs, obs_norm_);
  actions.resize(model_.spec().action_dim, n);
  const int chunks = (n + kPolicyChunk - 1) / kPolicyChunk;
  if (static_cast<int>(workspaces_.size()) < chunks) workspaces_.resize(static_cast<size_t>(chunks));
  const float* p = model_.params().data();
  const bool recurrent = model_.recurrent();
  if (recurrent && state_.cols() != n) state_.setZero(model_.actor_state_rows(), n);
  tbb::parallel_for(
      tbb::blocked_range<int>(0, chunks, 1),
      [&](const tbb::blocked_range<int>& r) {
        for (int k = r.begin(); k < r.end(); ++k) {
          const int begin = k * kPolicyChunk;
          const int count = std::min(kPolicyChunk, n - begin);
          ActorCritic::Workspace& ws = workspaces_[static_cast<size_t>(k)];
          const Recurrence rec{count, recurrent ? state_.col(begin).data() : nullptr, nullptr};
          actions.middleCols(begin, count) = model_.actor_forward(p, obs_norm_.middleCols(begin, count), ws, rec);
          if (recurrent) model_.actor_final_state(ws, state_.middleCols(begin, count));
        }
      },
      tbb::simple_partitioner());
}

void Policy::reset(const Mask& dones) {
  if (state_.cols() == 0) return;
  if (dones.size() != state_.cols()) throw Error("policy reset: done mask has " + std::to_string(dones.size()) +
                                                 " entries for " + std::to_string(state_.cols()) + " envs");
  for (Eigen::Index e = 0; e < dones.size(); ++e) {
    if (dones[e]) state_.col(e).setZero();
  }
}

std::filesystem::path latest_checkpoint(const std::filesystem::path& run_dir) {
  std::string warning;
  const auto found = find_intact_checkpoint(run_dir, &warning);
  if (!found) {
    throw Error("run directory '" + run_dir.string() + "' has no intact checkpoint (expected " +
                (run_dir / "checkpoints" / "latest.ckpt").string() + " or an iter_N.ckpt beside it)");
  }
  if (!warning.empty()) std::fprintf(stderr, "warning: %s\n", warning.c_str());
  return *found;
}

}  // namespace ogmp::rl
