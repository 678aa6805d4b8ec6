// Writes the ONNX seed corpus (fuzz/corpus/onnx/): small policies exported by interop's own
// exporter (feedforward, LSTM, GRU), so that the fuzzer starts from graphs that load and run.
//   build-asan/fuzz/make_onnx_seeds fuzz/corpus/onnx      (fuzz/run.sh builds it)
#include <fstream>
#include <iostream>
#include <string>

#include "interop/policy_export.hpp"
#include "rl/actor_critic.hpp"
#include "rl/normalizer.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_onnx_seeds DIR\n";
    return 2;
  }
  using ogmp::rl::MemoryKind;
  const struct {
    const char* name;
    MemoryKind memory;
  } kinds[] = {
      {"feedforward", MemoryKind::kNone}, {"lstm", MemoryKind::kLstm}, {"gru", MemoryKind::kGru}};
  for (const auto& k : kinds) {
    ogmp::rl::ActorCriticSpec spec;
    spec.obs_dim = 3;
    spec.action_dim = 2;
    spec.actor_hidden = {4};
    spec.critic_hidden = {4};
    spec.memory = k.memory;
    spec.memory_hidden = 3;
    spec.init_noise_std = 1.0f;
    const ogmp::rl::ActorCritic model(spec, 1);
    const std::string path = std::string(argv[1]) + "/" + k.name + ".onnx";
    std::ofstream(path, std::ios::binary)
        << ogmp::interop::export_onnx(model, ogmp::rl::Normalizer(spec.obs_dim));
    std::cout << path << "\n";
  }
  return 0;
}
