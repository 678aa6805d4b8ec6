#include "interop/onnx_graph.hpp"

#include <onnx/onnx_pb.h>

#include <limits>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "common/file_checks.hpp"
#include "common/files.hpp"
#include "interop/onnx_node.hpp"

namespace ogmp::interop {
namespace {

ValueInfo value_info(const onnx::ValueInfoProto& v, const std::string& origin, const char* kind) {
  ValueInfo info;
  info.name = v.name();
  if (!v.type().has_tensor_type())
    throw Error(origin + ": graph " + kind + " '" + v.name() + "' is not a tensor");
  const auto& tt = v.type().tensor_type();
  if (tt.elem_type() != onnx::TensorProto::FLOAT) {
    throw Error(origin + ": graph " + kind + " '" + v.name() + "' has element type " +
                std::to_string(tt.elem_type()) + "; only float is supported");
  }
  for (const auto& d : tt.shape().dim())
    info.shape.push_back(d.has_dim_value() ? d.dim_value() : -1);
  return info;
}

}  // namespace

Tensor Tensor::zeros(std::vector<int64_t> shape) {
  Tensor t;
  t.shape = std::move(shape);
  t.values = Eigen::VectorXf::Zero(static_cast<Eigen::Index>(t.size()));
  return t;
}

int64_t Tensor::size() const {
  int64_t n = 1;
  for (int64_t d : shape) n *= d;
  return n;
}

std::string shape_string(const std::vector<int64_t>& shape) {
  std::ostringstream s;
  s << '[';
  for (size_t i = 0; i < shape.size(); ++i) {
    s << (i ? ", " : "");
    if (shape[i] < 0)
      s << '?';
    else
      s << shape[i];
  }
  s << ']';
  return s.str();
}

OnnxGraph::OnnxGraph(OnnxGraph&&) noexcept = default;
OnnxGraph& OnnxGraph::operator=(OnnxGraph&&) noexcept = default;
OnnxGraph::~OnnxGraph() = default;

OnnxGraph OnnxGraph::load(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file))
    throw Error("ONNX model '" + file.string() + "' does not exist");
  // A directory or FIFO says what it is; a file beyond protobuf's 2 GiB is refused from its
  // size, before it is read.
  require_regular_file(file, "ONNX model", static_cast<uint64_t>(std::numeric_limits<int>::max()));
  return parse(read_file(file), file.string());
}

OnnxGraph OnnxGraph::parse(std::string_view bytes, const std::string& origin) {
  onnx::ModelProto model;
  if (bytes.size() > static_cast<size_t>(std::numeric_limits<int>::max()) ||
      !model.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
    throw Error(origin + ": not a readable ONNX model (" + std::to_string(bytes.size()) +
                " bytes that do not parse as a ModelProto: truncated or not ONNX)");
  }
  if (!model.has_graph() || model.graph().node_size() == 0)
    throw Error(origin + ": the model has no graph nodes (truncated or empty)");
  OnnxGraph g;
  g.origin_ = origin;
  for (const auto& op : model.opset_import()) {
    if (op.domain().empty() || op.domain() == "ai.onnx") g.opset_ = op.version();
  }
  if (g.opset_ == 0)
    throw Error(origin + ": the model imports no version of the default operator set");
  for (const auto& m : model.metadata_props()) g.metadata_[m.key()] = m.value();
  const onnx::GraphProto& graph = model.graph();
  for (const auto& t : graph.initializer()) {
    if (t.name().empty()) throw Error(origin + ": an initializer has no name");
    g.initializers_[t.name()] = read_float_tensor(t, origin);
  }
  // Graph inputs that are also initializers (older exporters list weights as inputs) are constants.
  for (const auto& v : graph.input()) {
    if (!g.initializers_.count(v.name())) g.inputs_.push_back(value_info(v, origin, "input"));
  }
  for (const auto& v : graph.output()) g.outputs_.push_back(value_info(v, origin, "output"));
  if (g.outputs_.empty()) throw Error(origin + ": the graph has no outputs");

  NodeContext ctx;
  ctx.origin = origin;
  ctx.opset = g.opset_;
  ctx.eigen_exp_elu = g.metadata("ogmp.elu_exp") == "eigen_simd";
  ctx.initializers = &g.initializers_;
  ctx.metadata = &g.metadata_;
  // Every node's inputs must exist before it (ONNX requires topological order).
  std::set<std::string> known;
  for (const auto& v : g.inputs_) known.insert(v.name);
  for (const auto& [name, t] : g.initializers_) known.insert(name);
  for (int i = 0; i < graph.node_size(); ++i) {
    std::unique_ptr<Node> node = make_node(graph.node(i), i, ctx);
    for (const std::string& in : node->inputs) {
      if (!in.empty() && !known.count(in)) {
        throw Error(node->where() + ": input '" + in +
                    "' is produced by no graph input, initializer or earlier node");
      }
    }
    for (const std::string& out : node->outputs) {
      if (!out.empty()) known.insert(out);
    }
    g.nodes_.push_back(std::move(node));
  }
  for (const auto& v : g.outputs_) {
    if (!known.count(v.name))
      throw Error(origin + ": graph output '" + v.name + "' is produced by no node");
  }
  return g;
}

const ValueInfo* OnnxGraph::input(const std::string& name) const {
  for (const auto& v : inputs_) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

const ValueInfo* OnnxGraph::output(const std::string& name) const {
  for (const auto& v : outputs_) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

std::string OnnxGraph::metadata(const std::string& key) const {
  const auto it = metadata_.find(key);
  return it == metadata_.end() ? "" : it->second;
}

std::vector<std::string> OnnxGraph::op_types() const {
  std::vector<std::string> ops;
  for (const auto& n : nodes_) ops.push_back(n->op);
  return ops;
}

std::map<std::string, Tensor> OnnxGraph::run(const std::map<std::string, Tensor>& feeds,
                                             int batch) const {
  if (batch < 1) throw Error(origin_ + ": batch must be positive");
  TensorTable values;
  for (const ValueInfo& v : inputs_) {
    const auto it = feeds.find(v.name);
    if (it == feeds.end()) throw Error(origin_ + ": input '" + v.name + "' was not given");
    std::vector<int64_t> want = v.shape;
    const size_t batch_dim = want.size() == 3 ? 1 : 0;
    if (batch != 1 && want.size() >= 2 && want.size() <= 3 && want[batch_dim] == 1)
      want[batch_dim] = batch;
    const std::vector<int64_t>& got = it->second.shape;
    bool fits = got.size() == want.size() && it->second.values.size() == it->second.size();
    for (size_t d = 0; fits && d < want.size(); ++d) fits = want[d] < 0 || want[d] == got[d];
    if (!fits) {
      throw Error(origin_ + ": input '" + v.name + "' was given with shape " + shape_string(got) +
                  ", but the model expects " + shape_string(want));
    }
    values[v.name] = it->second;
  }
  for (const auto& [name, t] : feeds) {
    if (input(name) == nullptr) throw Error(origin_ + ": the model has no input '" + name + "'");
  }
  for (const auto& node : nodes_) node->run(values, initializers_);
  std::map<std::string, Tensor> out;
  for (const ValueInfo& v : outputs_) {
    auto it = values.find(v.name);
    if (it == values.end()) {
      const auto c = initializers_.find(v.name);
      if (c == initializers_.end())
        throw Error(origin_ + ": graph output '" + v.name + "' was not computed");
      out[v.name] = c->second;
    } else {
      out[v.name] = std::move(it->second);
    }
  }
  return out;
}

}  // namespace ogmp::interop
