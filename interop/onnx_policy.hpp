#pragma once
// An ONNX policy in Isaac Lab's export convention (obs [1, O] -> actions [1, A], with h_in/h_out
// and c_in/c_out for LSTM memory, h_in/h_out alone for GRU) as an rl::InferencePolicy, so that
// `ogmp eval` and `ogmp play` run it over a VecEnv exactly as they run a checkpoint: each env
// keeps its own memory, zeroed when its episode ends.
#include <filesystem>
#include <string>

#include "interop/onnx_graph.hpp"
#include "rl/inference_policy.hpp"

namespace ogmp::interop {

class OnnxPolicy : public rl::InferencePolicy {
 public:
  // Loads the model and checks its inputs and outputs; throws naming the file and tensor.
  explicit OnnxPolicy(const std::filesystem::path& file);

  // Refuses a model whose obs or actions sizes differ from the env's; `what` names the env
  // ("task soccer-kick with robot berkeley_humanoid").
  void check_fits(int obs_dim, int action_dim, const std::string& what) const;

  void act(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override;
  void reset(const rl::Mask& dones) override;
  void reset_all() override {
    h_.resize(0, 0);
    c_.resize(0, 0);
  }

  int obs_dim() const { return obs_dim_; }
  int action_dim() const { return action_dim_; }
  int hidden() const { return hidden_; }  // 0 without memory
  bool has_cell() const { return cell_; }
  const Eigen::MatrixXf& h_state() const { return h_; }  // (H x N)
  const Eigen::MatrixXf& c_state() const { return c_; }  // (H x N), LSTM only
  const OnnxGraph& graph() const { return graph_; }

 private:
  OnnxGraph graph_;
  int obs_dim_ = 0, action_dim_ = 0, hidden_ = 0;
  bool cell_ = false;
  Eigen::MatrixXf h_, c_;
};

}  // namespace ogmp::interop
