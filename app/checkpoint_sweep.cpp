#include "app/checkpoint_sweep.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "report/svg_plot.hpp"
#include "rl/checkpoint_files.hpp"
#include "rl/controller.hpp"
#include "rl/policy.hpp"
#include "rl/sampled_action_controller.hpp"

namespace fs = std::filesystem;

namespace ogmp::app {
namespace {

// The evaluation JSON's scalar figures, in its own key order.
nlohmann::json scalar_figures(const nlohmann::json& eval) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, value] : eval.items()) {
    const bool figure = key == "mean_return" || key == "mean_length" || key.rfind("avg_", 0) == 0 ||
                        (key.size() > 5 && key.compare(key.size() - 5, 5, "_rate") == 0);
    if (figure && value.is_number()) out[key] = value;
  }
  return out;
}

double figure(const SweepRow& row, const char* key, double otherwise) {
  return row.figures.contains(key) ? row.figures[key].get<double>() : otherwise;
}

}  // namespace

std::vector<SweepCheckpoint> sweep_checkpoints(const fs::path& run_dir, int every,
                                               std::vector<std::string>& skipped) {
  if (every < 1) throw Error("--every must be at least 1 (got " + std::to_string(every) + ")");
  std::vector<SweepCheckpoint> out;
  std::set<long long> iterations;
  for (const auto& [n, file] : rl::iteration_checkpoints(run_dir)) {
    if (n % every != 0) continue;
    out.push_back({n, file});
    iterations.insert(n);
  }
  const fs::path latest = run_dir / "checkpoints" / "latest.ckpt";
  if (fs::is_regular_file(latest)) {
    try {
      const long long n = rl::checkpoint_iteration(latest);
      if (iterations.count(n) == 0) out.push_back({n, latest});
    } catch (const Error& e) {
      skipped.push_back("latest.ckpt: " + std::string(e.what()));
    }
  }
  std::sort(out.begin(), out.end(), [](const SweepCheckpoint& a, const SweepCheckpoint& b) {
    return a.iteration < b.iteration;
  });
  return out;
}

int SweepResult::best() const {
  int best = -1;
  for (int k = 0; k < static_cast<int>(rows.size()); ++k) {
    if (best < 0) {
      best = k;
      continue;
    }
    const SweepRow& a = rows[k];
    const SweepRow& b = rows[best];
    const bool has_success = a.figures.contains("success_rate");
    const double sa = has_success ? figure(a, "success_rate", 0) : figure(a, "mean_return", 0);
    const double sb = has_success ? figure(b, "success_rate", 0) : figure(b, "mean_return", 0);
    const double fa = figure(a, "fall_rate", 0), fb = figure(b, "fall_rate", 0);
    // Later rows have later iterations: ties go to the longer-trained policy.
    if (sa > sb || (sa == sb && fa <= fb)) best = k;
  }
  return best;
}

SweepResult run_checkpoint_sweep(const Config& config, const SweepRequest& request,
                                 const std::function<void(const SweepRow&, size_t, size_t)>& on_row,
                                 const std::function<void(size_t)>& on_start) {
  SweepResult s;
  s.task = config.string("task");
  s.seed = request.eval.seed;
  s.episodes = request.eval.episodes;
  s.sampled_actions = request.sample_actions;
  const std::vector<SweepCheckpoint> files =
      sweep_checkpoints(request.run_dir, request.every, s.skipped);
  if (on_start) on_start(files.size());
  for (const SweepCheckpoint& c : files) {
    std::unique_ptr<rl::Policy> policy;
    try {
      policy = std::make_unique<rl::Policy>(c.file);
    } catch (const Error& e) {
      s.skipped.push_back(c.file.filename().string() + ": " + e.what());
      continue;
    }
    rl::PolicyController means(*policy);
    rl::SampledActionController sampled(means, policy->action_std(), request.eval.seed);
    rl::Controller& controller =
        request.sample_actions ? static_cast<rl::Controller&>(sampled) : means;
    const rl::EvalResult r = run_evaluation(config, controller, request.eval);
    SweepRow row{c.iteration, c.file, scalar_figures(eval_json(r, s.task, s.seed))};
    s.rows.push_back(std::move(row));
    if (on_row) on_row(s.rows.back(), s.rows.size(), files.size());
  }
  if (s.rows.empty()) {
    std::string why = "run '" + request.run_dir.string() + "' has no checkpoint to sweep";
    if (request.every > 1)
      why += " (iter_N.ckpt with N a multiple of " + std::to_string(request.every) +
             ", or latest.ckpt)";
    for (const std::string& k : s.skipped) why += "; " + k;
    throw Error(why);
  }
  return s;
}

nlohmann::json sweep_json(const SweepResult& s) {
  nlohmann::json j;
  j["task"] = s.task;
  j["seed"] = s.seed;
  j["episodes"] = s.episodes;
  if (s.sampled_actions) j["sampled_actions"] = true;
  nlohmann::json rows = nlohmann::json::array();
  for (const SweepRow& r : s.rows) {
    nlohmann::json row = {{"iteration", r.iteration}, {"checkpoint", r.file.string()}};
    for (const auto& [key, value] : r.figures.items()) row[key] = value;
    rows.push_back(row);
  }
  j["checkpoints"] = rows;
  if (const int b = s.best(); b >= 0)
    j["best"] = {{"iteration", s.rows[b].iteration}, {"checkpoint", s.rows[b].file.string()}};
  j["skipped"] = s.skipped;
  return j;
}

std::string sweep_csv(const SweepResult& s) {
  // The figures a reader looks for first, then the rest in the JSON's (alphabetical) order.
  std::vector<std::string> keys;
  for (const char* first : {"success_rate", "fall_rate", "avg_contacts", "mean_return"})
    for (const SweepRow& r : s.rows)
      if (r.figures.contains(first) && std::find(keys.begin(), keys.end(), first) == keys.end())
        keys.push_back(first);
  for (const SweepRow& r : s.rows)
    for (const auto& [key, value] : r.figures.items())
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  std::ostringstream out;
  out << "iteration,checkpoint";
  for (const std::string& k : keys) out << ',' << k;
  out << '\n';
  out.precision(9);
  for (const SweepRow& r : s.rows) {
    out << r.iteration << ',' << r.file.string();
    for (const std::string& k : keys) {
      out << ',';
      if (r.figures.contains(k)) out << r.figures[k].get<double>();
    }
    out << '\n';
  }
  return out.str();
}

std::string sweep_svg(const SweepResult& s, const std::string& title) {
  auto series = [&](const char* key, const char* name, double scale) {
    report::Series out{name, {}, {}};
    for (const SweepRow& r : s.rows) {
      if (!r.figures.contains(key)) continue;
      out.x.push_back(static_cast<double>(r.iteration));
      out.y.push_back(scale * r.figures[key].get<double>());
    }
    return out;
  };
  std::vector<report::LinePanel> panels;
  report::LinePanel rates{"% of episodes", {}};
  for (const auto& [key, name] : {std::pair{"success_rate", "success"},
                                  {"fall_rate", "falls"},
                                  {"reached_detach_rate", "reached detach"}}) {
    report::Series ser = series(key, name, 100.0);
    if (!ser.x.empty()) rates.series.push_back(std::move(ser));
  }
  if (!rates.series.empty()) panels.push_back(std::move(rates));
  panels.push_back({"mean return", {series("mean_return", "mean return", 1.0)}});
  return report::line_plot_svg(title, "iteration", panels);
}

void print_sweep_table(const SweepResult& s) {
  const int b = s.best();
  const bool has_success = !s.rows.empty() && s.rows.front().figures.contains("success_rate");
  const bool has_falls = !s.rows.empty() && s.rows.front().figures.contains("fall_rate");
  const bool has_contacts = !s.rows.empty() && s.rows.front().figures.contains("avg_contacts");
  std::printf("\nCheckpoint sweep of %s: %d episodes each, seed %llu%s\n", s.task.c_str(),
              s.episodes, static_cast<unsigned long long>(s.seed),
              s.sampled_actions ? ", actions sampled as in training" : "");
  std::printf("  %10s", "iteration");
  if (has_success) std::printf(" %9s", "success");
  if (has_falls) std::printf(" %9s", "falls");
  if (has_contacts) std::printf(" %9s", "contacts");
  std::printf(" %12s %12s\n", "mean return", "mean length");
  for (int k = 0; k < static_cast<int>(s.rows.size()); ++k) {
    const SweepRow& r = s.rows[k];
    std::printf("  %10lld", r.iteration);
    if (has_success) std::printf(" %8.1f%%", 100.0 * figure(r, "success_rate", 0));
    if (has_falls) std::printf(" %8.1f%%", 100.0 * figure(r, "fall_rate", 0));
    if (has_contacts) std::printf(" %9.2f", figure(r, "avg_contacts", 0));
    std::printf(" %12.2f %12.1f%s\n", figure(r, "mean_return", 0), figure(r, "mean_length", 0),
                k == b ? "   <- best" : "");
  }
  for (const std::string& k : s.skipped) std::printf("  skipped %s\n", k.c_str());
  if (b >= 0)
    std::printf(
        "Best: iteration %lld (%s). Chosen on seed %llu, report it on a seed not used to "
        "choose it.\n",
        s.rows[b].iteration, s.rows[b].file.string().c_str(),
        static_cast<unsigned long long>(s.seed));
}

}  // namespace ogmp::app
