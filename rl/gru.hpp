#pragma once
// One GRU layer (Cho et al. 2014) in PyTorch's convention (torch.nn.GRU):
//   r = sigmoid(W_ir x + b_ir + W_hr h + b_hr),  z = sigmoid(W_iz x + b_iz + W_hz h + b_hz)
//   n = tanh(W_in x + b_in + r * (W_hn h + b_hn)),  h' = (1 - z) * n + z * h
// Same batch layout, reset and padding rules as Lstm (rl/lstm.hpp); the state is h (H x B).
#include <cstdint>
#include <vector>

#include "rl/linear.hpp"
#include "rl/recurrent_weights.hpp"

namespace ogmp::rl {

class Gru {
 public:
  struct Workspace {
    int steps = 0, batch = 0;
    std::vector<uint8_t> reset;  // T*B, copied from forward for backward
    Eigen::MatrixXf x;           // the input (in x TB), for the weight gradient
    Eigen::MatrixXf gates;       // activated r, z, n (3H x TB)
    Eigen::MatrixXf hn;          // W_hn h + b_hn of each step (H x TB)
    Eigen::MatrixXf h_prev;      // recurrent input of each step, after resets (H x TB)
    Eigen::MatrixXf out;         // h_t (H x TB)
    Eigen::MatrixXf gh;          // W_hh h + b_hh of one step (3H x B)
    Eigen::MatrixXf dgx, dgh;    // d loss / d (W_ih x + b_ih), d (W_hh h + b_hh) (3H x TB)
    Eigen::MatrixXf dh, carry;   // gradient at h_t, and its direct path to h_{t-1} (H x B)
    Eigen::VectorXf db;          // bias gradient (3H)
  };

  Gru() = default;
  Gru(ParameterSet& params, int in, int hidden);

  // PyTorch's default: every weight and bias ~ U(-1/sqrt(H), 1/sqrt(H)).
  void init(float* params, Rng& rng) const;
  // Runs T = x.cols() / batch steps from `state` (H x B; no columns = zero state); returns h_t.
  const Eigen::MatrixXf& forward(const float* params, const MatRef& x, int batch,
                                 const MatRef& state, const uint8_t* reset, Workspace& ws) const;
  void final_state(const Workspace& ws, Eigen::Ref<Eigen::MatrixXf> state) const;
  void backward(const float* params, Workspace& ws, const MatRef& dout, float* grad,
                Eigen::MatrixXf* dx, Eigen::MatrixXf* dstate) const;

  // Eigen (the default) or oneDNN at fp32 / bf16 (rl/learner_products.hpp).
  void set_products(const LearnerProducts& p) { products_ = p; }

  int in() const { return in_; }
  int hidden() const { return hidden_; }
  int state_rows() const { return hidden_; }

 private:
  int in_ = 0, hidden_ = 0;
  RecurrentWeights weights_;
  LearnerProducts products_;
};

}  // namespace ogmp::rl
