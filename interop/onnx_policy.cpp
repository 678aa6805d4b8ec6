#include "interop/onnx_policy.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "common/error.hpp"

namespace ogmp::interop {
namespace {

// The size in `dim` of a tensor that must have `shape` apart from it; throws naming the tensor.
int64_t expect(const OnnxGraph& g, const ValueInfo* v, const std::string& name,
               const std::vector<int64_t>& ones, const char* convention) {
  if (v == nullptr)
    throw Error(g.origin() + ": the model has no tensor '" + name + "' (expected " + convention +
                ")");
  bool ok = v->shape.size() == ones.size() + 1;
  for (size_t d = 0; ok && d < ones.size(); ++d) ok = v->shape[d] == ones[d];
  if (!ok || v->shape.back() < 1) {
    throw Error(g.origin() + ": tensor '" + name + "' has shape " + shape_string(v->shape) +
                ", expected " + convention);
  }
  return v->shape.back();
}

}  // namespace

OnnxPolicy::OnnxPolicy(const std::filesystem::path& file) : graph_(OnnxGraph::load(file)) {
  const OnnxGraph& g = graph_;
  obs_dim_ = static_cast<int>(expect(g, g.input("obs"), "obs", {1}, "[1, O]"));
  action_dim_ = static_cast<int>(expect(g, g.output("actions"), "actions", {1}, "[1, A]"));
  if (g.input("h_in") != nullptr) {
    hidden_ = static_cast<int>(expect(g, g.input("h_in"), "h_in", {1, 1}, "[1, 1, H]"));
    cell_ = g.input("c_in") != nullptr;
    const std::string h = "[1, 1, " + std::to_string(hidden_) + "]";
    std::vector<std::string> state{"h_in", "h_out"};
    if (cell_) state.insert(state.end(), {"c_in", "c_out"});
    for (const std::string& name : state) {
      const ValueInfo* v = name.ends_with("_in") ? g.input(name) : g.output(name);
      if (expect(g, v, name, {1, 1}, h.c_str()) != hidden_) {
        throw Error(g.origin() + ": tensor '" + name + "' has shape " + shape_string(v->shape) +
                    ", expected " + h);
      }
    }
  } else if (g.input("c_in") != nullptr) {
    throw Error(g.origin() + ": the model has 'c_in' but no 'h_in'");
  }
  const size_t inputs = 1 + (hidden_ > 0 ? 1 : 0) + (cell_ ? 1 : 0);
  if (g.inputs().size() != inputs) {
    std::string names;
    for (const auto& v : g.inputs()) names += " '" + v.name + "'";
    throw Error(g.origin() + ": the model's inputs are" + names +
                "; Isaac Lab's convention is obs [, h_in [, c_in]]");
  }
}

void OnnxPolicy::check_fits(int obs_dim, int action_dim, const std::string& what) const {
  if (obs_dim != obs_dim_) {
    throw Error(graph_.origin() + ": input 'obs' has " + std::to_string(obs_dim_) +
                " entries, but " + what + " observes " + std::to_string(obs_dim));
  }
  if (action_dim != action_dim_) {
    throw Error(graph_.origin() + ": output 'actions' has " + std::to_string(action_dim_) +
                " entries, but " + what + " takes " + std::to_string(action_dim));
  }
}

void OnnxPolicy::act(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) {
  const int n = static_cast<int>(obs.cols());
  if (obs.rows() != obs_dim_) {
    throw Error(graph_.origin() + ": given " + std::to_string(obs.rows()) +
                " observations per env for 'obs' [1, " + std::to_string(obs_dim_) + "]");
  }
  actions.resize(action_dim_, n);
  if (hidden_ > 0 && h_.cols() != n) {
    h_.setZero(hidden_, n);
    if (cell_) c_.setZero(hidden_, n);
  }
  // The chunks rl::Policy uses, so every product has the shape it has there.
  const int chunks = (n + rl::kPolicyChunk - 1) / rl::kPolicyChunk;
  tbb::parallel_for(
      tbb::blocked_range<int>(0, chunks, 1),
      [&](const tbb::blocked_range<int>& r) {
        for (int k = r.begin(); k < r.end(); ++k) {
          const int begin = k * rl::kPolicyChunk;
          const int count = std::min(rl::kPolicyChunk, n - begin);
          std::map<std::string, Tensor> feeds;
          Tensor& o = feeds["obs"];
          o.shape = {count, obs_dim_};
          o.values =
              Eigen::Map<const Eigen::VectorXf>(obs.col(begin).data(), int64_t{obs_dim_} * count);
          const auto state = [&](const char* name, const Eigen::MatrixXf& m) {
            Tensor& t = feeds[name];
            t.shape = {1, count, hidden_};
            t.values =
                Eigen::Map<const Eigen::VectorXf>(m.col(begin).data(), int64_t{hidden_} * count);
          };
          if (hidden_ > 0) state("h_in", h_);
          if (cell_) state("c_in", c_);
          std::map<std::string, Tensor> out = graph_.run(feeds, count);
          // The outputs the declared shapes promise, before they are copied out.
          const auto check = [&](const char* name, int64_t rows) {
            if (out.at(name).values.size() != rows * count) {
              throw Error(graph_.origin() + ": output '" + name + "' came out with shape " +
                          shape_string(out.at(name).shape) + " for " + std::to_string(count) +
                          " envs, not " + std::to_string(rows) + " values per env");
            }
          };
          check("actions", action_dim_);
          if (hidden_ > 0) check("h_out", hidden_);
          if (cell_) check("c_out", hidden_);
          actions.middleCols(begin, count) = Eigen::Map<const Eigen::MatrixXf>(
              out.at("actions").values.data(), action_dim_, count);
          if (hidden_ > 0)
            h_.middleCols(begin, count) =
                Eigen::Map<const Eigen::MatrixXf>(out.at("h_out").values.data(), hidden_, count);
          if (cell_)
            c_.middleCols(begin, count) =
                Eigen::Map<const Eigen::MatrixXf>(out.at("c_out").values.data(), hidden_, count);
        }
      },
      tbb::simple_partitioner());
}

void OnnxPolicy::reset(const rl::Mask& dones) {
  if (h_.cols() == 0) return;
  if (dones.size() != h_.cols()) {
    throw Error("policy reset: done mask has " + std::to_string(dones.size()) + " entries for " +
                std::to_string(h_.cols()) + " envs");
  }
  for (Eigen::Index e = 0; e < dones.size(); ++e) {
    if (!dones[e]) continue;
    h_.col(e).setZero();
    if (cell_) c_.col(e).setZero();
  }
}

}  // namespace ogmp::interop
