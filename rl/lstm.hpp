#pragma once
// One LSTM layer (Hochreiter & Schmidhuber 1997) in PyTorch's convention, so a peer written
// with torch.nn.LSTM computes the same function:
//   [i; f; g; o] = W_ih x_t + b_ih + W_hh h_{t-1} + b_hh       (gate order i, f, g, o)
//   c_t = sigmoid(f) * c_{t-1} + sigmoid(i) * tanh(g),   h_t = sigmoid(o) * tanh(c_t)
//
// Batches are sequences: x is (in x T*B), step t of sequence b in column t*B + b. The input
// projection of all T*B columns is one GEMM; the recurrent step is one GEMM per step over B,
// with W_hh packed for it once per call (StepProduct, rl/learner_products.hpp). The elementwise
// work of a step is one pass over its columns where Eigen's arithmetic allows (rl/lstm_cell.hpp).
// The state is stacked as one (2H x B) matrix [h; c]. reset[t*B + b] != 0 zeroes sequence b's
// state before step t (an episode ended there), so gradients do not cross a reset either.
// Padded tails need nothing special: a step never influences earlier ones, and the loss gives
// padded outputs a zero gradient.
#include <cstdint>
#include <vector>

#include "rl/linear.hpp"
#include "rl/recurrent_weights.hpp"

namespace ogmp::rl {

class Lstm {
 public:
  struct Workspace {
    int steps = 0, batch = 0;
    std::vector<uint8_t> reset;  // T*B, copied from forward for backward
    Eigen::MatrixXf x;           // the input (in x TB), for the weight gradient
    Eigen::MatrixXf gates;       // activated gates i, f, g, o (4H x TB)
    Eigen::MatrixXf h_prev;      // recurrent input of each step, after resets (H x TB)
    Eigen::MatrixXf c_prev;      // cell state entering each step, after resets (H x TB)
    Eigen::MatrixXf cell;        // c_t (H x TB); the one-pass steps store only the last one's
                                 // (all final_state reads), handing c_t to c_prev directly
    Eigen::MatrixXf tanh_c;      // tanh(c_t) (H x TB)
    Eigen::MatrixXf out;         // h_t (H x TB)
    Eigen::MatrixXf dgates;      // d loss / d gate pre-activations (4H x TB)
    Eigen::MatrixXf dh, dc;      // running gradient w.r.t. h_t and c_t (H x B)
    Eigen::VectorXf db;          // bias gradient (4H)
    StepProduct w_hh, w_hh_t;    // W_hh and its transpose, prepared once per sequence
    // bf16 products only: copies of x, h_prev and dgates, each rounded once (step by step for
    // h_prev and dgates) and read by the step products and the weight gradients.
    Bf16Copy x16, h_prev16, dgates16;
  };

  Lstm() = default;
  Lstm(ParameterSet& params, int in, int hidden);

  // PyTorch's default: every weight and bias ~ U(-1/sqrt(H), 1/sqrt(H)).
  void init(float* params, Rng& rng) const;
  // Runs T = x.cols() / batch steps from `state` (2H x B; no columns = zero state).
  // Returns h_t for every step (H x TB), stored in the workspace.
  const Eigen::MatrixXf& forward(const float* params, const MatRef& x, int batch,
                                 const MatRef& state, const uint8_t* reset, Workspace& ws) const;
  // The state after the last step, [h_T; c_T] (2H x B).
  void final_state(const Workspace& ws, Eigen::Ref<Eigen::MatrixXf> state) const;
  // Backpropagation through time from d loss / d h_t (H x TB): accumulates parameter gradients
  // into grad; writes d loss / d x (in x TB) and d loss / d state (2H x B) where asked.
  void backward(const float* params, Workspace& ws, const MatRef& dout, float* grad,
                Eigen::MatrixXf* dx, Eigen::MatrixXf* dstate) const;

  // Eigen (the default) or oneDNN at fp32 / bf16 (rl/learner_products.hpp).
  void set_products(const LearnerProducts& p) { products_ = p; }

  int in() const { return in_; }
  int hidden() const { return hidden_; }
  int state_rows() const { return 2 * hidden_; }

 private:
  int in_ = 0, hidden_ = 0;
  RecurrentWeights weights_;
  LearnerProducts products_;
};

}  // namespace ogmp::rl
