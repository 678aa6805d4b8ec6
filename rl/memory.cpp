#include "rl/memory.hpp"

#include "common/error.hpp"

namespace ogmp::rl {

MemoryKind memory_kind_from_name(const std::string& name) {
  if (name == "none") return MemoryKind::kNone;
  if (name == "lstm") return MemoryKind::kLstm;
  if (name == "gru") return MemoryKind::kGru;
  throw Error("unknown recurrent memory '" + name + "' (expected \"none\", \"lstm\" or \"gru\")");
}

std::string memory_kind_name(MemoryKind kind) {
  switch (kind) {
    case MemoryKind::kLstm:
      return "lstm";
    case MemoryKind::kGru:
      return "gru";
    case MemoryKind::kNone:
      break;
  }
  return "none";
}

Memory::Memory(ParameterSet& params, MemoryKind kind, int in, int hidden)
    : kind_(kind), hidden_(hidden) {
  if (kind != MemoryKind::kNone && hidden < 1) throw Error("policy.memory_hidden must be >= 1");
  if (kind == MemoryKind::kLstm) lstm_ = Lstm(params, in, hidden);
  if (kind == MemoryKind::kGru) gru_ = Gru(params, in, hidden);
}

void Memory::init(float* params, Rng& rng) const {
  if (kind_ == MemoryKind::kLstm) lstm_.init(params, rng);
  if (kind_ == MemoryKind::kGru) gru_.init(params, rng);
}

const Eigen::MatrixXf& Memory::forward(const float* params, const MatRef& x, int batch,
                                       const MatRef& state, const uint8_t* reset,
                                       Workspace& ws) const {
  if (kind_ == MemoryKind::kGru) return gru_.forward(params, x, batch, state, reset, ws.gru);
  return lstm_.forward(params, x, batch, state, reset, ws.lstm);
}

void Memory::final_state(const Workspace& ws, Eigen::Ref<Eigen::MatrixXf> state) const {
  if (kind_ == MemoryKind::kGru)
    gru_.final_state(ws.gru, state);
  else
    lstm_.final_state(ws.lstm, state);
}

void Memory::backward(const float* params, Workspace& ws, const MatRef& dout, float* grad) const {
  if (kind_ == MemoryKind::kGru)
    gru_.backward(params, ws.gru, dout, grad, nullptr, nullptr);
  else
    lstm_.backward(params, ws.lstm, dout, grad, nullptr, nullptr);
}

}  // namespace ogmp::rl
