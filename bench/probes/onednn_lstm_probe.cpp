// ogmp_probe_onednn_lstm [envs] [rounds]: oneDNN's own LSTM primitives (lstm_forward in
// forward_training, lstm_backward) against ogmp's Lstm (rl/lstm.hpp) on its products (Eigen,
// oneDNN f32, oneDNN bf16), on the PPO update's chunk shape: 32 steps x `envs` (64) sequences,
// 41 inputs, 128 units; one thread; the variants alternate within each round, best round kept.
// What each side does per call:
//   ours     forward over all steps, then backward: parameter gradients, no input gradient
//            (the LSTM's input is the observation);
//   oneDNN   weights reordered from ogmp's layout (W_ih and W_hh are ldigo as stored: they change
//            at every Adam step), input converted to the primitive's type, forward_training,
//            backward (also computes the input gradient, which cannot be switched off), gradients
//            reordered back to ldigo.
// The primitive has no per-sequence state reset inside a sequence (an episode ending within the
// rollout), which ogmp's Lstm does; the probe times sequences without resets.
// bf16 lstm_backward: where oneDNN refuses it, the probe says so and times the forward only.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <oneapi/dnnl/dnnl.hpp>
#include <optional>
#include <string>

#include "common/rng.hpp"
#include "rl/lstm.hpp"

namespace {

using dnnl::memory;
using tag = memory::format_tag;
using dt = memory::data_type;

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

constexpr long kSteps = 32, kIn = 41, kHidden = 128;

struct Times {
  double forward = 1e9, backward = 1e9;
  void keep(double f, double b) {
    forward = std::min(forward, f);
    backward = std::min(backward, b);
  }
};

// oneDNN's LSTM on one (T, N) shape and data type.
class OnednnLstm {
 public:
  OnednnLstm(const dnnl::engine& eng, long n, dt d) : eng_(eng), s_(eng), bf16_(d == dt::bf16) {
    const memory::desc src({kSteps, n, kIn}, d, tag::tnc), iter({1, 1, n, kHidden}, d, tag::ldnc),
        iter_c({1, 1, n, kHidden}, dt::f32, tag::ldnc), wl({1, 1, kIn, 4, kHidden}, d, tag::any),
        wi({1, 1, kHidden, 4, kHidden}, d, tag::any), bias({1, 1, 4, kHidden}, dt::f32, tag::ldgo),
        dst({kSteps, n, kHidden}, d, tag::tnc);
    const auto dir = dnnl::rnn_direction::unidirectional_left2right;
    fpd_ = dnnl::lstm_forward::primitive_desc(
        dnnl::lstm_forward::desc(dnnl::prop_kind::forward_training, dir, src, iter, iter_c, wl, wi,
                                 bias, dst, iter, iter_c),
        eng);
    try {
      const memory::desc dwl({1, 1, kIn, 4, kHidden}, dt::f32, tag::any),
          dwi({1, 1, kHidden, 4, kHidden}, dt::f32, tag::any);
      bpd_ = dnnl::lstm_backward::primitive_desc(
          dnnl::lstm_backward::desc(dnnl::prop_kind::backward, dir, src, iter, iter_c, wl, wi, bias,
                                    dst, iter, iter_c, src, iter, iter_c, dwl, dwi, bias, dst, iter,
                                    iter_c),
          eng, fpd_);
    } catch (const dnnl::error& e) {
      backward_refused_ = e.what();
    }
    const auto make = [&](const memory::desc& md) {
      memory m(md, eng_);
      std::memset(m.get_data_handle(), 0, md.get_size());
      return m;
    };
    user_wl_ = make({{1, 1, kIn, 4, kHidden}, dt::f32, tag::ldigo});
    user_wi_ = make({{1, 1, kHidden, 4, kHidden}, dt::f32, tag::ldigo});
    user_x_ = make({{kSteps, n, kIn}, dt::f32, tag::tnc});
    user_dy_ = make({{kSteps, n, kHidden}, dt::f32, tag::tnc});
    fill(user_wl_, 0.08f);
    fill(user_wi_, 0.08f);
    fill(user_x_, 1.0f);
    fill(user_dy_, 0.01f);
    for (memory* m : {&wl_, &wi_})
      *m = make(m == &wl_ ? fpd_.weights_layer_desc() : fpd_.weights_iter_desc());
    x_ = make(fpd_.src_layer_desc());
    si_ = make(fpd_.src_iter_desc());
    sic_ = make(fpd_.src_iter_c_desc());
    bias_ = make(fpd_.bias_desc());
    y_ = make(fpd_.dst_layer_desc());
    di_ = make(fpd_.dst_iter_desc());
    dic_ = make(fpd_.dst_iter_c_desc());
    ws_ = make(fpd_.workspace_desc());
    if (bpd_) {
      bwl_ = make(bpd_->weights_layer_desc());
      bwi_ = make(bpd_->weights_iter_desc());
      dx_ = make(bpd_->diff_src_layer_desc());
      dsi_ = make(bpd_->diff_src_iter_desc());
      dsic_ = make(bpd_->diff_src_iter_c_desc());
      dwl_ = make(bpd_->diff_weights_layer_desc());
      dwi_ = make(bpd_->diff_weights_iter_desc());
      db_ = make(bpd_->diff_bias_desc());
      dy_ = make(bpd_->diff_dst_layer_desc());
      ddi_ = make(bpd_->diff_dst_iter_desc());
      ddic_ = make(bpd_->diff_dst_iter_c_desc());
      user_dwl_ = make(user_wl_.get_desc());
      user_dwi_ = make(user_wi_.get_desc());
    }
  }
  std::string impl() const {
    return std::string(fpd_.impl_info_str()) + " / " +
           (bpd_ ? std::string(bpd_->impl_info_str()) : "backward refused: " + backward_refused_);
  }
  bool has_backward() const { return bpd_.has_value(); }

  void run(Times& t) {
    const double t0 = now();
    dnnl::reorder(user_wl_, wl_).execute(s_, user_wl_, wl_);
    dnnl::reorder(user_wi_, wi_).execute(s_, user_wi_, wi_);
    dnnl::reorder(user_x_, x_).execute(s_, user_x_, x_);
    dnnl::lstm_forward(fpd_).execute(s_, {{DNNL_ARG_SRC_LAYER, x_},
                                          {DNNL_ARG_SRC_ITER, si_},
                                          {DNNL_ARG_SRC_ITER_C, sic_},
                                          {DNNL_ARG_WEIGHTS_LAYER, wl_},
                                          {DNNL_ARG_WEIGHTS_ITER, wi_},
                                          {DNNL_ARG_BIAS, bias_},
                                          {DNNL_ARG_DST_LAYER, y_},
                                          {DNNL_ARG_DST_ITER, di_},
                                          {DNNL_ARG_DST_ITER_C, dic_},
                                          {DNNL_ARG_WORKSPACE, ws_}});
    s_.wait();
    const double t1 = now();
    if (bpd_) {
      dnnl::reorder(user_wl_, bwl_).execute(s_, user_wl_, bwl_);
      dnnl::reorder(user_wi_, bwi_).execute(s_, user_wi_, bwi_);
      dnnl::reorder(user_dy_, dy_).execute(s_, user_dy_, dy_);
      for (memory* m : {&dwl_, &dwi_, &db_})
        std::memset(m->get_data_handle(), 0, m->get_desc().get_size());
      dnnl::lstm_backward(*bpd_).execute(s_, {{DNNL_ARG_SRC_LAYER, x_},
                                              {DNNL_ARG_SRC_ITER, si_},
                                              {DNNL_ARG_SRC_ITER_C, sic_},
                                              {DNNL_ARG_WEIGHTS_LAYER, bwl_},
                                              {DNNL_ARG_WEIGHTS_ITER, bwi_},
                                              {DNNL_ARG_BIAS, bias_},
                                              {DNNL_ARG_DST_LAYER, y_},
                                              {DNNL_ARG_DST_ITER, di_},
                                              {DNNL_ARG_DST_ITER_C, dic_},
                                              {DNNL_ARG_WORKSPACE, ws_},
                                              {DNNL_ARG_DIFF_SRC_LAYER, dx_},
                                              {DNNL_ARG_DIFF_SRC_ITER, dsi_},
                                              {DNNL_ARG_DIFF_SRC_ITER_C, dsic_},
                                              {DNNL_ARG_DIFF_WEIGHTS_LAYER, dwl_},
                                              {DNNL_ARG_DIFF_WEIGHTS_ITER, dwi_},
                                              {DNNL_ARG_DIFF_BIAS, db_},
                                              {DNNL_ARG_DIFF_DST_LAYER, dy_},
                                              {DNNL_ARG_DIFF_DST_ITER, ddi_},
                                              {DNNL_ARG_DIFF_DST_ITER_C, ddic_}});
      dnnl::reorder(dwl_, user_dwl_).execute(s_, dwl_, user_dwl_);
      dnnl::reorder(dwi_, user_dwi_).execute(s_, dwi_, user_dwi_);
      s_.wait();
    }
    t.keep(t1 - t0, now() - t1);
  }

 private:
  static void fill(memory& m, float scale) {
    auto* p = static_cast<float*>(m.get_data_handle());
    const size_t n = m.get_desc().get_size() / sizeof(float);
    for (size_t i = 0; i < n; ++i)
      p[i] = scale * (static_cast<float>((i * 2654435761u) % 1000) / 500.0f - 1.0f);
  }

  dnnl::engine eng_;
  dnnl::stream s_;
  bool bf16_;
  dnnl::lstm_forward::primitive_desc fpd_;
  std::optional<dnnl::lstm_backward::primitive_desc> bpd_;
  std::string backward_refused_;
  memory user_wl_, user_wi_, user_x_, user_dy_, user_dwl_, user_dwi_;
  memory wl_, wi_, x_, si_, sic_, bias_, y_, di_, dic_, ws_;
  memory bwl_, bwi_, dx_, dsi_, dsic_, dwl_, dwi_, db_, dy_, ddi_, ddic_;
};

// ogmp's Lstm on the same shape.
class OursLstm {
 public:
  OursLstm(long n, const ogmp::rl::LearnerProducts& p) : n_(static_cast<int>(n)) {
    lstm_ = ogmp::rl::Lstm(params_, kIn, kHidden);
    ogmp::Rng rng(1, 0);
    lstm_.init(params_.data(), rng);
    lstm_.set_products(p);
    x_ = Eigen::MatrixXf::Random(kIn, kSteps * n);
    dy_ = 0.01f * Eigen::MatrixXf::Random(kHidden, kSteps * n);
    grad_ = Eigen::VectorXf::Zero(params_.size());
  }
  void run(Times& t) {
    const Eigen::MatrixXf no_state(0, 0);
    const double t0 = now();
    lstm_.forward(params_.data(), x_, n_, no_state, nullptr, ws_);
    const double t1 = now();
    lstm_.backward(params_.data(), ws_, dy_, grad_.data(), nullptr, nullptr);
    t.keep(t1 - t0, now() - t1);
  }

 private:
  int n_;
  ogmp::rl::ParameterSet params_;
  ogmp::rl::Lstm lstm_;
  Eigen::MatrixXf x_, dy_;
  Eigen::VectorXf grad_;
  ogmp::rl::Lstm::Workspace ws_;
};

}  // namespace

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 64;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 20;
  if (n < 1 || rounds < 1) {
    std::fprintf(stderr, "usage: ogmp_probe_onednn_lstm [envs >= 1] [rounds >= 1]\n");
    return 2;
  }
  omp_set_num_threads(1);
  using ogmp::rl::GemmBackend;
  using ogmp::rl::Precision;
  dnnl::engine eng(dnnl::engine::kind::cpu, 0);
  OnednnLstm prim_f32(eng, n, dt::f32), prim_bf16(eng, n, dt::bf16);
  OursLstm ours_eigen(n, {}), ours_f32(n, {GemmBackend::kOnednn, Precision::kFp32}),
      ours_bf16(n, {GemmBackend::kOnednn, Precision::kBf16});
  Times t_pf, t_pb, t_oe, t_of, t_ob;
  for (int r = 0; r < rounds; ++r) {
    ours_eigen.run(t_oe);
    ours_f32.run(t_of);
    prim_f32.run(t_pf);
    ours_bf16.run(t_ob);
    prim_bf16.run(t_pb);
  }
  std::printf("LSTM-%ld, %ld inputs, %ld steps x %ld sequences, 1 thread, best of %d rounds\n",
              kHidden, kIn, kSteps, n, rounds);
  std::printf("oneDNN primitive f32:  %s\noneDNN primitive bf16: %s\n", prim_f32.impl().c_str(),
              prim_bf16.impl().c_str());
  const auto row = [](const char* name, const Times& t, bool backward) {
    if (backward)
      std::printf("  %-28s forward %8.3f ms  backward %8.3f ms  total %8.3f ms\n", name,
                  t.forward * 1e3, t.backward * 1e3, (t.forward + t.backward) * 1e3);
    else
      std::printf("  %-28s forward %8.3f ms  backward  (refused)\n", name, t.forward * 1e3);
  };
  row("ours, Eigen", t_oe, true);
  row("ours, oneDNN matmul f32", t_of, true);
  row("oneDNN lstm primitive f32", t_pf, prim_f32.has_backward());
  row("ours, oneDNN matmul bf16", t_ob, true);
  row("oneDNN lstm primitive bf16", t_pb, prim_bf16.has_backward());
  return 0;
}
