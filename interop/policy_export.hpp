#pragma once
// An rl inference policy (observation normaliser -> optional LSTM/GRU -> actor MLP with ELU ->
// action mean) as an ONNX model in Isaac Lab's export convention (its rsl_rl exporter):
// opset 11, batch 1, no dynamic axes;
//   LSTM:         obs [1, O], h_in [1, 1, H], c_in [1, 1, H] -> actions [1, A], h_out, c_out
//   GRU:          obs [1, O], h_in [1, 1, H]                 -> actions [1, A], h_out
//   feedforward:  obs [1, O]                                 -> actions [1, A]
// The normaliser is Sub (mean) then Div (std + eps). docs/interop.md describes the graph.
//
// rl applies the normaliser as a multiplication by float(1 / (std + eps)), which no float
// divisor reproduces in every case; the model therefore also carries those reciprocals (an
// initializer no node reads, named in the metadata key "ogmp.reciprocal.<divisor>"), and the
// evaluator multiplies by them. Other runtimes divide, within one unit in the last place.
#include <filesystem>
#include <string>

#include "rl/actor_critic.hpp"
#include "rl/normalizer.hpp"

namespace ogmp::interop {

// The serialised ModelProto.
std::string export_onnx(const rl::ActorCritic& model, const rl::Normalizer& normalizer);

// The policy of a checkpoint, written to `out` (atomically).
void export_checkpoint_onnx(const std::filesystem::path& checkpoint,
                            const std::filesystem::path& out);

}  // namespace ogmp::interop
