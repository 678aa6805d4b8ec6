// Export -> read back: the graph Isaac Lab's convention asks for (names, shapes, opset 11),
// onnx.checker's verdict, and bitwise the same actions and memory as rl's inference policy over
// an observation sequence with episode resets.
#include <catch2/catch.hpp>
#include <random>

#include "common/files.hpp"
#include "interop/onnx_policy.hpp"
#include "interop/policy_export.hpp"
#include "rl/policy.hpp"
#include "tests/interop/onnx_builder.hpp"

using namespace ogmp::interop;
using ogmp::rl::MemoryKind;

namespace {

ogmp::rl::ActorCriticSpec small_spec(MemoryKind memory) {
  ogmp::rl::ActorCriticSpec s;
  s.obs_dim = 7;
  s.action_dim = 3;
  s.actor_hidden = {20, 12};
  s.critic_hidden = {8};
  s.memory = memory;
  s.memory_hidden = 16;
  s.init_noise_std = 1.0f;
  return s;
}

// A normaliser with statistics of its own (not the identity), from random batches.
ogmp::rl::Normalizer trained_normalizer(int dim, uint32_t seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<float> n(0.0f, 1.0f);
  ogmp::rl::Normalizer norm(dim);
  for (int b = 0; b < 3; ++b) {
    Eigen::MatrixXf batch(dim, 50);
    for (Eigen::Index i = 0; i < batch.size(); ++i)
      batch.data()[i] =
          0.3f * static_cast<float>(i % dim) + (1.0f + static_cast<float>(i % 3)) * n(gen);
    norm.update(batch);
  }
  return norm;
}

bool same_bits(const Eigen::MatrixXf& a, const Eigen::MatrixXf& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * a.size()) == 0;
}

// Steps both policies over `steps` observation batches for `envs` envs (around the normaliser's
// statistics), ending some episodes on the way, and requires the same bits throughout.
void check_same_bits(ogmp::rl::Policy& reference, OnnxPolicy& onnx,
                     const ogmp::rl::Normalizer& norm, int envs, int steps, uint32_t seed) {
  const int o = reference.spec().obs_dim, h = reference.spec().memory_hidden;
  std::mt19937 gen(seed);
  std::normal_distribution<float> n(0.0f, 1.0f);
  std::bernoulli_distribution done(0.1);
  reference.reset_all();
  onnx.reset_all();
  Eigen::MatrixXf obs(o, envs), a_ref, a_onnx;
  ogmp::rl::Mask dones(envs);
  int resets = 0;
  for (int t = 0; t < steps; ++t) {
    for (int e = 0; e < envs; ++e) {
      for (int i = 0; i < o; ++i)
        obs(i, e) = static_cast<float>(norm.mean()[i] + std::sqrt(norm.var()[i]) * 1.5 * n(gen));
    }
    reference.act(obs, a_ref);
    onnx.act(obs, a_onnx);
    INFO("step " << t << ", " << envs << " envs");
    REQUIRE(same_bits(a_ref, a_onnx));
    if (reference.spec().memory != MemoryKind::kNone) {
      const Eigen::MatrixXf& s = reference.memory_state();
      REQUIRE(same_bits(s.topRows(h), onnx.h_state()));
      if (reference.spec().memory == MemoryKind::kLstm)
        REQUIRE(same_bits(s.bottomRows(h), onnx.c_state()));
    }
    // Random episode ends, and env 0's every 11 steps so that even one env sees some.
    for (int e = 0; e < envs; ++e)
      resets += dones[e] = done(gen) || (e == 0 && t % 11 == 10) ? 1 : 0;
    reference.reset(dones);
    onnx.reset(dones);
  }
  CHECK(resets > 0);
}

}  // namespace

TEST_CASE("an exported policy has Isaac Lab's names, shapes and opset", "[interop][export]") {
  const auto dir = ogmp::test::unique_temp_dir("names");
  for (MemoryKind memory : {MemoryKind::kLstm, MemoryKind::kGru, MemoryKind::kNone}) {
    const ogmp::rl::ActorCriticSpec spec = small_spec(memory);
    const ogmp::rl::ActorCritic model(spec, 3);
    const std::filesystem::path file = dir / (ogmp::rl::memory_kind_name(memory) + ".onnx");
    ogmp::test::write_bytes(file, export_onnx(model, trained_normalizer(spec.obs_dim, 1)));
    const OnnxGraph g = OnnxGraph::load(file);
    INFO(file);
    CHECK(g.opset() == 11);
    std::vector<std::string> in, out;
    for (const auto& v : g.inputs()) in.push_back(v.name);
    for (const auto& v : g.outputs()) out.push_back(v.name);
    const std::vector<int64_t> state{1, 1, 16};
    CHECK(g.input("obs")->shape == std::vector<int64_t>{1, 7});
    CHECK(g.output("actions")->shape == std::vector<int64_t>{1, 3});
    const std::vector<std::string> body{"Gemm", "Elu", "Gemm", "Elu", "Gemm"};
    std::vector<std::string> ops{"Sub", "Div"};
    if (memory == MemoryKind::kLstm) {
      CHECK(in == std::vector<std::string>{"obs", "h_in", "c_in"});
      CHECK(out == std::vector<std::string>{"actions", "h_out", "c_out"});
      for (const char* s : {"h_in", "c_in"}) CHECK(g.input(s)->shape == state);
      for (const char* s : {"h_out", "c_out"}) CHECK(g.output(s)->shape == state);
      ops.insert(ops.end(), {"Unsqueeze", "LSTM", "Squeeze"});
    } else if (memory == MemoryKind::kGru) {
      CHECK(in == std::vector<std::string>{"obs", "h_in"});
      CHECK(out == std::vector<std::string>{"actions", "h_out"});
      CHECK(g.input("h_in")->shape == state);
      CHECK(g.output("h_out")->shape == state);
      ops.insert(ops.end(), {"Unsqueeze", "GRU", "Squeeze"});
    } else {
      CHECK(in == std::vector<std::string>{"obs"});
      CHECK(out == std::vector<std::string>{"actions"});
    }
    ops.insert(ops.end(), body.begin(), body.end());
    CHECK(g.op_types() == ops);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("exported policies pass onnx.checker (python3-onnx)", "[interop][export]") {
  const std::string py = ogmp::test::python_with_onnx();
  if (py.empty()) {
    WARN(
        "SKIPPED: no python3 with the onnx module (Debian package python3-onnx); onnx.checker not "
        "run");
    return;
  }
  const auto dir = ogmp::test::unique_temp_dir("checker");
  for (MemoryKind memory : {MemoryKind::kLstm, MemoryKind::kGru, MemoryKind::kNone}) {
    const ogmp::rl::ActorCriticSpec spec = small_spec(memory);
    const std::filesystem::path file = dir / (ogmp::rl::memory_kind_name(memory) + ".onnx");
    ogmp::test::write_bytes(
        file, export_onnx(ogmp::rl::ActorCritic(spec, 5), trained_normalizer(spec.obs_dim, 2)));
    // The checker, plus the names, shapes and opset as onnx itself reads them.
    const std::string script =
        "import onnx, sys\n"
        "m = onnx.load(sys.argv[1])\n"
        "onnx.checker.check_model(m, full_check=True)\n"
        "dims = lambda v: [d.dim_value for d in v.type.tensor_type.shape.dim]\n"
        "print('opset', [o.version for o in m.opset_import if o.domain == ''][0])\n"
        "for v in m.graph.input: print('in', v.name, dims(v))\n"
        "for v in m.graph.output: print('out', v.name, dims(v))\n";
    ogmp::write_file_atomic(dir / "check.py", script);
    const auto [status, output] =
        ogmp::test::shell(py + " " + (dir / "check.py").string() + " " + file.string());
    INFO(output);
    REQUIRE(status == 0);
    CHECK_THAT(output, Catch::Matchers::Contains("opset 11") &&
                           Catch::Matchers::Contains("in obs [1, 7]") &&
                           Catch::Matchers::Contains("out actions [1, 3]"));
    if (memory == MemoryKind::kLstm) {
      CHECK_THAT(output,
                 Catch::Matchers::Contains("in h_in [1, 1, 16]\nin c_in [1, 1, 16]") &&
                     Catch::Matchers::Contains("out h_out [1, 1, 16]\nout c_out [1, 1, 16]"));
    }
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("the ONNX evaluator reproduces rl's inference policy bit for bit, resets included",
          "[interop][export]") {
  const auto dir = ogmp::test::unique_temp_dir("bits");
  for (MemoryKind memory : {MemoryKind::kLstm, MemoryKind::kGru, MemoryKind::kNone}) {
    const ogmp::rl::ActorCriticSpec spec = small_spec(memory);
    const ogmp::rl::ActorCritic model(spec, 11);
    const ogmp::rl::Normalizer norm = trained_normalizer(spec.obs_dim, 4);
    const std::filesystem::path file = dir / "p.onnx";
    ogmp::test::write_bytes(file, export_onnx(model, norm));
    ogmp::rl::Policy reference(spec, model.params().values(), norm);
    OnnxPolicy onnx(file);
    INFO(ogmp::rl::memory_kind_name(memory));
    // 1 env (matrix-vector products), 5, and 300 (two chunks of rl's 256-env split).
    for (int envs : {1, 5, 300}) check_same_bits(reference, onnx, norm, envs, 30, 7 + envs);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("the committed Berkeley Humanoid soccer-kick policy survives export bit for bit",
          "[interop][export]") {
  const std::filesystem::path ckpt =
      std::filesystem::path(OGMP_SOURCE_DIR) /
      "results/soccer-kick-berkeley_humanoid-offset-free-ball/checkpoints/latest.ckpt";
  if (!std::filesystem::exists(ckpt)) {
    WARN("SKIPPED: " << ckpt << " is not in this checkout");
    return;
  }
  const auto dir = ogmp::test::unique_temp_dir("kick");
  export_checkpoint_onnx(ckpt, dir / "policy.onnx");
  ogmp::rl::Policy reference(ckpt);
  OnnxPolicy onnx(dir / "policy.onnx");
  CHECK(onnx.obs_dim() == 41);
  CHECK(onnx.action_dim() == 12);
  CHECK(onnx.hidden() == 128);
  ogmp::rl::Normalizer norm(41);
  {
    const ogmp::rl::Checkpoint ck = ogmp::rl::Checkpoint::read(ckpt);
    ogmp::rl::ActorCritic model(ogmp::rl::read_policy_spec(ck), 0);
    ogmp::rl::read_policy_sections(ck, model, norm);
  }
  for (int envs : {1, 20}) check_same_bits(reference, onnx, norm, envs, 40, 100 + envs);
  std::filesystem::remove_all(dir);
}
