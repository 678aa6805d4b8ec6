#pragma once
// Builds small ONNX models by hand for the reader's tests, and finds a Python with onnx.
#include <onnx/onnx_pb.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace ogmp::test {

class OnnxBuilder {
 public:
  explicit OnnxBuilder(int opset = 11) {
    model_.set_ir_version(6);
    auto* o = model_.add_opset_import();
    o->set_domain("");
    o->set_version(opset);
  }
  OnnxBuilder& input(const std::string& name, const std::vector<int64_t>& shape) {
    value(model_.mutable_graph()->mutable_input(), name, shape);
    return *this;
  }
  OnnxBuilder& output(const std::string& name, const std::vector<int64_t>& shape) {
    value(model_.mutable_graph()->mutable_output(), name, shape);
    return *this;
  }
  OnnxBuilder& init(const std::string& name, const std::vector<int64_t>& shape,
                    const std::vector<float>& v) {
    auto* t = model_.mutable_graph()->add_initializer();
    t->set_name(name);
    t->set_data_type(onnx::TensorProto::FLOAT);
    for (int64_t d : shape) t->add_dims(d);
    for (float x : v) t->add_float_data(x);
    return *this;
  }
  onnx::NodeProto& node(const std::string& op, const std::vector<std::string>& in,
                        const std::vector<std::string>& out, const std::string& name = "") {
    auto* n = model_.mutable_graph()->add_node();
    n->set_op_type(op);
    n->set_name(name.empty() ? op + "_" + std::to_string(model_.graph().node_size()) : name);
    for (const auto& s : in) n->add_input(s);
    for (const auto& s : out) n->add_output(s);
    return *n;
  }
  static void attr(onnx::NodeProto& n, const std::string& name, int64_t v) {
    auto* a = n.add_attribute();
    a->set_name(name);
    a->set_type(onnx::AttributeProto::INT);
    a->set_i(v);
  }
  static void attr(onnx::NodeProto& n, const std::string& name, const std::vector<int64_t>& v) {
    auto* a = n.add_attribute();
    a->set_name(name);
    a->set_type(onnx::AttributeProto::INTS);
    for (int64_t x : v) a->add_ints(x);
  }
  static void attr(onnx::NodeProto& n, const std::string& name, float v) {
    auto* a = n.add_attribute();
    a->set_name(name);
    a->set_type(onnx::AttributeProto::FLOAT);
    a->set_f(v);
  }
  static void attr(onnx::NodeProto& n, const std::string& name, const std::string& v) {
    auto* a = n.add_attribute();
    a->set_name(name);
    a->set_type(onnx::AttributeProto::STRING);
    a->set_s(v);
  }
  std::string bytes() const { return model_.SerializeAsString(); }

 private:
  static void value(google::protobuf::RepeatedPtrField<onnx::ValueInfoProto>* list,
                    const std::string& name, const std::vector<int64_t>& shape) {
    auto* v = list->Add();
    v->set_name(name);
    auto* tt = v->mutable_type()->mutable_tensor_type();
    tt->set_elem_type(onnx::TensorProto::FLOAT);
    for (int64_t d : shape) tt->mutable_shape()->add_dim()->set_dim_value(d);
  }
  onnx::ModelProto model_;
};

// A fresh directory of its own under the temp directory.
inline std::filesystem::path unique_temp_dir(const std::string& tag) {
  std::string pattern =
      (std::filesystem::temp_directory_path() / ("ogmp_interop_" + tag + "_XXXXXX")).string();
  const char* made = mkdtemp(pattern.data());
  if (made == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
  return made;
}

inline void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

// The output and exit status of a shell command.
inline std::pair<int, std::string> shell(const std::string& cmd) {
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  if (pipe == nullptr) return {-1, out};
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof(buf), pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// A Python interpreter that can import onnx (Debian's python3-onnx), or "" if there is none.
inline std::string python_with_onnx() {
  for (const char* py : {"python3", "/usr/bin/python3"}) {
    if (shell(std::string(py) + " -c 'import onnx'").first == 0) return py;
  }
  return "";
}

}  // namespace ogmp::test
