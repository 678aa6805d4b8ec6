#pragma once
// The prepared operators of an OnnxGraph (internal to interop/): each node checks its
// attributes and constant inputs once on load and then runs on the graph's value table.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "interop/onnx_graph.hpp"

namespace onnx {
class NodeProto;
class TensorProto;
}  // namespace onnx

namespace ogmp::interop {

using TensorTable = std::map<std::string, Tensor>;

struct NodeContext {
  std::string origin;  // the file, for messages
  int64_t opset = 0;
  bool eigen_exp_elu =
      false;  // Elu through Eigen's SIMD exp (rl's recurrent networks), else std::exp
  const TensorTable* initializers = nullptr;
  const std::map<std::string, std::string>* metadata = nullptr;  // the model's metadata_props
};

struct OnnxGraph::Node {
  std::string op, name, origin;
  std::vector<std::string> inputs, outputs;  // "" = an omitted optional one

  virtual ~Node() = default;
  // Reads its inputs from `values` (or the initializers) and writes its outputs into `values`.
  virtual void run(TensorTable& values, const TensorTable& initializers) const = 0;

  // "FILE: node 'NAME' (OP)", the prefix of every message about this node.
  std::string where() const;
  const Tensor& input(size_t k, const TensorTable& values, const TensorTable& initializers) const;
  bool has_input(size_t k) const { return k < inputs.size() && !inputs[k].empty(); }
};

// The operators this reader implements, in the order docs/interop.md lists them.
const std::vector<std::string>& supported_ops();

// Builds a node; throws ogmp::Error naming the node for an unsupported operator or attribute.
std::unique_ptr<OnnxGraph::Node> make_node(const onnx::NodeProto& proto, int index,
                                           const NodeContext& ctx);

// The most elements one initializer may declare (2^28 floats, 1 GiB; a policy's largest
// weight matrix holds about 10^5). Shapes are checked against it before any allocation.
constexpr int64_t kMaxTensorElements = int64_t{1} << 28;

// Reads a float initializer (an int64 one, e.g. axes, as floats); throws naming the tensor for
// a shape too large or not matching its data, or a non-finite weight.
Tensor read_float_tensor(const onnx::TensorProto& t, const std::string& origin);

}  // namespace ogmp::interop
