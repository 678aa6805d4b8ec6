#include "rl/policy.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/error.hpp"
#include "rl/checkpoint_files.hpp"

namespace ogmp::rl {
namespace {

std::string join(const std::vector<int>& v) {
  std::ostringstream s;
  for (int x : v) s << ' ' << x;
  return s.str();
}

// "task 'soccer-kick', robot 'berkeley_humanoid'" from the run config a checkpoint carries.
std::string task_of(const Checkpoint& ck) {
  if (!ck.has("config")) return "an unknown task (no config section)";
  try {
    const toml::table t = toml::parse(ck.get("config"));
    std::string out = "task '" + t["task"].value_or(std::string("?")) + "'";
    if (const auto robot = t["robot"].value<std::string>()) out += ", robot '" + *robot + "'";
    return out;
  } catch (const toml::parse_error&) {
    return "an unknown task (unreadable config section)";
  }
}

std::string shape_text(const ActorCriticSpec& s) {
  std::string out = "obs " + std::to_string(s.obs_dim) + ", actions " +
                    std::to_string(s.action_dim) + ", memory " + memory_kind_name(s.memory);
  if (s.memory != MemoryKind::kNone) out += " " + std::to_string(s.memory_hidden);
  return out + ", actor hidden [" + join(s.actor_hidden) + " ], critic hidden [" +
         join(s.critic_hidden) + " ]";
}

}  // namespace

std::string describe_checkpoint(const Checkpoint& ck) {
  return "checkpoint '" + ck.source().string() + "' (" + task_of(ck) + ")";
}

void write_policy_sections(Checkpoint& ck, const ActorCritic& model, const Normalizer& normalizer) {
  const ActorCriticSpec& s = model.spec();
  std::ostringstream spec;
  spec.precision(9);
  spec << "obs_dim " << s.obs_dim << "\naction_dim " << s.action_dim << "\nactor_hidden"
       << join(s.actor_hidden) << "\ncritic_hidden" << join(s.critic_hidden) << "\ninit_noise_std "
       << s.init_noise_std << "\n";
  // Written only for recurrent networks, so feedforward checkpoints stay byte-identical.
  if (s.memory != MemoryKind::kNone)
    spec << "memory " << memory_kind_name(s.memory) << "\nmemory_hidden " << s.memory_hidden
         << "\n";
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
    if (key == "obs_dim")
      ls >> s.obs_dim;
    else if (key == "action_dim")
      ls >> s.action_dim;
    else if (key == "init_noise_std")
      ls >> s.init_noise_std;
    else if (key == "memory_hidden")
      ls >> s.memory_hidden;
    else if (key == "memory") {
      std::string kind;
      ls >> kind;
      try {
        s.memory = memory_kind_from_name(kind);
      } catch (const Error& e) {
        throw Error("checkpoint '" + ck.source().string() + "': " + e.what());
      }
    } else if (key == "actor_hidden" || key == "critic_hidden") {
      auto& v = key == "actor_hidden" ? s.actor_hidden : s.critic_hidden;
      for (int x; ls >> x;) v.push_back(x);
    }
  }
  // Sizes a training run can have (the config's bounds); anything else is damage or a crafted
  // file, refused before a network of that size is allocated.
  const auto bad = [&](const std::string& what) {
    throw Error("checkpoint '" + ck.source().string() + "' has a malformed policy.spec (" + what +
                ")");
  };
  constexpr int kMaxDim = 1 << 20;
  if (s.obs_dim < 1 || s.obs_dim > kMaxDim || s.action_dim < 1 || s.action_dim > kMaxDim)
    bad("obs_dim and action_dim must be in [1, 2^20]");
  for (const auto* layers : {&s.actor_hidden, &s.critic_hidden}) {
    for (int h : *layers) {
      if (h < 1 || h > kMaxDim) bad("hidden layer sizes must be in [1, 2^20]");
    }
  }
  if (s.memory != MemoryKind::kNone && (s.memory_hidden < 1 || s.memory_hidden > 4096))
    bad("memory_hidden must be in [1, 4096]");
  if (!(s.init_noise_std > 0.0f) || !std::isfinite(s.init_noise_std))
    bad("init_noise_std must be positive and finite");
  return s;
}

void read_policy_sections(const Checkpoint& ck, ActorCritic& model, Normalizer& normalizer) {
  const ActorCriticSpec s = read_policy_spec(ck);
  const ActorCriticSpec& m = model.spec();
  if (s.obs_dim != m.obs_dim || s.action_dim != m.action_dim || s.actor_hidden != m.actor_hidden ||
      s.critic_hidden != m.critic_hidden || s.memory != m.memory ||
      (s.memory != MemoryKind::kNone && s.memory_hidden != m.memory_hidden)) {
    throw Error(describe_checkpoint(ck) + " holds a network of another shape (" + shape_text(s) +
                ") than the configured one (" + shape_text(m) +
                "): was it written for another task or robot?");
  }
  ck.get_array("policy.params", model.params().values());
  Eigen::VectorXd mean(s.obs_dim), var(s.obs_dim);
  Eigen::Matrix<double, 1, 1> count;
  ck.get_array("normalizer.mean", mean);
  ck.get_array("normalizer.var", var);
  ck.get_array("normalizer.count", count);
  normalizer.restore(mean, var, count[0]);
}

Policy::Policy(const std::filesystem::path& checkpoint) : Policy(Checkpoint::read(checkpoint)) {}

Policy::Policy(const Checkpoint& ck)
    : Policy(read_policy_spec(ck), Eigen::VectorXf(), Normalizer()) {
  source_ = describe_checkpoint(ck);
  normalizer_ = Normalizer(model_.spec().obs_dim);
  read_policy_sections(ck, model_, normalizer_);
  if (ck.has("config")) config_toml_ = ck.get("config");
}

Policy::Policy(const ActorCriticSpec& spec, const Eigen::VectorXf& params,
               const Normalizer& normalizer)
    : model_(spec, 0), normalizer_(normalizer) {
  if (params.size() == model_.params().size()) model_.params().values() = params;
}

void Policy::check_env(const EnvSpec& env, const std::string& task) const {
  const ActorCriticSpec& s = model_.spec();
  if (s.obs_dim == env.obs_dim && s.action_dim == env.action_dim) return;
  throw Error(source_ + " holds a policy with " + std::to_string(s.obs_dim) + " observations and " +
              std::to_string(s.action_dim) + " actions; " + task + " has " +
              std::to_string(env.obs_dim) + " observations and " + std::to_string(env.action_dim) +
              " actions (a checkpoint of another task or robot?)");
}

Eigen::VectorXf Policy::action_std() const {
  return log_std().array().exp();
}

Eigen::VectorXf Policy::log_std() const {
  return model_.log_std(model_.params().data());
}

void Policy::act(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) {
  const int n = static_cast<int>(obs.cols());
  if (obs.rows() != model_.spec().obs_dim) {
    throw Error(source_ + " holds a policy for " + std::to_string(model_.spec().obs_dim) +
                " observations, given " + std::to_string(obs.rows()) +
                " (a checkpoint of another task or robot?)");
  }
  normalizer_.normalize(obs, obs_norm_);
  actions.resize(model_.spec().action_dim, n);
  const int chunks = (n + kPolicyChunk - 1) / kPolicyChunk;
  if (static_cast<int>(workspaces_.size()) < chunks)
    workspaces_.resize(static_cast<size_t>(chunks));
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
          actions.middleCols(begin, count) =
              model_.actor_forward(p, obs_norm_.middleCols(begin, count), ws, rec);
          if (recurrent) model_.actor_final_state(ws, state_.middleCols(begin, count));
        }
      },
      tbb::simple_partitioner());
}

void Policy::reset(const Mask& dones) {
  if (state_.cols() == 0) return;
  if (dones.size() != state_.cols())
    throw Error("policy reset: done mask has " + std::to_string(dones.size()) + " entries for " +
                std::to_string(state_.cols()) + " envs");
  for (Eigen::Index e = 0; e < dones.size(); ++e) {
    if (dones[e]) state_.col(e).setZero();
  }
}

std::filesystem::path latest_checkpoint(const std::filesystem::path& run_dir) {
  std::string warning;
  const auto found = find_intact_checkpoint(run_dir, &warning);
  if (!found) {
    throw Error("run directory '" + run_dir.string() + "' has no intact checkpoint (expected " +
                (run_dir / "checkpoints" / "latest.ckpt").string() +
                " or an iter_N.ckpt beside it)");
  }
  if (!warning.empty()) std::fprintf(stderr, "warning: %s\n", warning.c_str());
  return *found;
}

}  // namespace ogmp::rl
