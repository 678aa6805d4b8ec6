#pragma once
// A reader and evaluator for the small ONNX graphs that policy exports consist of (Isaac Lab's
// convention: normaliser, recurrent memory, MLP). Supported operators: Gemm, LSTM, GRU, Elu,
// Sub, Div, Squeeze, Unsqueeze (docs/interop.md lists their supported attributes). Anything
// else, or an attribute outside what is implemented, is refused on load naming the node.
//
// Float tensors only; weights (Gemm B and C, LSTM/GRU W, R, B) must be initializers. The
// arithmetic follows rl's layers operation by operation (same Eigen expressions on the same
// matrix shapes), so a graph exported from an rl policy reproduces it bit for bit.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace ogmp::interop {

// A dense float tensor, row-major as ONNX stores it: for shape [..., K] the values are one
// K-row column per leading index, i.e. a column-major (K x rest) matrix.
struct Tensor {
  std::vector<int64_t> shape;
  Eigen::VectorXf values;

  static Tensor zeros(std::vector<int64_t> shape);
  int64_t size() const;
};

std::string shape_string(const std::vector<int64_t>& shape);  // "[1, 41]"

struct ValueInfo {
  std::string name;
  std::vector<int64_t> shape;  // -1 for a symbolic or unknown dimension
};

class OnnxGraph {
 public:
  // Reads and checks a model; throws ogmp::Error naming the file and the node or tensor.
  static OnnxGraph load(const std::filesystem::path& file);
  static OnnxGraph parse(std::string_view bytes, const std::string& origin);

  OnnxGraph(OnnxGraph&&) noexcept;
  OnnxGraph& operator=(OnnxGraph&&) noexcept;
  ~OnnxGraph();

  const std::string& origin() const { return origin_; }
  const std::vector<ValueInfo>& inputs() const { return inputs_; }
  const std::vector<ValueInfo>& outputs() const { return outputs_; }
  const ValueInfo* input(const std::string& name) const;
  const ValueInfo* output(const std::string& name) const;
  int64_t opset() const { return opset_; }
  // A metadata_props entry, "" if absent.
  std::string metadata(const std::string& key) const;
  std::vector<std::string> op_types() const;  // of the nodes, in graph order

  // Runs the graph on `feeds` (every graph input by name) and returns the graph outputs.
  // `batch` widens the batch dimension of every input declared with 1 there (dimension 0 of a
  // rank-2 input such as obs [1, O], dimension 1 of a rank-3 recurrent state [1, 1, H]), so N
  // envs run in one call; every supported operator treats batch rows independently.
  // A feed of another shape is refused naming the input and both shapes.
  std::map<std::string, Tensor> run(const std::map<std::string, Tensor>& feeds,
                                    int batch = 1) const;

  struct Node;  // one prepared operator (onnx_ops.cpp)

 private:
  OnnxGraph() = default;

  std::string origin_;
  int64_t opset_ = 0;
  std::vector<ValueInfo> inputs_, outputs_;
  std::map<std::string, std::string> metadata_;
  std::map<std::string, Tensor> initializers_;
  std::vector<std::unique_ptr<Node>> nodes_;
};

}  // namespace ogmp::interop
