#pragma once
// The recurrent memory in front of an actor or critic MLP: an LSTM or a GRU layer, chosen by
// a small enum (a switch reads better than a virtual interface for two cases). The state of
// one sequence is one column of state_rows() floats (LSTM: [h; c], GRU: h), which is how the
// rollout buffer, the runner and checkpoints store it.
#include <string>

#include "rl/gru.hpp"
#include "rl/lstm.hpp"

namespace ogmp::rl {

enum class MemoryKind { kNone, kLstm, kGru };

MemoryKind memory_kind_from_name(const std::string& name);  // "none" | "lstm" | "gru"
std::string memory_kind_name(MemoryKind kind);

class Memory {
 public:
  struct Workspace {
    Lstm::Workspace lstm;
    Gru::Workspace gru;
  };

  Memory() = default;
  Memory(ParameterSet& params, MemoryKind kind, int in, int hidden);

  void init(float* params, Rng& rng) const;
  // x (in x T*B) from `state` (state_rows x B, or no columns = zero); returns h_t (H x T*B).
  const Eigen::MatrixXf& forward(const float* params, const MatRef& x, int batch,
                                 const MatRef& state, const uint8_t* reset, Workspace& ws) const;
  void final_state(const Workspace& ws, Eigen::Ref<Eigen::MatrixXf> state) const;
  // Parameter gradients only: stored states are inputs, and rollout observations need none.
  void backward(const float* params, Workspace& ws, const MatRef& dout, float* grad) const;

  void set_products(const LearnerProducts& p) {
    lstm_.set_products(p);
    gru_.set_products(p);
  }

  MemoryKind kind() const { return kind_; }
  bool active() const { return kind_ != MemoryKind::kNone; }
  int hidden() const { return hidden_; }
  int state_rows() const {
    return kind_ == MemoryKind::kLstm ? 2 * hidden_ : kind_ == MemoryKind::kGru ? hidden_ : 0;
  }

 private:
  MemoryKind kind_ = MemoryKind::kNone;
  int hidden_ = 0;
  Lstm lstm_;
  Gru gru_;
};

}  // namespace ogmp::rl
