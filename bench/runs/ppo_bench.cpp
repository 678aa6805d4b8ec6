#include "bench/runs/ppo_bench.hpp"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/learner_settings.hpp"
#include "bench/runs/bench_table.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/rng.hpp"
#include "rl/onednn_gemm.hpp"
#include "rl/runner.hpp"
#include "tasks/task_factory.hpp"

namespace ogmp::bench {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Random observations and rewards, each env from its own stream; episodes end at random.
class SyntheticEnv final : public rl::VecEnv {
 public:
  SyntheticEnv(int envs, int obs, int actions, int episode_steps)
      : done_probability_(1.0f / static_cast<float>(episode_steps)) {
    spec_.num_envs = envs;
    spec_.obs_dim = obs;
    spec_.action_dim = actions;
    spec_.max_episode_steps = episode_steps;
    spec_.reward_terms = {"synthetic"};
    batch_.obs.resize(obs, envs);
    batch_.reward.resize(envs);
    batch_.reward_terms.resize(1, envs);
    batch_.terminated = rl::Mask::Zero(envs);
    batch_.truncated = rl::Mask::Zero(envs);
    batch_.mode_from = batch_.mode_to = batch_.mode = Eigen::ArrayXi::Zero(envs);
    batch_.episode_metrics.resize(0, envs);
  }
  const rl::EnvSpec& spec() const override { return spec_; }
  void reset(uint64_t seed) override {
    rng_.clear();
    for (int e = 0; e < spec_.num_envs; ++e)
      rng_.push_back(Rng::stream(seed, StreamFamily::kEnvReset, static_cast<uint64_t>(e)));
    fill(false);
  }
  void step(const Eigen::MatrixXf&) override { fill(true); }
  const rl::StepBatch& batch() const override { return batch_; }
  void set_evaluation(bool) override {}
  std::string save_state() const override { return {}; }
  std::string load_state(std::string_view) override { return {}; }

 private:
  void fill(bool dones) {
    tbb::parallel_for(tbb::blocked_range<int>(0, spec_.num_envs, 256),
                      [&](const tbb::blocked_range<int>& r) {
                        for (int e = r.begin(); e < r.end(); ++e) {
                          Rng& rng = rng_[static_cast<size_t>(e)];
                          for (int i = 0; i < spec_.obs_dim; ++i) batch_.obs(i, e) = rng.normal();
                          batch_.reward[e] = batch_.reward_terms(0, e) = 0.1f * rng.normal();
                          batch_.terminated[e] = dones && rng.uniform() < done_probability_;
                        }
                      });
  }
  rl::EnvSpec spec_;
  rl::StepBatch batch_;
  std::vector<Rng> rng_;
  float done_probability_;
};

// GEMM FLOPs (2 per multiply-add) of one sample through one network in one epoch of the update:
// forward, then backward (weight gradients of every layer, input gradients of every layer but
// the memory's input projection, whose input is the observation). Elementwise work (gates,
// ELU, losses) is not counted: it is a few percent and counting it would flatter the figure.
double update_flops_per_sample(const rl::ActorCriticSpec& s, const std::vector<int>& hidden,
                               int out) {
  const double gates =
      s.memory == rl::MemoryKind::kLstm ? 4.0 * s.memory_hidden : 3.0 * s.memory_hidden;
  const double input_proj = 2.0 * gates * s.obs_dim, recurrent = 2.0 * gates * s.memory_hidden;
  double mlp = 0;
  int in = s.memory_hidden;
  for (int h : hidden) {
    mlp += 2.0 * in * h;
    in = h;
  }
  mlp += 2.0 * in * out;
  const double forward = input_proj + recurrent + mlp;
  const double backward = input_proj + 2.0 * recurrent + 2.0 * mlp;
  return forward + backward;
}

// Aggregate sgemm rate with every thread multiplying its own 200x128 * 128x4096.
double gemm_peak_gflops(int threads) {
  struct Job {
    Eigen::MatrixXf a, b, c;
  };
  std::vector<Job> jobs(static_cast<size_t>(threads));
  for (auto& j : jobs) {
    j.a = Eigen::MatrixXf::Random(200, 128);
    j.b = Eigen::MatrixXf::Random(128, 4096);
    j.c.resize(200, 4096);
  }
  constexpr int kReps = 8;
  double best = 1e300;
  for (int round = 0; round < 5; ++round) {
    const auto t0 = std::chrono::steady_clock::now();
    tbb::parallel_for(
        tbb::blocked_range<int>(0, threads, 1),
        [&](const tbb::blocked_range<int>& r) {
          for (int k = r.begin(); k < r.end(); ++k) {
            Job& j = jobs[static_cast<size_t>(k)];
            for (int rep = 0; rep < kReps; ++rep) j.c.noalias() = j.a * j.b;
          }
        },
        tbb::simple_partitioner());
    best = std::min(best, seconds_since(t0));
  }
  return 2.0 * 200 * 128 * 4096 * kReps * threads / best / 1e9;
}

std::filesystem::path peer_script(const PpoBenchOptions& f) {
  const std::filesystem::path script =
      f.peer_script.empty() ? asset_dir().parent_path() / "bench" / "peers" / "ppo_torch.py"
                            : std::filesystem::path(f.peer_script);
  if (!std::filesystem::exists(script))
    throw Error("bench ppo --peer: peer script '" + script.string() + "' not found");
  return script;
}

nlohmann::json run_peer(const PpoBenchOptions& f, int threads) {
  const std::filesystem::path script = peer_script(f);
  const auto out = std::filesystem::temp_directory_path() /
                   ("ogmp_ppo_peer_" + std::to_string(::getpid()) + ".json");
  // docs/performance.md, "rsl_rl and PyTorch on this machine": Debian's torch.set_num_threads does
  // not reach OpenBLAS; K torch threads over 1 BLAS thread was the fastest setting on these
  // machines. OMP_WAIT_POLICY=PASSIVE: on a shared machine spinning OpenMP workers made torch's
  // 2-thread update ~20x slower.
  const std::string cmd =
      "OPENBLAS_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=" + std::to_string(threads) +
      " " + f.peer_python + " '" + script.string() + "' --envs " + std::to_string(f.envs) +
      " --steps " + std::to_string(f.steps) + " --obs " + std::to_string(f.obs) + " --actions " +
      std::to_string(f.actions) + " --threads " + std::to_string(threads) + " --memory " +
      f.memory + " --hidden " + std::to_string(f.hidden) + " --epochs " + std::to_string(f.epochs) +
      " --minibatches " + std::to_string(f.minibatches) + " --episode-steps " +
      std::to_string(f.episode_steps) + " --rounds " + std::to_string(f.rounds) + " --json '" +
      out.string() + "'";
  std::fprintf(stderr, "bench ppo: running the PyTorch peer: %s\n", cmd.c_str());
  if (std::system(cmd.c_str()) != 0) {
    throw Error(
        "bench ppo --peer: the peer failed (needs python3-torch; see bench/peers/README.md)");
  }
  nlohmann::json j = nlohmann::json::parse(read_file(out));
  std::filesystem::remove(out);
  return j;
}

struct Variant {
  std::string name;
  rl::LearnerProducts products;
};

Variant variant_from_name(const std::string& name) {
  if (name == "eigen") return {name, {}};
  if (name == "onednn-fp32") return {name, {rl::GemmBackend::kOnednn, rl::Precision::kFp32}};
  if (name == "onednn-bf16") return {name, {rl::GemmBackend::kOnednn, rl::Precision::kBf16}};
  throw Error("bench ppo: unknown --products entry '" + name +
              "' (expected eigen, onednn-fp32 or onednn-bf16)");
}

std::vector<Variant> variants_from(const std::string& list) {
  std::vector<Variant> out;
  if (list.empty()) {
    out.push_back(variant_from_name("eigen"));
    if (rl::onednn_built()) out.push_back(variant_from_name("onednn-fp32"));
    if (rl::onednn_built() && rl::onednn_native_bf16())
      out.push_back(variant_from_name("onednn-bf16"));
    return out;
  }
  size_t begin = 0;
  while (begin <= list.size()) {
    const size_t end = std::min(list.find(',', begin), list.size());
    out.push_back(variant_from_name(list.substr(begin, end - begin)));
    begin = end + 1;
  }
  return out;
}

// The options with every unset network and PPO size taken from the task's TOML.
PpoBenchOptions with_task_values(PpoBenchOptions f, const Config& task) {
  if (f.memory.empty()) f.memory = task.string("policy.memory");
  if (f.hidden == 0) f.hidden = static_cast<int>(task.integer("policy.memory_hidden"));
  if (f.epochs == 0) f.epochs = static_cast<int>(task.integer("ppo.num_learning_epochs"));
  if (f.minibatches == 0) f.minibatches = static_cast<int>(task.integer("ppo.num_mini_batches"));
  return f;
}

}  // namespace

nlohmann::json run_ppo_bench(const PpoBenchOptions& options) {
  // The loco-manipulation tasks' learner settings, as `ogmp train` reads them
  // (assets/tasks/loco_manipulation.toml), at this benchmark's sizes.
  const Config task = tasks::load_task_config("soccer-kick");
  const PpoBenchOptions f = with_task_values(options, task);
  if (f.envs < 1 || f.steps < 1 || f.obs < 1 || f.actions < 1 || f.rounds < 1 || f.epochs < 1 ||
      f.minibatches < 1 || f.chunk_envs < 1 || f.episode_steps < 1 || f.hidden < 1) {
    throw Error(
        "bench ppo: --envs, --steps, --obs, --actions, --hidden, --epochs, --minibatches, "
        "--chunk-envs, "
        "--episode-steps and --rounds must be positive");
  }
  if (f.envs < f.minibatches)
    throw Error("bench ppo: --envs must be at least --minibatches (minibatches are whole envs)");
  const std::vector<Variant> variants = variants_from(f.products);
  if (f.peer) peer_script(f);  // fail before the minutes of our own run
  const int threads = f.threads > 0 ? f.threads : tbb::info::default_concurrency();
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                  static_cast<size_t>(threads));

  rl::ActorCriticSpec spec = app::policy_spec_from(task, f.obs, f.actions);
  spec.memory = rl::memory_kind_from_name(f.memory);
  if (spec.memory == rl::MemoryKind::kNone) throw Error("bench ppo: --memory must be lstm or gru");
  spec.memory_hidden = f.hidden;
  rl::PpoConfig ppo = app::ppo_config_from(task);
  ppo.num_learning_epochs = f.epochs;
  ppo.num_mini_batches = f.minibatches;
  ppo.chunk_size = f.chunk_envs * f.steps;
  rl::RunnerConfig rc = app::runner_config_from(task);
  rc.steps_per_env = f.steps;

  // One runner per variant, each on its own synthetic env with the same seed; the rounds run
  // them one after another so that every ratio compares iterations taken under the same load
  // (these machines are shared).
  std::vector<std::unique_ptr<SyntheticEnv>> envs;
  std::vector<std::unique_ptr<rl::Runner>> runners;
  for (const Variant& v : variants) {
    spec.products = v.products;
    envs.push_back(std::make_unique<SyntheticEnv>(f.envs, f.obs, f.actions, f.episode_steps));
    runners.push_back(std::make_unique<rl::Runner>(*envs.back(), spec, ppo, rc));
  }
  spec.products = variants.front().products;
  // The GEMM peak is measured next to every timed iteration, so that the fraction compares
  // two figures taken under the same load.
  const size_t nv = variants.size();
  std::vector<std::vector<double>> learn_v(nv), infer_v(nv);
  std::vector<double> peaks;
  for (int r = 0; r <= f.rounds; ++r) {
    std::fprintf(stderr, "bench ppo: iteration %d/%d%s\n", r + 1, f.rounds + 1,
                 r == 0 ? " (warm-up)" : "");
    if (r > 0) peaks.push_back(gemm_peak_gflops(threads));
    for (size_t k = 0; k < nv; ++k) {
      const rl::IterationLog log = runners[k]->iterate();
      if (r == 0) continue;
      learn_v[k].push_back(log.seconds_learner);
      infer_v[k].push_back(log.seconds_inference);
    }
  }
  const std::vector<double>& learn = learn_v.front();
  const std::vector<double>& infer = infer_v.front();
  const double samples = static_cast<double>(f.envs) * f.steps;
  const double used = static_cast<double>(f.envs / f.minibatches) * f.minibatches *
                      f.steps;  // remainder envs left out
  const double flops = f.epochs * used *
                       (update_flops_per_sample(spec, spec.actor_hidden, f.actions) +
                        update_flops_per_sample(spec, spec.critic_hidden, 1));
  const double t_learn = median(learn), t_infer = median(infer), peak = median(peaks);
  std::vector<double> fractions;
  for (size_t r = 0; r < learn.size(); ++r) fractions.push_back(flops / learn[r] / 1e9 / peaks[r]);
  const double fraction = median(fractions);
  nlohmann::json j;
  j["envs"] = f.envs;
  j["steps"] = f.steps;
  j["obs"] = f.obs;
  j["actions"] = f.actions;
  j["threads"] = threads;
  j["memory"] = f.memory;
  j["memory_hidden"] = f.hidden;
  j["mlp_hidden"] = spec.actor_hidden;
  j["epochs"] = f.epochs;
  j["minibatches"] = f.minibatches;
  j["chunk_envs"] = f.chunk_envs;
  j["episode_steps"] = f.episode_steps;
  j["rounds"] = f.rounds;
  j["update_seconds_median"] = t_learn;
  j["update_seconds_min"] = *std::min_element(learn.begin(), learn.end());
  j["update_samples_per_s"] = samples / t_learn;
  j["update_gflop"] = flops / 1e9;
  j["gflops"] = flops / t_learn / 1e9;
  j["gemm_peak_gflops"] = peak;
  j["fraction_of_peak"] = fraction;  // median over rounds of (update GFLOP/s / that round's peak)
  j["update_seconds_all"] = learn;
  j["gemm_peak_gflops_all"] = peaks;
  j["inference_seconds_median"] = t_infer;
  j["inference_samples_per_s"] = samples / t_infer;
  j["products"] = variants.front().name;

  // Every variant against the first, as medians over rounds of the per-round ratio.
  nlohmann::json all = nlohmann::json::array();
  for (size_t k = 0; k < nv; ++k) {
    std::vector<double> up, inf;
    for (size_t r = 0; r < learn.size(); ++r) {
      up.push_back(learn[r] / learn_v[k][r]);
      inf.push_back(infer[r] / infer_v[k][r]);
    }
    nlohmann::json v;
    v["name"] = variants[k].name;
    v["update_seconds_median"] = median(learn_v[k]);
    v["inference_seconds_median"] = median(infer_v[k]);
    v["update_seconds_all"] = learn_v[k];
    v["inference_seconds_all"] = infer_v[k];
    v["update_speedup"] = median(up);  // over the first variant, same rounds
    v["inference_speedup"] = median(inf);
    all.push_back(v);
  }
  j["variants"] = all;
  if (rl::onednn_built()) {
    nlohmann::json o;
    o["version"] = rl::onednn_version();
    o["isa"] = rl::onednn_isa_name();
    o["native_bf16"] = rl::onednn_native_bf16();
    // The implementation picked for the MLP's first layer over one update chunk.
    const Eigen::Index cols = static_cast<Eigen::Index>(f.chunk_envs) * f.steps;
    o["impl_shape"] = "200x" + std::to_string(f.hidden) + " * " + std::to_string(f.hidden) + "x" +
                      std::to_string(cols);
    o["impl_fp32"] = rl::onednn_impl_info(rl::Precision::kFp32, 200, f.hidden, cols);
    if (rl::onednn_native_bf16())
      o["impl_bf16"] = rl::onednn_impl_info(rl::Precision::kBf16, 200, f.hidden, cols);
    j["onednn"] = o;
  }

  if (f.peer) {
    const nlohmann::json peer = run_peer(f, threads);
    j["peer"] = peer;
    j["peer_update_ratio"] = samples / t_learn / peer.at("update_samples_per_s").get<double>();
    j["peer_inference_ratio"] =
        samples / t_infer / peer.at("inference_samples_per_s").get<double>();
    // A variant against the peer: the first variant's ratio times the variant's per-round
    // speed-up over it, so that the peer figures agree with the speed-ups taken under the same
    // load (the peer runs after our rounds, in its own process).
    for (auto& v : j["variants"]) {
      v["peer_update_ratio"] =
          j["peer_update_ratio"].get<double>() * v.at("update_speedup").get<double>();
    }
  }
  return j;
}

void print_ppo_bench(const nlohmann::json& j) {
  const double samples = j.at("envs").get<double>() * j.at("steps").get<double>();
  const double t_learn = j.at("update_seconds_median"), t_infer = j.at("inference_seconds_median");
  std::string mlp;
  for (const auto& n : j.at("mlp_hidden")) mlp += (mlp.empty() ? "" : ", ") + n.dump();
  char title[256];
  std::snprintf(title, sizeof title,
                "ogmp bench ppo: %s-%d + MLP [%s], %d envs x %d steps, obs %d, actions %d, %d "
                "threads, %d epochs x %d minibatches, median of %d",
                j.at("memory").get<std::string>().c_str(), j.at("memory_hidden").get<int>(),
                mlp.c_str(), j.at("envs").get<int>(), j.at("steps").get<int>(),
                j.at("obs").get<int>(), j.at("actions").get<int>(), j.at("threads").get<int>(),
                j.at("epochs").get<int>(), j.at("minibatches").get<int>(),
                j.at("rounds").get<int>());
  BenchTable table(title);
  table.row("update", fixed(t_learn, 3) + " s", fixed(samples / t_learn, 0) + " samples/s")
      .row("update GFLOP/s", fixed(j.at("gflops"), 1),
           cat("(", fixed(j.at("update_gflop"), 1), " GFLOP per update, GEMM FLOPs only)"))
      .row("Eigen sgemm peak", fixed(j.at("gemm_peak_gflops"), 1),
           cat("(200x128 * 128x4096 on ", std::to_string(j.at("threads").get<int>()), " threads)"))
      .row("fraction of peak", fixed(j.at("fraction_of_peak"), 3),
           "target >= 0.5 (median over rounds)")
      .row("rollout inference", fixed(t_infer, 3) + " s",
           fixed(samples / t_infer, 0) + " samples/s");
  if (j.contains("onednn")) {
    const nlohmann::json& o = j["onednn"];
    table.line(cat("oneDNN ", o.at("version").get<std::string>(), ", ISA ",
                   o.at("isa").get<std::string>(),
                   " (bf16 dot products: ", o.at("native_bf16").get<bool>() ? "yes" : "no", ")"));
    table.line(cat("oneDNN impl (", o.at("impl_shape").get<std::string>(), "): fp32 ",
                   o.at("impl_fp32").get<std::string>(),
                   o.contains("impl_bf16") ? ", bf16 " + o["impl_bf16"].get<std::string>() : ""));
  }
  if (j.contains("variants") && j["variants"].size() > 1) {
    table.line(
        cat("products in the same rounds (x: over ", j.at("products").get<std::string>(), ")"));
    for (const auto& v : j["variants"]) {
      std::string rounds;
      for (const auto& t : v.at("update_seconds_all"))
        rounds += (rounds.empty() ? "" : ", ") + fixed(t, 2);
      table.row(cat("  ", v.at("name").get<std::string>()),
                fixed(v.at("update_seconds_median"), 3) + " s update",
                cat(fixed(v.at("inference_seconds_median"), 3), " s inference, update ",
                    fixed(v.at("update_speedup"), 2), "x, inference ",
                    fixed(v.at("inference_speedup"), 2), "x (update rounds: ", rounds, " s)"));
    }
  }
  if (j.contains("peer")) {
    const nlohmann::json& peer = j["peer"];
    table
        .line(cat("PyTorch ", peer.value("torch_version", "?"), " (BLAS: ", peer.value("blas", "?"),
                  ", torch threads ", std::to_string(peer.value("torch_threads", 0)),
                  ", BLAS threads ", peer.value("blas_threads", "?"), ")"))
        .row("peer update", fixed(peer.at("update_seconds_median"), 3) + " s",
             fixed(peer.at("update_samples_per_s"), 0) + " samples/s")
        .row("peer rollout inference", fixed(peer.at("inference_seconds_median"), 3) + " s",
             fixed(peer.at("inference_samples_per_s"), 0) + " samples/s")
        .row("ours / peer: update", fixed(j["peer_update_ratio"], 2) + "x", "target >= 2")
        .row("ours / peer: inference", fixed(j["peer_inference_ratio"], 2) + "x");
    for (const auto& v : j["variants"]) {
      const std::string name = v.at("name").get<std::string>();
      table.row(cat("ours / peer: update, ", name), fixed(v.at("peer_update_ratio"), 2) + "x",
                name == "onednn-bf16"   ? "target >= 5 (bf16-capable CPU)"
                : name == "onednn-fp32" ? "target >= 2.5"
                                        : "");
    }
  }
  table.print();
}

}  // namespace ogmp::bench
