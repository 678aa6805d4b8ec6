#pragma once
// The LSTM's elementwise work of one step (rl/lstm.hpp), each in one pass over the step's
// columns: forward, the gate nonlinearities, the cell update and h_t, writing also the state
// that enters the next step; backward, the gate gradients of backpropagation through time.
//
// Bitwise the arithmetic of the separate Eigen passes they replace: every element gets the same
// Eigen functors (logistic, tanh, products) in the same order (rl/packet_lanes.hpp). Eigen's
// vectorised logistic and tanh are not its scalar ones, and which elements of a block Eigen
// computes with packets depends on their addresses, so the kernels run only where those passes
// computed every element with packets (H a multiple of the packet width, packet-aligned
// storage, as every Eigen matrix is); any other H (e.g. 20) runs the separate passes themselves.
#include <Eigen/Core>
#include <cstdint>

namespace ogmp::rl::detail {

// Whether the one-pass kernels run for hidden size h with this storage (see above).
bool lstm_cell_fused(int h, const float* gates, const float* tanh_c);

// Forward step: g (4H x B, stride 4H) holds the gate pre-activations [i; f; g; o] and gets the
// activated gates; cp (H x B) is c_{t-1} after resets. Writes c_t into c (H x B; may be null
// where only the next step needs it), tanh(c_t) into tc and h_t into out. Where next_h is set
// (not the last step), writes the state entering step t + 1 into next_h / next_c (H x B),
// zero in the columns where next_reset != 0, and next_h rounded to bf16 into next_h16 if set.
// Every H x B matrix is dense (stride H).
void lstm_cell_forward(int h, int batch, float* g, const float* cp, float* c, float* tc, float* out,
                       float* next_h, float* next_c, const uint8_t* next_reset, uint16_t* next_h16);

// Backward step: dh (H x B) is d loss / d h_t from step t + 1 (after its resets), dout (H x B,
// column stride dout_stride) the loss's own; dc (H x B) is d loss / d c_t from step t + 1 and
// becomes d loss / d c_{t-1} (zero where reset != 0). g, tc, cp as stored by the forward step;
// writes d loss / d gate pre-activations into dg (4H x B, stride 4H) and, if dg16 is set, its
// bf16 copy (dense).
void lstm_cell_backward(int h, int batch, const float* g, const float* tc, const float* cp,
                        const float* dh, const float* dout, Eigen::Index dout_stride, float* dc,
                        const uint8_t* reset, float* dg, uint16_t* dg16);

}  // namespace ogmp::rl::detail
