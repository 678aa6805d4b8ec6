// libFuzzer harness: checkpoint bytes -> Checkpoint::parse, the policy spec, and (for networks
// small enough to build quickly) the policy sections into a network of that spec. Any input
// gives a checkpoint or an ogmp::Error, never a crash or another exception type.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "common/error.hpp"
#include "rl/actor_critic.hpp"
#include "rl/checkpoint.hpp"
#include "rl/normalizer.hpp"
#include "rl/policy.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const ogmp::rl::Checkpoint ck = ogmp::rl::Checkpoint::parse(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.ckpt");
    if (!ck.has("policy.spec")) return 0;
    const ogmp::rl::ActorCriticSpec spec = ogmp::rl::read_policy_spec(ck);
    (void)ogmp::rl::describe_checkpoint(ck);
    // Valid but large networks cost time, not coverage.
    long long width = spec.obs_dim + spec.action_dim + spec.memory_hidden;
    for (int h : spec.actor_hidden) width += h;
    for (int h : spec.critic_hidden) width += h;
    if (width > 512 || spec.actor_hidden.size() + spec.critic_hidden.size() > 8) return 0;
    ogmp::rl::ActorCritic model(spec, 1);
    ogmp::rl::Normalizer normalizer(spec.obs_dim);
    ogmp::rl::read_policy_sections(ck, model, normalizer);
  } catch (const ogmp::Error&) {
  }
  return 0;
}
