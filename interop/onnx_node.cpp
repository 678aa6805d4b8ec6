#include "interop/onnx_node.hpp"

#include <onnx/onnx_pb.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include "common/error.hpp"
#include "rl/mlp.hpp"

namespace ogmp::interop {
namespace {

using Matrix = Eigen::MatrixXf;
using ConstMap = Eigen::Map<const Eigen::MatrixXf>;
using RowMajorMap =
    Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

std::string node_label(const onnx::NodeProto& p, int index) {
  const std::string name =
      p.name().empty() ? std::string("#").append(std::to_string(index)) : p.name();
  return "node '" + name + "' (" + p.op_type() + ")";
}

// The attributes of one node, each checked against the operator's list of known ones.
class Attributes {
 public:
  Attributes(const onnx::NodeProto& p, const std::string& where, const std::set<std::string>& known)
      : where_(where) {
    for (const auto& a : p.attribute()) {
      if (!known.count(a.name()))
        throw Error(where + ": attribute '" + a.name() + "' is not supported");
      attrs_[a.name()] = &a;
    }
  }
  bool has(const std::string& n) const { return attrs_.count(n) > 0; }
  int64_t integer(const std::string& n, int64_t fallback) const {
    const auto* a = find(n, onnx::AttributeProto::INT);
    return a != nullptr ? a->i() : fallback;
  }
  float real(const std::string& n, float fallback) const {
    const auto* a = find(n, onnx::AttributeProto::FLOAT);
    if (a != nullptr && !std::isfinite(a->f()))
      throw Error(where_ + ": attribute '" + n + "' = " + std::to_string(a->f()) +
                  " is not finite");
    return a != nullptr ? a->f() : fallback;
  }
  std::string string(const std::string& n, const std::string& fallback) const {
    const auto* a = find(n, onnx::AttributeProto::STRING);
    return a != nullptr ? a->s() : fallback;
  }
  std::vector<int64_t> integers(const std::string& n) const {
    const auto* a = find(n, onnx::AttributeProto::INTS);
    return a != nullptr ? std::vector<int64_t>(a->ints().begin(), a->ints().end())
                        : std::vector<int64_t>{};
  }
  std::vector<std::string> strings(const std::string& n) const {
    const auto* a = find(n, onnx::AttributeProto::STRINGS);
    return a != nullptr ? std::vector<std::string>(a->strings().begin(), a->strings().end())
                        : std::vector<std::string>{};
  }

 private:
  const onnx::AttributeProto* find(const std::string& n,
                                   onnx::AttributeProto::AttributeType type) const {
    const auto it = attrs_.find(n);
    if (it == attrs_.end()) return nullptr;
    if (it->second->type() != type)
      throw Error(where_ + ": attribute '" + n + "' has the wrong type");
    return it->second;
  }
  std::string where_;
  std::map<std::string, const onnx::AttributeProto*> attrs_;
};

const Tensor& constant_input(const onnx::NodeProto& p, int k, const NodeContext& ctx,
                             const std::string& where, const std::string& role) {
  const std::string& name = p.input(k);
  const auto it = ctx.initializers->find(name);
  if (it == ctx.initializers->end()) {
    throw Error(where + ": " + role + " '" + name + "' must be an initializer (constant weights)");
  }
  return it->second;
}

void expect_shape(const Tensor& t, const std::vector<int64_t>& shape, const std::string& where,
                  const std::string& what) {
  if (t.shape != shape) {
    throw Error(where + ": " + what + " has shape " + shape_string(t.shape) + ", expected " +
                shape_string(shape));
  }
}

// numpy-style broadcasting of two shapes; throws naming the node if they do not broadcast.
std::vector<int64_t> broadcast_shape(const std::vector<int64_t>& a, const std::vector<int64_t>& b,
                                     const std::string& where) {
  const size_t rank = std::max(a.size(), b.size());
  std::vector<int64_t> out(rank);
  for (size_t i = 0; i < rank; ++i) {
    const int64_t da = i < rank - a.size() ? 1 : a[i - (rank - a.size())];
    const int64_t db = i < rank - b.size() ? 1 : b[i - (rank - b.size())];
    if (da != db && da != 1 && db != 1) {
      throw Error(where + ": shapes " + shape_string(a) + " and " + shape_string(b) +
                  " do not broadcast");
    }
    out[i] = da == 1 ? db : da;  // a 1 stretches to the other; an empty axis stays empty
  }
  return out;
}

// The flat index into `t` of each element of the broadcast output, in output order.
std::vector<int64_t> broadcast_index(const std::vector<int64_t>& t,
                                     const std::vector<int64_t>& out) {
  const size_t rank = out.size();
  std::vector<int64_t> stride(rank, 0);
  int64_t s = 1;
  for (size_t i = rank; i-- > 0;) {
    const size_t ti = i + t.size() - rank;  // may underflow: then i < rank - t.size()
    const bool present = i >= rank - t.size();
    const int64_t dim = present ? t[ti] : 1;
    stride[i] = dim == 1 ? 0 : s;
    s *= dim;
  }
  int64_t total = 1;
  for (int64_t d : out) total *= d;
  std::vector<int64_t> idx(static_cast<size_t>(total));
  std::vector<int64_t> counter(rank, 0);
  int64_t flat = 0;
  for (int64_t e = 0; e < total; ++e) {
    idx[static_cast<size_t>(e)] = flat;
    for (size_t i = rank; i-- > 0;) {
      ++counter[i];
      flat += stride[i];
      if (counter[i] < out[i]) break;
      flat -= stride[i] * counter[i];
      counter[i] = 0;
    }
  }
  return idx;
}

// Sub and Div: elementwise with broadcasting. A Div by a constant whose reciprocal the model
// names (metadata "ogmp.reciprocal.<divisor>" = an initializer of the same shape, as our
// exporter writes for rl's normaliser) multiplies by that reciprocal: rl's arithmetic.
class Binary : public OnnxGraph::Node {
 public:
  Binary(bool divide, const Tensor* reciprocal) : divide_(divide), reciprocal_(reciprocal) {}
  void run(TensorTable& values, const TensorTable& init) const override {
    const Tensor& a = input(0, values, init);
    const Tensor& b = reciprocal_ != nullptr ? *reciprocal_ : input(1, values, init);
    // A tensor whose data does not fill its shape (found by fuzz/onnx_fuzz) is refused before
    // the broadcast indexes into it.
    for (const Tensor* t : {&a, &b}) {
      if (static_cast<int64_t>(t->values.size()) != t->size())
        throw Error(where() + ": an input holds " + std::to_string(t->values.size()) +
                    " values for a shape of " + std::to_string(t->size()));
    }
    Tensor y;
    y.shape = a.shape == b.shape ? a.shape : broadcast_shape(a.shape, b.shape, where());
    y.values.resize(static_cast<Eigen::Index>(y.size()));
    const std::vector<int64_t> ia = broadcast_index(a.shape, y.shape),
                               ib = broadcast_index(b.shape, y.shape);
    for (Eigen::Index e = 0; e < y.values.size(); ++e) {
      const float x = a.values[ia[static_cast<size_t>(e)]],
                  z = b.values[ib[static_cast<size_t>(e)]];
      y.values[e] = !divide_ ? x - z : reciprocal_ != nullptr ? x * z : x / z;
    }
    values[outputs[0]] = std::move(y);
  }

 private:
  bool divide_;
  const Tensor* reciprocal_;  // an initializer of the graph, which outlives the node
};

// The reciprocal initializer the metadata names for a constant divisor, or nullptr.
const Tensor* named_reciprocal(const onnx::NodeProto& p, const NodeContext& ctx,
                               const std::string& where) {
  const auto divisor = ctx.initializers->find(p.input(1));
  if (divisor == ctx.initializers->end() || ctx.metadata == nullptr) return nullptr;
  const auto key = ctx.metadata->find("ogmp.reciprocal." + p.input(1));
  if (key == ctx.metadata->end()) return nullptr;
  const auto r = ctx.initializers->find(key->second);
  if (r == ctx.initializers->end() || r->second.shape != divisor->second.shape) {
    throw Error(where + ": metadata 'ogmp.reciprocal." + p.input(1) + "' names '" + key->second +
                "', which is no initializer of the divisor's shape");
  }
  return &r->second;
}

// Y = A B + C for A [N, K] (transA 0), B [M, K] (transB 1) or [K, M], C [M] or [1, M];
// alpha = beta = 1. Computed as rl::Linear does: y = W x, then the bias added per column.
class Gemm : public OnnxGraph::Node {
 public:
  Gemm(const Tensor& b, bool trans_b, const Tensor* c, const std::string& where) {
    if (b.shape.size() != 2)
      throw Error(where + ": B has shape " + shape_string(b.shape) + ", expected rank 2");
    if (trans_b)
      w_ = RowMajorMap(b.values.data(), b.shape[0], b.shape[1]);
    else
      w_ = ConstMap(b.values.data(), b.shape[1], b.shape[0]);
    bias_ = Eigen::VectorXf::Zero(w_.rows());
    if (c != nullptr) {
      if (c->size() != w_.rows() || c->shape.size() > 2 ||
          (c->shape.size() == 2 && c->shape[0] != 1)) {
        throw Error(where + ": C has shape " + shape_string(c->shape) + ", expected [" +
                    std::to_string(w_.rows()) + "]");
      }
      bias_ = c->values;
      has_bias_ = true;
    }
  }
  void run(TensorTable& values, const TensorTable& init) const override {
    const Tensor& a = input(0, values, init);
    if (a.shape.size() != 2 || a.shape[1] != w_.cols()) {
      throw Error(where() + ": input '" + inputs[0] + "' has shape " + shape_string(a.shape) +
                  ", expected [N, " + std::to_string(w_.cols()) + "]");
    }
    const ConstMap x(a.values.data(), w_.cols(), a.shape[0]);
    Matrix y(w_.rows(), x.cols());
    y.noalias() = w_ * x;
    if (has_bias_) y.colwise() += bias_;
    Tensor out;
    out.shape = {a.shape[0], w_.rows()};
    out.values = Eigen::Map<const Eigen::VectorXf>(y.data(), y.size());
    values[outputs[0]] = std::move(out);
  }

 private:
  Matrix w_;  // (M x K)
  Eigen::VectorXf bias_;
  bool has_bias_ = false;
};

// ELU; with alpha 1 the same expression as rl::Mlp's (the SIMD form when the model says so).
class Elu : public OnnxGraph::Node {
 public:
  Elu(float alpha, bool eigen_exp) : alpha_(alpha), eigen_exp_(eigen_exp) {}
  void run(TensorTable& values, const TensorTable& init) const override {
    Tensor y = input(0, values, init);
    auto& a = y.values;
    if (alpha_ != 1.0f)
      a = a.unaryExpr([this](float v) { return v > 0.0f ? v : alpha_ * (std::exp(v) - 1.0f); });
    else if (eigen_exp_)
      a = a.array().max(0.0f) + (a.array().min(0.0f).exp() - 1.0f);
    else
      a = a.unaryExpr([](float v) { return rl::elu(v); });
    values[outputs[0]] = std::move(y);
  }

 private:
  float alpha_;
  bool eigen_exp_;
};

// Squeeze and Unsqueeze: the values stay, the shape changes.
class Reshape : public OnnxGraph::Node {
 public:
  Reshape(bool squeeze, std::vector<int64_t> axes) : squeeze_(squeeze), axes_(std::move(axes)) {}
  void run(TensorTable& values, const TensorTable& init) const override {
    Tensor y = input(0, values, init);
    if (squeeze_)
      y.shape = squeezed(y.shape);
    else
      y.shape = unsqueezed(y.shape);
    values[outputs[0]] = std::move(y);
  }

 private:
  std::vector<int64_t> squeezed(const std::vector<int64_t>& in) const {
    const auto rank = static_cast<int64_t>(in.size());
    std::vector<bool> drop(in.size(), false);
    if (axes_.empty()) {
      for (size_t i = 0; i < in.size(); ++i) drop[i] = in[i] == 1;
    }
    for (int64_t a : axes_) {
      const int64_t i = a < 0 ? a + rank : a;
      if (i < 0 || i >= rank || in[static_cast<size_t>(i)] != 1) {
        throw Error(where() + ": cannot squeeze axis " + std::to_string(a) + " of input '" +
                    inputs[0] + "' of shape " + shape_string(in));
      }
      drop[static_cast<size_t>(i)] = true;
    }
    std::vector<int64_t> out;
    for (size_t i = 0; i < in.size(); ++i) {
      if (!drop[i]) out.push_back(in[i]);
    }
    return out;
  }
  std::vector<int64_t> unsqueezed(const std::vector<int64_t>& in) const {
    const auto rank = static_cast<int64_t>(in.size() + axes_.size());
    std::vector<bool> added(static_cast<size_t>(rank), false);
    for (int64_t a : axes_) {
      const int64_t i = a < 0 ? a + rank : a;
      if (i < 0 || i >= rank || added[static_cast<size_t>(i)]) {
        throw Error(where() + ": axis " + std::to_string(a) +
                    " is out of range or repeated for input '" + inputs[0] + "' of shape " +
                    shape_string(in));
      }
      added[static_cast<size_t>(i)] = true;
    }
    std::vector<int64_t> out;
    size_t k = 0;
    for (int64_t i = 0; i < rank; ++i) out.push_back(added[static_cast<size_t>(i)] ? 1 : in[k++]);
    return out;
  }

  bool squeeze_;
  std::vector<int64_t> axes_;
};

// The weights of a forward, single-direction LSTM or GRU, re-ordered from ONNX's gate order
// into PyTorch's (the order rl's layers use), so that each gate's rows sit where rl has them.
struct RecurrentWeights {
  Matrix w_ih, w_hh;  // (G·H x in), (G·H x H)
  Eigen::VectorXf b_ih, b_hh;
  int hidden = 0, in = 0;
};

// onnx_block[k] = the ONNX gate block holding rl's gate block k.
RecurrentWeights read_recurrent(const onnx::NodeProto& p, const NodeContext& ctx,
                                const std::string& where, int hidden,
                                const std::vector<int>& onnx_block) {
  const int gates = static_cast<int>(onnx_block.size());
  const Tensor& w = constant_input(p, 1, ctx, where, "W");
  const Tensor& r = constant_input(p, 2, ctx, where, "R");
  if (w.shape.size() != 3 || w.shape[0] != 1 || w.shape[1] != int64_t{gates} * hidden) {
    throw Error(where + ": W has shape " + shape_string(w.shape) + ", expected [1, " +
                std::to_string(gates * hidden) + ", input_size]");
  }
  RecurrentWeights rw;
  rw.hidden = hidden;
  rw.in = static_cast<int>(w.shape[2]);
  expect_shape(r, {1, int64_t{gates} * hidden, hidden}, where, "R");
  Eigen::VectorXf b = Eigen::VectorXf::Zero(2 * gates * hidden);
  if (p.input_size() > 3 && !p.input(3).empty()) {
    const Tensor& bt = constant_input(p, 3, ctx, where, "B");
    expect_shape(bt, {1, int64_t{2} * gates * hidden}, where, "B");
    b = bt.values;
  }
  const RowMajorMap wm(w.values.data(), gates * hidden, rw.in),
      rm(r.values.data(), gates * hidden, hidden);
  rw.w_ih.resize(gates * hidden, rw.in);
  rw.w_hh.resize(gates * hidden, hidden);
  rw.b_ih.resize(gates * hidden);
  rw.b_hh.resize(gates * hidden);
  for (int k = 0; k < gates; ++k) {
    const int o = onnx_block[static_cast<size_t>(k)] * hidden;
    rw.w_ih.middleRows(k * hidden, hidden) = wm.middleRows(o, hidden);
    rw.w_hh.middleRows(k * hidden, hidden) = rm.middleRows(o, hidden);
    rw.b_ih.segment(k * hidden, hidden) = b.segment(o, hidden);
    rw.b_hh.segment(k * hidden, hidden) = b.segment(gates * hidden + o, hidden);
  }
  return rw;
}

// What LSTM and GRU share: the input X [T, N, in], an initial state [1, N, H], the outputs
// Y [T, 1, N, H] and Y_h (and Y_c) [1, N, H].
class Recurrent : public OnnxGraph::Node {
 public:
  explicit Recurrent(RecurrentWeights w) : w_(std::move(w)) {}

 protected:
  // X [T, N, in] as the (in x T*N) matrix of rl's layers (step t of sequence b in column t*N + b).
  struct Sequence {
    int steps = 0, batch = 0;
    Matrix x;
  };
  Sequence sequence(const Tensor& x) const {
    if (x.shape.size() != 3 || x.shape[2] != w_.in || x.shape[0] < 1 || x.shape[1] < 1) {
      throw Error(where() + ": input '" + inputs[0] + "' has shape " + shape_string(x.shape) +
                  ", expected [seq_length, batch, " + std::to_string(w_.in) + "]");
    }
    Sequence s;
    s.steps = static_cast<int>(x.shape[0]);
    s.batch = static_cast<int>(x.shape[1]);
    s.x = ConstMap(x.values.data(), w_.in, x.shape[0] * x.shape[1]);
    return s;
  }
  // The initial state from input k ([1, N, H]), or zeros if it is omitted.
  Matrix initial(size_t k, int batch, const TensorTable& values, const TensorTable& init) const {
    if (!has_input(k)) return Matrix::Zero(w_.hidden, batch);
    const Tensor& t = input(k, values, init);
    const std::vector<int64_t> want{1, batch, w_.hidden};
    if (t.shape != want) {
      throw Error(where() + ": input '" + inputs[k] + "' has shape " + shape_string(t.shape) +
                  ", expected " + shape_string(want));
    }
    return ConstMap(t.values.data(), w_.hidden, batch);
  }
  void put(TensorTable& values, size_t k, std::vector<int64_t> shape, const Matrix& m) const {
    if (k >= outputs.size() || outputs[k].empty()) return;
    Tensor t;
    t.shape = std::move(shape);
    t.values = Eigen::Map<const Eigen::VectorXf>(m.data(), m.size());
    values[outputs[k]] = std::move(t);
  }
  RecurrentWeights w_;
};

// LSTM, the expressions of rl/lstm.cpp's forward pass (gate order i, f, g, o internally).
class Lstm : public Recurrent {
 public:
  using Recurrent::Recurrent;
  void run(TensorTable& values, const TensorTable& init) const override {
    const Sequence s = sequence(input(0, values, init));
    const int h = w_.hidden, batch = s.batch;
    const Eigen::Index tb = s.x.cols();
    Matrix hp = initial(5, batch, values, init), cp = initial(6, batch, values, init);
    const Matrix& x = s.x;
    Matrix gates(4 * h, tb), cell(h, batch), tanh_c(h, batch), out(h, tb);
    gates.colwise() = (w_.b_ih + w_.b_hh);
    gates.noalias() += w_.w_ih * x;
    for (int t = 0; t < s.steps; ++t) {
      const Eigen::Index col = static_cast<Eigen::Index>(t) * batch;
      auto g = gates.middleCols(col, batch);
      g.noalias() += w_.w_hh * hp;
      g.topRows(2 * h) = g.topRows(2 * h).array().logistic();  // i, f
      g.middleRows(2 * h, h) = g.middleRows(2 * h, h).array().tanh();
      g.bottomRows(h) = g.bottomRows(h).array().logistic();  // o
      cell = g.topRows(h).array() * g.middleRows(2 * h, h).array() +
             g.middleRows(h, h).array() * cp.array();
      tanh_c = cell.array().tanh();
      out.middleCols(col, batch) = g.bottomRows(h).array() * tanh_c.array();
      hp = out.middleCols(col, batch);
      cp = cell;
    }
    put(values, 0, {s.steps, 1, batch, h}, out);
    put(values, 1, {1, batch, h}, hp);
    put(values, 2, {1, batch, h}, cp);
  }
};

// GRU with linear_before_reset = 1 (PyTorch's form), the expressions of rl/gru.cpp (r, z, n).
class Gru : public Recurrent {
 public:
  using Recurrent::Recurrent;
  void run(TensorTable& values, const TensorTable& init) const override {
    const Sequence s = sequence(input(0, values, init));
    const int h = w_.hidden, batch = s.batch;
    const Eigen::Index tb = s.x.cols();
    Matrix hp = initial(5, batch, values, init);
    const Matrix& x = s.x;
    Matrix gates(3 * h, tb), gh(3 * h, batch), out(h, tb);
    gates.colwise() = w_.b_ih;
    gates.noalias() += w_.w_ih * x;
    for (int t = 0; t < s.steps; ++t) {
      const Eigen::Index col = static_cast<Eigen::Index>(t) * batch;
      gh.noalias() = w_.w_hh * hp;
      gh.colwise() += w_.b_hh;
      auto g = gates.middleCols(col, batch);
      g.topRows(2 * h) = (g.topRows(2 * h) + gh.topRows(2 * h)).array().logistic();  // r, z
      g.bottomRows(h) =
          (g.bottomRows(h).array() + g.topRows(h).array() * gh.bottomRows(h).array()).tanh();
      const auto z = g.middleRows(h, h).array();
      out.middleCols(col, batch) = (1.0f - z) * g.bottomRows(h).array() + z * hp.array();
      hp = out.middleCols(col, batch);
    }
    put(values, 0, {s.steps, 1, batch, h}, out);
    put(values, 1, {1, batch, h}, hp);
  }
};

std::vector<int64_t> axes_of(const onnx::NodeProto& p, const Attributes& attrs,
                             const NodeContext& ctx, const std::string& where, bool required) {
  if (p.input_size() > 1 && !p.input(1).empty()) {  // opset 13: axes as a constant input
    const Tensor& t = constant_input(p, 1, ctx, where, "axes");
    std::vector<int64_t> axes;
    for (Eigen::Index i = 0; i < t.values.size(); ++i)
      axes.push_back(static_cast<int64_t>(t.values[i]));
    return axes;
  }
  if (required && !attrs.has("axes")) throw Error(where + ": needs 'axes'");
  return attrs.integers("axes");
}

void check_inputs(const onnx::NodeProto& p, const std::string& where, int min, int max) {
  if (p.input_size() < min || p.input_size() > max) {
    throw Error(where + ": has " + std::to_string(p.input_size()) + " inputs, expected " +
                std::to_string(min) + (max > min ? " to " + std::to_string(max) : ""));
  }
  for (int k = 0; k < min; ++k) {
    if (p.input(k).empty()) throw Error(where + ": input " + std::to_string(k) + " is required");
  }
}

// What the supported recurrent operators differ in: the one attribute of their own and the
// only value of it supported, their default activations, their most inputs, and the ONNX
// gate block that holds each of rl's gate blocks.
struct RecurrentOp {
  std::string attribute;
  int64_t supported = 0;
  std::string unsupported;  // the message when `attribute` differs
  std::vector<std::string> activations;
  int max_inputs = 0;
  std::vector<int> onnx_block;
};

// An LSTM or GRU node checked and read: one forward direction, the default activations, no
// clip, no per-sequence lengths, the [seq, batch, feature] layout, then the operator's own.
RecurrentWeights read_recurrent_node(const onnx::NodeProto& p, const NodeContext& ctx,
                                     const std::string& where, const RecurrentOp& op) {
  Attributes a(p, where,
               {"hidden_size", "direction", "activations", "clip", op.attribute, "layout"});
  check_inputs(p, where, 3, op.max_inputs);
  const int64_t hidden = a.integer("hidden_size", 0);
  if (hidden < 1) throw Error(where + ": needs a positive 'hidden_size'");
  if (a.string("direction", "forward") != "forward")
    throw Error(where + ": only direction 'forward' is supported");
  const auto acts = a.strings("activations");
  if (!acts.empty() && acts != op.activations)
    throw Error(where + ": only the default activations are supported");
  if (a.has("clip")) throw Error(where + ": attribute 'clip' is not supported");
  if (a.integer("layout", 0) != 0)
    throw Error(where + ": only layout 0 ([seq, batch, feature]) is supported");
  if (p.input_size() > 4 && !p.input(4).empty())
    throw Error(where + ": input 'sequence_lens' is not supported");
  if (a.integer(op.attribute, 0) != op.supported) throw Error(where + ": " + op.unsupported);
  return read_recurrent(p, ctx, where, static_cast<int>(hidden), op.onnx_block);
}

}  // namespace

std::string OnnxGraph::Node::where() const {
  return origin + ": node '" + name + "' (" + op + ")";
}

const Tensor& OnnxGraph::Node::input(size_t k, const TensorTable& values,
                                     const TensorTable& initializers) const {
  const std::string& n = inputs.at(k);
  auto it = values.find(n);
  if (it != values.end()) return it->second;
  it = initializers.find(n);
  if (it != initializers.end()) return it->second;
  throw Error(where() + ": input '" + n + "' has no value");
}

const std::vector<std::string>& supported_ops() {
  static const std::vector<std::string> ops{"Gemm", "LSTM", "GRU",     "Elu",
                                            "Sub",  "Div",  "Squeeze", "Unsqueeze"};
  return ops;
}

std::unique_ptr<OnnxGraph::Node> make_node(const onnx::NodeProto& p, int index,
                                           const NodeContext& ctx) {
  const std::string where = ctx.origin + ": " + node_label(p, index);
  if (!p.domain().empty() && p.domain() != "ai.onnx") {
    throw Error(where + ": operator domain '" + p.domain() + "' is not supported");
  }
  const std::string& op = p.op_type();
  std::unique_ptr<OnnxGraph::Node> node;
  if (op == "Sub" || op == "Div") {
    Attributes a(p, where, {});
    check_inputs(p, where, 2, 2);
    node = std::make_unique<Binary>(op == "Div",
                                    op == "Div" ? named_reciprocal(p, ctx, where) : nullptr);
  } else if (op == "Gemm") {
    Attributes a(p, where, {"alpha", "beta", "transA", "transB"});
    check_inputs(p, where, 2, 3);
    if (a.real("alpha", 1.0f) != 1.0f || a.real("beta", 1.0f) != 1.0f)
      throw Error(where + ": only alpha = beta = 1 is supported");
    if (a.integer("transA", 0) != 0) throw Error(where + ": only transA = 0 is supported");
    const Tensor& b = constant_input(p, 1, ctx, where, "B");
    const Tensor* c = p.input_size() > 2 && !p.input(2).empty()
                          ? &constant_input(p, 2, ctx, where, "C")
                          : nullptr;
    node = std::make_unique<Gemm>(b, a.integer("transB", 0) != 0, c, where);
  } else if (op == "Elu") {
    Attributes a(p, where, {"alpha"});
    check_inputs(p, where, 1, 1);
    node = std::make_unique<Elu>(a.real("alpha", 1.0f), ctx.eigen_exp_elu);
  } else if (op == "Squeeze" || op == "Unsqueeze") {
    Attributes a(p, where, {"axes"});
    check_inputs(p, where, 1, 2);
    node = std::make_unique<Reshape>(op == "Squeeze", axes_of(p, a, ctx, where, op == "Unsqueeze"));
  } else if (op == "LSTM") {
    // ONNX stores the gates i, o, f, c; rl (and PyTorch) i, f, g, o. An 8th input would be
    // the peepholes P.
    static const RecurrentOp lstm{
        "input_forget", 0, "input_forget = 1 is not supported", {"Sigmoid", "Tanh", "Tanh"}, 7,
        {0, 2, 3, 1}};
    node = std::make_unique<Lstm>(read_recurrent_node(p, ctx, where, lstm));
  } else if (op == "GRU") {
    // ONNX stores the gates z, r, h; rl (and PyTorch) r, z, n.
    static const RecurrentOp gru{
        "linear_before_reset", 1, "only linear_before_reset = 1 (PyTorch's GRU) is supported",
        {"Sigmoid", "Tanh"},   6, {1, 0, 2}};
    node = std::make_unique<Gru>(read_recurrent_node(p, ctx, where, gru));
  } else {
    std::string list;
    for (const auto& s : supported_ops()) list += (list.empty() ? "" : ", ") + s;
    throw Error(where + ": operator '" + op + "' is not supported (supported: " + list + ")");
  }
  node->op = op;
  node->name = p.name().empty() ? std::string("#").append(std::to_string(index)) : p.name();
  node->origin = ctx.origin;
  node->inputs.assign(p.input().begin(), p.input().end());
  node->outputs.assign(p.output().begin(), p.output().end());
  if (node->outputs.empty() || node->outputs[0].empty()) throw Error(where + ": has no output");
  return node;
}

Tensor read_float_tensor(const onnx::TensorProto& t, const std::string& origin) {
  const std::string where = origin + ": tensor '" + t.name() + "'";
  if (t.data_location() == onnx::TensorProto::EXTERNAL)
    throw Error(where + " keeps its data in an external file, which is not supported");
  Tensor out;
  out.shape.assign(t.dims().begin(), t.dims().end());
  // A few bytes of header can declare any shape: the element count is bounded before it is
  // multiplied out (no int64 overflow) and matched with the data present before anything is
  // allocated.
  int64_t n = 1;
  for (int64_t d : out.shape) {
    if (d < 0) throw Error(where + " has a negative dimension in " + shape_string(out.shape));
    if (d > 0 && n > kMaxTensorElements / d) {
      throw Error(where + " has shape " + shape_string(out.shape) + ", more than " +
                  std::to_string(kMaxTensorElements) + " elements");
    }
    n *= d;
  }
  if (t.data_type() == onnx::TensorProto::FLOAT) {
    if (!t.raw_data().empty()) {
      if (t.raw_data().size() != static_cast<size_t>(n) * sizeof(float)) {
        throw Error(where + " has " + std::to_string(t.raw_data().size()) +
                    " bytes of data for shape " + shape_string(out.shape) + " (" +
                    std::to_string(n * 4) + " expected; truncated?)");
      }
      out.values.resize(static_cast<Eigen::Index>(n));
      std::memcpy(out.values.data(), t.raw_data().data(),
                  t.raw_data().size());  // little-endian, as ONNX stores it
    } else {
      if (t.float_data_size() != n) {
        throw Error(where + " has " + std::to_string(t.float_data_size()) + " values for shape " +
                    shape_string(out.shape));
      }
      out.values.resize(static_cast<Eigen::Index>(n));
      for (int64_t i = 0; i < n; ++i)
        out.values[static_cast<Eigen::Index>(i)] = t.float_data(static_cast<int>(i));
    }
    // A NaN or inf weight would turn every action into NaN, far from the file.
    for (Eigen::Index i = 0; i < out.values.size(); ++i) {
      if (!std::isfinite(out.values[i])) {
        throw Error(where + " holds a non-finite value (" + std::to_string(out.values[i]) +
                    ") at element " + std::to_string(i));
      }
    }
  } else if (t.data_type() ==
             onnx::TensorProto::INT64) {  // axes (opset 13); small integers, exact in float
    std::vector<int64_t> v;
    if (!t.raw_data().empty()) {
      if (t.raw_data().size() != static_cast<size_t>(n) * sizeof(int64_t))
        throw Error(where + " has a wrong number of data bytes");
      v.resize(static_cast<size_t>(n));
      std::memcpy(v.data(), t.raw_data().data(), t.raw_data().size());
    } else {
      if (t.int64_data_size() != n) throw Error(where + " has a wrong number of values");
      v.assign(t.int64_data().begin(), t.int64_data().end());
    }
    out.values.resize(static_cast<Eigen::Index>(n));
    for (int64_t i = 0; i < n; ++i)
      out.values[static_cast<Eigen::Index>(i)] = static_cast<float>(v[static_cast<size_t>(i)]);
  } else {
    throw Error(where + " has element type " + std::to_string(t.data_type()) +
                "; only float (and int64 axes) are supported");
  }
  return out;
}

}  // namespace ogmp::interop
