#include "interop/policy_export.hpp"

#include <onnx/onnx_pb.h>

#include <bit>
#include <cmath>
#include <cstring>

#include "common/error.hpp"
#include "common/files.hpp"
#include "rl/checkpoint.hpp"
#include "rl/policy.hpp"

namespace ogmp::interop {
namespace {

static_assert(std::endian::native == std::endian::little, "ONNX raw_data is little-endian");

using ConstMap = Eigen::Map<const Eigen::MatrixXf>;

// An ONNX float tensor from a row-major array of `shape`.
void add_initializer(onnx::GraphProto& g, const std::string& name,
                     const std::vector<int64_t>& shape, const std::vector<float>& values) {
  onnx::TensorProto* t = g.add_initializer();
  t->set_name(name);
  t->set_data_type(onnx::TensorProto::FLOAT);
  for (int64_t d : shape) t->add_dims(d);
  t->set_raw_data(
      std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(float)));
}

// A column-major matrix (rows x cols) as a row-major [rows, cols] array, i.e. its transpose's
// storage.
std::vector<float> row_major(const Eigen::Ref<const Eigen::MatrixXf>& m) {
  std::vector<float> v(static_cast<size_t>(m.size()));
  Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      v.data(), m.rows(), m.cols()) = m;
  return v;
}

void add_value_info(google::protobuf::RepeatedPtrField<onnx::ValueInfoProto>* list,
                    const std::string& name, const std::vector<int64_t>& shape) {
  onnx::ValueInfoProto* v = list->Add();
  v->set_name(name);
  auto* tt = v->mutable_type()->mutable_tensor_type();
  tt->set_elem_type(onnx::TensorProto::FLOAT);
  for (int64_t d : shape) tt->mutable_shape()->add_dim()->set_dim_value(d);
}

onnx::NodeProto* add_node(onnx::GraphProto& g, const std::string& op, const std::string& name,
                          const std::vector<std::string>& in, const std::vector<std::string>& out) {
  onnx::NodeProto* n = g.add_node();
  n->set_op_type(op);
  n->set_name(name);
  for (const auto& s : in) n->add_input(s);
  for (const auto& s : out) n->add_output(s);
  return n;
}

void attr_int(onnx::NodeProto* n, const std::string& name, int64_t v) {
  auto* a = n->add_attribute();
  a->set_name(name);
  a->set_type(onnx::AttributeProto::INT);
  a->set_i(v);
}

void attr_float(onnx::NodeProto* n, const std::string& name, float v) {
  auto* a = n->add_attribute();
  a->set_name(name);
  a->set_type(onnx::AttributeProto::FLOAT);
  a->set_f(v);
}

void attr_ints(onnx::NodeProto* n, const std::string& name, const std::vector<int64_t>& v) {
  auto* a = n->add_attribute();
  a->set_name(name);
  a->set_type(onnx::AttributeProto::INTS);
  for (int64_t x : v) a->add_ints(x);
}

// The recurrent layer's PyTorch-ordered weights (rl's layout, from parameter 0) in ONNX's
// gate order: onnx_block[k] = rl's block that goes to ONNX block k.
void add_recurrent_weights(onnx::GraphProto& g, const float* p, int gates, int in, int h,
                           const std::vector<int>& rl_block_of_onnx) {
  const Eigen::Index rows = static_cast<Eigen::Index>(gates) * h;
  const ConstMap w_ih(p, rows, in), w_hh(p + rows * in, rows, h);
  const Eigen::Map<const Eigen::VectorXf> b_ih(p + rows * (in + h), rows),
      b_hh(p + rows * (in + h + 1), rows);
  Eigen::MatrixXf w(rows, in), r(rows, h);
  Eigen::VectorXf b(2 * rows);
  for (int k = 0; k < gates; ++k) {
    const Eigen::Index src =
        static_cast<Eigen::Index>(rl_block_of_onnx[static_cast<size_t>(k)]) * h;
    w.middleRows(k * h, h) = w_ih.middleRows(src, h);
    r.middleRows(k * h, h) = w_hh.middleRows(src, h);
    b.segment(k * h, h) = b_ih.segment(src, h);
    b.segment(rows + k * h, h) = b_hh.segment(src, h);
  }
  add_initializer(g, "memory.W", {1, rows, in}, row_major(w));
  add_initializer(g, "memory.R", {1, rows, h}, row_major(r));
  add_initializer(g, "memory.B", {1, 2 * rows}, std::vector<float>(b.data(), b.data() + b.size()));
}

}  // namespace

std::string export_onnx(const rl::ActorCritic& model, const rl::Normalizer& normalizer) {
  const rl::ActorCriticSpec& s = model.spec();
  if (normalizer.dim() != s.obs_dim)
    throw Error("export: the normaliser has " + std::to_string(normalizer.dim()) + " entries for " +
                std::to_string(s.obs_dim) + " observations");
  const int o = s.obs_dim, a = s.action_dim, h = s.memory_hidden;
  const bool lstm = s.memory == rl::MemoryKind::kLstm, gru = s.memory == rl::MemoryKind::kGru;
  const float* p = model.params().data();
  const int gates = lstm ? 4 : gru ? 3 : 0;
  // The actor memory is the first block of the parameters (rl/actor_critic.cpp), W_ih, W_hh,
  // b_ih, b_hh one after another; check that the layout is still that.
  if (model.actor().layers().front().weight_offset() !=
      static_cast<Eigen::Index>(gates) * h * (o + h + 2) * (gates > 0)) {
    throw Error("export: the actor's parameter layout is not the one this exporter knows");
  }

  onnx::ModelProto m;
  m.set_ir_version(6);  // the IR of opset 11 (ONNX 1.6), as Isaac Lab's exports carry
  m.set_producer_name("ogmp");
  m.set_producer_version("export 1");
  auto* opset = m.add_opset_import();
  opset->set_domain("");
  opset->set_version(11);
  // rl's recurrent actors compute ELU with Eigen's SIMD exp, its feedforward ones with std::exp;
  // the evaluator reads this to repeat the same bits (others may ignore it).
  auto* meta = m.add_metadata_props();
  meta->set_key("ogmp.elu_exp");
  meta->set_value(model.recurrent() ? "eigen_simd" : "std");
  meta = m.add_metadata_props();
  meta->set_key("ogmp.memory");
  meta->set_value(rl::memory_kind_name(s.memory));

  onnx::GraphProto& g = *m.mutable_graph();
  g.set_name("ogmp_policy");
  add_value_info(g.mutable_input(), "obs", {1, o});
  if (lstm || gru) add_value_info(g.mutable_input(), "h_in", {1, 1, h});
  if (lstm) add_value_info(g.mutable_input(), "c_in", {1, 1, h});

  // Normaliser: (obs - mean) / (std + eps), with the constants rl applies.
  const Eigen::VectorXf& mean = normalizer.applied_mean();
  const Eigen::VectorXf& inv = normalizer.applied_inv_std();
  std::vector<float> div(static_cast<size_t>(o));
  for (int i = 0; i < o; ++i)
    div[static_cast<size_t>(i)] = static_cast<float>(1.0 / static_cast<double>(inv[i]));
  add_initializer(g, "normalizer.mean", {1, o}, std::vector<float>(mean.data(), mean.data() + o));
  add_initializer(g, "normalizer.std", {1, o}, div);
  add_initializer(g, "normalizer.inv_std", {1, o}, std::vector<float>(inv.data(), inv.data() + o));
  meta = m.add_metadata_props();
  meta->set_key("ogmp.reciprocal.normalizer.std");
  meta->set_value("normalizer.inv_std");
  add_node(g, "Sub", "/normalizer/Sub", {"obs", "normalizer.mean"}, {"/normalizer/Sub_output_0"});
  add_node(g, "Div", "/normalizer/Div", {"/normalizer/Sub_output_0", "normalizer.std"},
           {"/normalizer/Div_output_0"});
  std::string x = "/normalizer/Div_output_0";

  if (lstm || gru) {
    // One step of the memory: [1, O] -> [1, 1, O] -> LSTM/GRU -> [1, 1, 1, H] -> [1, H].
    attr_ints(add_node(g, "Unsqueeze", "/memory/Unsqueeze", {x}, {"/memory/Unsqueeze_output_0"}),
              "axes", {0});
    if (lstm)
      add_recurrent_weights(g, p, gates, o, h, {0, 3, 1, 2});  // ONNX i, o, f, c <- rl i, f, g, o
    else
      add_recurrent_weights(g, p, gates, o, h, {1, 0, 2});  // ONNX z, r, h <- rl r, z, n
    std::vector<std::string> in{
        "/memory/Unsqueeze_output_0", "memory.W", "memory.R", "memory.B", "", "h_in"};
    std::vector<std::string> out{"/memory/Y", "h_out"};
    if (lstm) {
      in.push_back("c_in");
      out.push_back("c_out");
    }
    onnx::NodeProto* n =
        add_node(g, lstm ? "LSTM" : "GRU", lstm ? "/memory/LSTM" : "/memory/GRU", in, out);
    attr_int(n, "hidden_size", h);
    if (gru) attr_int(n, "linear_before_reset", 1);
    attr_ints(
        add_node(g, "Squeeze", "/memory/Squeeze", {"/memory/Y"}, {"/memory/Squeeze_output_0"}),
        "axes", {0, 1});
    x = "/memory/Squeeze_output_0";
  }

  const auto& layers = model.actor().layers();
  for (size_t l = 0; l < layers.size(); ++l) {
    const rl::Linear& layer = layers[l];
    const std::string id = "actor." + std::to_string(2 * l);
    const ConstMap w(p + layer.weight_offset(), layer.out(), layer.in());
    add_initializer(g, id + ".weight", {layer.out(), layer.in()}, row_major(w));
    add_initializer(
        g, id + ".bias", {layer.out()},
        std::vector<float>(p + layer.bias_offset(), p + layer.bias_offset() + layer.out()));
    const bool last = l + 1 == layers.size();
    const std::string y = last ? "actions" : "/actor/" + id + "/Gemm_output_0";
    onnx::NodeProto* n =
        add_node(g, "Gemm", "/actor/" + id + "/Gemm", {x, id + ".weight", id + ".bias"}, {y});
    attr_float(n, "alpha", 1.0f);
    attr_float(n, "beta", 1.0f);
    attr_int(n, "transB", 1);
    x = y;
    if (last) break;
    const std::string act = "actor." + std::to_string(2 * l + 1);
    const std::string z = "/actor/" + act + "/Elu_output_0";
    attr_float(add_node(g, "Elu", "/actor/" + act + "/Elu", {x}, {z}), "alpha", 1.0f);
    x = z;
  }

  add_value_info(g.mutable_output(), "actions", {1, a});
  if (lstm || gru) add_value_info(g.mutable_output(), "h_out", {1, 1, h});
  if (lstm) add_value_info(g.mutable_output(), "c_out", {1, 1, h});
  std::string bytes;
  if (!m.SerializeToString(&bytes)) throw Error("export: the ONNX model could not be serialised");
  return bytes;
}

void export_checkpoint_onnx(const std::filesystem::path& checkpoint,
                            const std::filesystem::path& out) {
  const rl::Checkpoint ck = rl::Checkpoint::read(checkpoint);
  const rl::ActorCriticSpec spec = rl::read_policy_spec(ck);
  rl::ActorCritic model(spec, 0);
  rl::Normalizer normalizer(spec.obs_dim);
  rl::read_policy_sections(ck, model, normalizer);
  write_file_atomic(out, export_onnx(model, normalizer));
}

}  // namespace ogmp::interop
