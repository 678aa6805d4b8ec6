// What the reader refuses, each with a message naming the file and the node or tensor: an
// unknown operator, an unsupported attribute, wrong input shapes, a model whose observation
// size does not fit the task and robot, a truncated or corrupt file, a tensor shape too large
// to allocate, a non-finite weight or attribute.
#include <catch2/catch.hpp>
#include <limits>

#include "common/error.hpp"
#include "common/files.hpp"
#include "interop/onnx_policy.hpp"
#include "interop/policy_export.hpp"
#include "interop/run_deployment.hpp"
#include "tasks/task_factory.hpp"
#include "tests/interop/onnx_builder.hpp"

using namespace ogmp::interop;
using Catch::Matchers::Contains;
using ogmp::test::OnnxBuilder;

namespace {

// A small LSTM policy, exported to `file`.
void export_small_policy(const std::filesystem::path& file, int obs_dim, int action_dim) {
  ogmp::rl::ActorCriticSpec spec;
  spec.obs_dim = obs_dim;
  spec.action_dim = action_dim;
  spec.actor_hidden = {8};
  spec.critic_hidden = {8};
  spec.memory = ogmp::rl::MemoryKind::kLstm;
  spec.memory_hidden = 4;
  spec.init_noise_std = 1.0f;
  const ogmp::rl::ActorCritic model(spec, 1);
  ogmp::test::write_bytes(file, export_onnx(model, ogmp::rl::Normalizer(obs_dim)));
}

std::string load_error(const std::string& bytes, const std::string& origin) {
  try {
    OnnxGraph::parse(bytes, origin);
  } catch (const ogmp::Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("an operator outside the supported set is refused naming the node", "[interop][onnx]") {
  OnnxBuilder b;
  b.input("x", {1, 2}).output("y", {1, 2});
  b.node("Relu", {"x"}, {"y"}, "/actor/act/Relu");
  const std::string msg = load_error(b.bytes(), "relu.onnx");
  CHECK_THAT(msg, Contains("relu.onnx") && Contains("/actor/act/Relu") &&
                      Contains("'Relu' is not supported") && Contains("Gemm"));
}

TEST_CASE("unsupported attributes and missing inputs are refused naming the node",
          "[interop][onnx]") {
  {
    OnnxBuilder b;
    b.input("x", {1, 1, 1}).output("y", {1, 1, 1, 1});
    b.init("W", {1, 4, 1}, {1, 1, 1, 1}).init("R", {1, 4, 1}, {1, 1, 1, 1});
    auto& n = b.node("LSTM", {"x", "W", "R"}, {"y"}, "rnn");
    OnnxBuilder::attr(n, "hidden_size", int64_t{1});
    OnnxBuilder::attr(n, "direction", std::string("bidirectional"));
    CHECK_THAT(load_error(b.bytes(), "bi.onnx"),
               Contains("bi.onnx") && Contains("'rnn' (LSTM)") && Contains("forward"));
  }
  {
    OnnxBuilder b;
    b.input("x", {1, 2}).output("y", {1, 2});
    b.node("Sub", {"x", "nowhere"}, {"y"}, "sub");
    CHECK_THAT(load_error(b.bytes(), "dangling.onnx"),
               Contains("dangling.onnx") && Contains("'sub'") && Contains("'nowhere'"));
  }
  {
    OnnxBuilder b;
    b.input("x", {1, 2}).output("y", {1, 3});
    b.init("B", {3, 2}, {1, 2, 3, 4, 5});  // one value short
    OnnxBuilder::attr(b.node("Gemm", {"x", "B"}, {"y"}, "fc"), "transB", int64_t{1});
    CHECK_THAT(load_error(b.bytes(), "short.onnx"),
               Contains("short.onnx") && Contains("tensor 'B'"));
  }
}

TEST_CASE("a feed of the wrong shape is refused naming the input and both shapes",
          "[interop][onnx]") {
  const auto dir = ogmp::test::unique_temp_dir("shape");
  export_small_policy(dir / "p.onnx", 5, 2);
  const OnnxGraph g = OnnxGraph::load(dir / "p.onnx");
  Tensor obs = Tensor::zeros({1, 6});
  Tensor h = Tensor::zeros({1, 1, 4}), c = Tensor::zeros({1, 1, 4});
  try {
    g.run({{"obs", obs}, {"h_in", h}, {"c_in", c}});
    FAIL("no error");
  } catch (const ogmp::Error& e) {
    CHECK_THAT(e.what(),
               Contains("p.onnx") && Contains("'obs'") && Contains("[1, 6]") && Contains("[1, 5]"));
  }
  try {
    g.run({{"obs", Tensor::zeros({1, 5})}, {"h_in", Tensor::zeros({1, 1, 3})}, {"c_in", c}});
    FAIL("no error");
  } catch (const ogmp::Error& e) {
    CHECK_THAT(e.what(), Contains("'h_in'") && Contains("[1, 1, 3]") && Contains("[1, 1, 4]"));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("a policy whose observation size does not fit the task and robot is refused",
          "[interop][onnx]") {
  const auto dir = ogmp::test::unique_temp_dir("fit");
  export_small_policy(dir / "p.onnx", 41, 12);
  const ogmp::Config reach = ogmp::tasks::load_task_config("reach-avoid");
  CHECK_THROWS_WITH(
      load_onnx_policy_for(dir / "p.onnx", reach),
      Contains("p.onnx") && Contains("'obs' has 41") && Contains("task reach-avoid observes 10"));
#ifdef OGMP_HAVE_ENGINE
  export_small_policy(dir / "q.onnx", 10, 2);
  ogmp::Config kick = ogmp::tasks::load_task_config("soccer-kick");
  kick.set("robot=berkeley_humanoid");
  CHECK_THROWS_WITH(load_onnx_policy_for(dir / "q.onnx", kick),
                    Contains("q.onnx") && Contains("'obs' has 10") &&
                        Contains("robot berkeley_humanoid observes 41"));
  CHECK_NOTHROW(load_onnx_policy_for(dir / "p.onnx", kick));
#endif
  std::filesystem::remove_all(dir);
}

TEST_CASE("a truncated or corrupt file is refused naming the file", "[interop][onnx]") {
  const auto dir = ogmp::test::unique_temp_dir("trunc");
  export_small_policy(dir / "p.onnx", 5, 2);
  const std::string bytes = ogmp::read_file(dir / "p.onnx");
  // Every cut fails cleanly: protobuf refuses most, the graph checks catch the rest.
  for (size_t cut : {size_t{0}, size_t{1}, size_t{7}, bytes.size() / 3, bytes.size() / 2,
                     bytes.size() - 9, bytes.size() - 1}) {
    ogmp::test::write_bytes(dir / "cut.onnx", bytes.substr(0, cut));
    INFO("cut at " << cut << " of " << bytes.size());
    CHECK_THROWS_WITH(OnnxPolicy(dir / "cut.onnx"), Contains("cut.onnx"));
  }
  ogmp::test::write_bytes(dir / "text.onnx", "this is not a model\n");
  CHECK_THROWS_WITH(OnnxPolicy(dir / "text.onnx"), Contains("text.onnx"));
  CHECK_THROWS_WITH(OnnxPolicy(dir / "absent.onnx"),
                    Contains("absent.onnx") && Contains("does not exist"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a model whose actions do not have the declared size is refused naming the output",
          "[interop][onnx]") {
  OnnxBuilder b;
  b.input("obs", {1, 2}).output("actions", {1, 3});  // declared 3 actions, computes 2
  b.init("B", {2, 2}, {1, 0, 0, 1});
  OnnxBuilder::attr(b.node("Gemm", {"obs", "B"}, {"actions"}, "fc"), "transB", int64_t{1});
  const auto dir = ogmp::test::unique_temp_dir("outsize");
  ogmp::test::write_bytes(dir / "lie.onnx", b.bytes());
  OnnxPolicy policy(dir / "lie.onnx");
  Eigen::MatrixXf actions;
  CHECK_THROWS_WITH(policy.act(Eigen::MatrixXf::Ones(2, 4), actions),
                    Contains("lie.onnx") && Contains("'actions'"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a tensor declaring a huge shape is refused before anything is allocated",
          "[interop][onnx][bad_input]") {
  // 2^40 x 2^40 elements overflow int64; 2^30 do not, but would take 4 GiB: both are refused
  // from the shape, whatever data follows.
  for (const std::vector<int64_t>& shape :
       {std::vector<int64_t>{int64_t{1} << 40, int64_t{1} << 40}, std::vector<int64_t>{1 << 30}}) {
    OnnxBuilder b;
    b.input("x", {1, 2}).output("y", {1, 2});
    b.init("B", shape, {1, 2});
    b.node("Sub", {"x", "B"}, {"y"}, "sub");
    CHECK_THAT(load_error(b.bytes(), "huge.onnx"),
               Contains("huge.onnx") && Contains("tensor 'B'") && Contains("more than 268435456"));
  }
}

TEST_CASE("a non-finite weight or attribute is refused naming the tensor or node",
          "[interop][onnx][bad_input]") {
  {
    OnnxBuilder b;
    b.input("x", {1, 2}).output("y", {1, 2});
    b.init("B", {2}, {1.0f, std::numeric_limits<float>::quiet_NaN()});
    b.node("Sub", {"x", "B"}, {"y"}, "sub");
    CHECK_THAT(load_error(b.bytes(), "nan.onnx"), Contains("nan.onnx") && Contains("tensor 'B'") &&
                                                      Contains("non-finite") &&
                                                      Contains("element 1"));
  }
  {
    OnnxBuilder b;
    b.input("x", {1, 2}).output("y", {1, 2});
    OnnxBuilder::attr(b.node("Elu", {"x"}, {"y"}, "act"), "alpha",
                      std::numeric_limits<float>::infinity());
    CHECK_THAT(load_error(b.bytes(), "inf.onnx"), Contains("inf.onnx") && Contains("'act'") &&
                                                      Contains("attribute 'alpha'") &&
                                                      Contains("not finite"));
  }
}

TEST_CASE("a directory or a file beyond 2 GiB given as a model is refused before reading",
          "[interop][onnx][bad_input]") {
  const auto dir = ogmp::test::unique_temp_dir("notfile");
  CHECK_THROWS_WITH(OnnxGraph::load(dir), Contains("ONNX model") && Contains("is a directory"));
  // A sparse file: 3 GiB of size, no blocks on disk; refused from its size, not read.
  const auto huge = dir / "huge.onnx";
  ogmp::test::write_bytes(huge, "x");
  std::filesystem::resize_file(huge, uint64_t{3} << 30);
  CHECK_THROWS_WITH(OnnxGraph::load(huge), Contains("huge.onnx") && Contains("3221225472 bytes"));
  std::filesystem::remove_all(dir);
}
