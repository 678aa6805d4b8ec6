#include "rl/actor_critic.hpp"

#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "common/memory_budget.hpp"

namespace ogmp::rl {
namespace {

// The MLP's input: the memory's output for a recurrent network, the observations otherwise.
const Eigen::MatrixXf* run_memory(const Memory& memory, const float* params, const MatRef& obs,
                                  Memory::Workspace& ws, const Recurrence& rec) {
  if (!memory.active()) return nullptr;
  const int batch = rec.batch > 0 ? rec.batch : static_cast<int>(obs.cols());
  const Eigen::Index rows = rec.state != nullptr ? memory.state_rows() : 0;
  const Eigen::Map<const Eigen::MatrixXf> state(rec.state, rows, rows > 0 ? batch : 0);
  return &memory.forward(params, obs, batch, state, rec.reset, ws);
}

std::string count_text(double n) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", n);
  return text;
}

// An upper bound of the parameter count, in double so that no product of sizes overflows.
double parameter_estimate(const ActorCriticSpec& spec) {
  const auto mlp = [](double in, const std::vector<int>& hidden, double out) {
    double n = 0;
    for (int h : hidden) {
      n += (in + 1) * h;
      in = h;
    }
    return n + (in + 1) * out;
  };
  const bool recurrent = spec.memory != MemoryKind::kNone;
  const double h = spec.memory_hidden;
  const double memory =
      recurrent ? 4 * h * (spec.obs_dim + h + 2) : 0;  // an LSTM's 4 gates; a GRU has 3
  const double in = recurrent ? h : spec.obs_dim;
  return 2 * memory + mlp(in, spec.actor_hidden, spec.action_dim) + mlp(in, spec.critic_hidden, 1) +
         spec.action_dim;
}

}  // namespace

ActorCritic::ActorCritic(const ActorCriticSpec& spec, uint64_t seed) : spec_(spec) {
  if (spec.obs_dim < 1 || spec.action_dim < 1)
    throw Error("actor-critic needs obs_dim and action_dim >= 1");
  if (!(spec.init_noise_std > 0.0f)) throw Error("policy.init_noise_std must be positive");
  // Values, gradient, Adam's two moments and the per-thread gradients of the update: about 8
  // float copies of the parameters. An oversized network is refused here, not by bad_alloc.
  const double params = parameter_estimate(spec);
  check_memory_estimate(
      params * sizeof(float) * 8,
      "the policy network (policy.actor_hidden, policy.critic_hidden, policy.memory_hidden)",
      count_text(params) + " parameters x 4 bytes x about 8 copies");
  // Layout: [actor memory | actor MLP | log-std | critic memory | critic MLP], so each network's
  // gradient is one contiguous block. Without memory this is the original [actor | log-std |
  // critic].
  const bool recurrent = spec.memory != MemoryKind::kNone;
  const int mlp_in = recurrent ? spec.memory_hidden : spec.obs_dim;
  actor_memory_ = Memory(params_, spec.memory, spec.obs_dim, spec.memory_hidden);
  actor_ = Mlp(params_, mlp_in, spec.actor_hidden, spec.action_dim, recurrent);
  log_std_offset_ = params_.add(spec.action_dim);
  critic_offset_ = params_.size();
  critic_memory_ = Memory(params_, spec.memory, spec.obs_dim, spec.memory_hidden);
  critic_ = Mlp(params_, mlp_in, spec.critic_hidden, 1, recurrent);
  // Initialisation order: a feedforward network draws exactly what it always drew.
  Rng rng = Rng::stream(seed, StreamFamily::kNetworkInit, 0);
  actor_memory_.init(params_.data(), rng);
  actor_.init(params_.data(), rng);
  critic_memory_.init(params_.data(), rng);
  critic_.init(params_.data(), rng);
  params_.values()
      .segment(log_std_offset_, spec.action_dim)
      .setConstant(std::log(spec.init_noise_std));
  spec_.products = resolve_learner_products(spec.products);
  actor_memory_.set_products(spec_.products);
  actor_.set_products(spec_.products);
  critic_memory_.set_products(spec_.products);
  critic_.set_products(spec_.products);
}

const Eigen::MatrixXf& ActorCritic::actor_forward(const float* params, const MatRef& obs,
                                                  Workspace& ws, const Recurrence& rec) const {
  const Eigen::MatrixXf* h = run_memory(actor_memory_, params, obs, ws.actor_memory, rec);
  return h != nullptr ? actor_.forward(params, *h, ws.actor)
                      : actor_.forward(params, obs, ws.actor);
}

const Eigen::MatrixXf& ActorCritic::critic_forward(const float* params, const MatRef& obs,
                                                   Workspace& ws, const Recurrence& rec) const {
  const Eigen::MatrixXf* h = run_memory(critic_memory_, params, obs, ws.critic_memory, rec);
  return h != nullptr ? critic_.forward(params, *h, ws.critic)
                      : critic_.forward(params, obs, ws.critic);
}

void ActorCritic::actor_backward(const float* params, Workspace& ws, const MatRef& dmu,
                                 float* grad) const {
  if (!actor_memory_.active()) return actor_.backward(params, ws.actor, dmu, grad, nullptr);
  actor_.backward(params, ws.actor, dmu, grad, &ws.dmemory);
  actor_memory_.backward(params, ws.actor_memory, ws.dmemory, grad);
}

void ActorCritic::critic_backward(const float* params, Workspace& ws, const MatRef& dv,
                                  float* grad) const {
  if (!critic_memory_.active()) return critic_.backward(params, ws.critic, dv, grad, nullptr);
  critic_.backward(params, ws.critic, dv, grad, &ws.dmemory);
  critic_memory_.backward(params, ws.critic_memory, ws.dmemory, grad);
}

}  // namespace ogmp::rl
