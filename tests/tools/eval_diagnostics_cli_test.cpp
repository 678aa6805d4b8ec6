// `ogmp eval`'s diagnostics on a committed run: what ended the episodes (always), training's rho
// bounds kept on (--rho-terminations), actions drawn as training draws them (--sample-actions),
// and the ogmp contact solver's counters (--contact-solver ogmp, with and without the contact
// reduction).
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/tools/run_ogmp.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using ogmp::test::read_json;
using ogmp::test::run_ogmp;

namespace {

const std::string kBhKick = ogmp::test::bh_soccer_kick_run();

// The episodes_ended_by counts add up to the episodes evaluated.
int ended_total(const nlohmann::json& j) {
  int total = 0;
  for (const auto& [cause, count] : j["episodes_ended_by"].items()) total += count.get<int>();
  return total;
}

}  // namespace

TEST_CASE("eval says what ended the episodes, with the rho bounds off and kept on",
          "[cli][integration]") {
  const ogmp::test::TempDir tmp("eval_causes");
  const auto off = run_ogmp("eval --run " + kBhKick + " --episodes 2 --threads 1 --json " +
                            (tmp / "off.json").string());
  INFO(off.output);
  REQUIRE(off.status == 0);
  CHECK_THAT(off.output, Contains("reference terminations off"));
  CHECK_THAT(off.output, Contains("episodes ended by"));
  const nlohmann::json a = read_json(tmp / "off.json");
  CHECK(ended_total(a) == 2);
  CHECK_FALSE(a.contains("rho_terminations"));
  // Without the bounds no episode can end on one.
  for (const char* cause :
       {"rho base x+", "rho base x-", "rho base y+", "rho base y-", "rho base z+", "rho base z-"})
    CHECK(a["episodes_ended_by"][cause] == 0);
  CHECK(a["per_episode"][0].contains("end_cause"));
  // The split by final mode adds up to the same counts, and the table prints a column per mode.
  REQUIRE(a.contains("episodes_ended_by_mode"));
  for (const auto& [cause, row] : a["episodes_ended_by_mode"].items()) {
    int sum = 0;
    for (const auto& [mode, count] : row.items()) sum += count.get<int>();
    CHECK(sum == a["episodes_ended_by"][cause].get<int>());
  }
  CHECK_THAT(off.output, Contains("in manipulate"));
  CHECK_THAT(off.output, Contains("median step"));
  CHECK_FALSE(a.contains("ogmp_contact_solver"));  // Bullet's solver: no counters
  // How often each actuator was at its torque limit: every joint, a share of the steps.
  REQUIRE(a.contains("joint_at_limit_share"));
  REQUIRE(a.contains("joint_chatter"));
  CHECK(a["joint_chatter"].size() == 12);
  CHECK(a["joint_at_limit_share"].size() == 12);
  for (const auto& [joint, share] : a["joint_at_limit_share"].items()) {
    INFO(joint);
    CHECK(share.get<double>() >= 0.0);
    CHECK(share.get<double>() <= 1.0);
  }

  const auto on =
      run_ogmp("eval --run " + kBhKick + " --episodes 2 --threads 1 --rho-terminations --json " +
               (tmp / "on.json").string());
  INFO(on.output);
  REQUIRE(on.status == 0);
  CHECK_THAT(on.output, Contains("reference terminations on, as in training"));
  const nlohmann::json b = read_json(tmp / "on.json");
  CHECK(b["rho_terminations"] == true);
  CHECK(ended_total(b) == 2);
}

TEST_CASE("eval --sample-actions runs episodes as training does, for a run's policy only",
          "[cli][integration]") {
  const ogmp::test::TempDir tmp("eval_sampled");
  const auto mean = run_ogmp("eval --run " + kBhKick + " --episodes 2 --threads 1 --json " +
                             (tmp / "mean.json").string());
  REQUIRE(mean.status == 0);
  const auto sampled =
      run_ogmp("eval --run " + kBhKick +
               " --episodes 2 --threads 1 --rho-terminations --sample-actions --json " +
               (tmp / "sampled.json").string());
  INFO(sampled.output);
  REQUIRE(sampled.status == 0);
  CHECK_THAT(sampled.output,
             Contains("reference terminations on, as in training; actions sampled as in training"));
  const nlohmann::json a = read_json(tmp / "mean.json"), b = read_json(tmp / "sampled.json");
  CHECK_FALSE(a.contains("sampled_actions"));
  CHECK(b["sampled_actions"] == true);
  CHECK(ended_total(b) == 2);
  // The noise changes the episodes: their returns differ from the deterministic ones.
  CHECK(a["per_episode"][0]["return"] != b["per_episode"][0]["return"]);
  // Again with the same seed: the same episodes.
  REQUIRE(run_ogmp("eval --run " + kBhKick +
                   " --episodes 2 --threads 2 --rho-terminations --sample-actions --json " +
                   (tmp / "again.json").string())
              .status == 0);
  CHECK(read_json(tmp / "again.json")["per_episode"] == b["per_episode"]);

  ogmp::test::check_fails_with(
      "eval --run " + ogmp::test::committed_run("multi-policy-soccer-kick-berkeley_humanoid") +
          " --episodes 1 --sample-actions",
      {"--sample-actions", "single policy"});
  ogmp::test::check_fails_with("eval --policy x.onnx --task soccer-kick --sample-actions",
                               {"--sample-actions", "ONNX"});
}

TEST_CASE("eval on the ogmp contact solver reports its counters", "[cli][integration]") {
  const ogmp::test::TempDir tmp("eval_counters");
  for (const std::string reduction : {"", " --contact-reduction"}) {
    const fs::path json = tmp / ("eval" + std::to_string(reduction.size()) + ".json");
    const auto r =
        run_ogmp("eval --run " + kBhKick + " --episodes 1 --threads 1 --contact-solver ogmp" +
                 reduction + " --json " + json.string());
    INFO(r.output);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.output, Contains("ogmp contact solver:"));
    const nlohmann::json c = read_json(json)["ogmp_contact_solver"];
    CHECK(c["solves"].get<long long>() > 0);
    CHECK(c["points_solved"].get<long long>() > 0);
    if (reduction.empty()) CHECK(c["points_reduced"] == 0);  // nothing is left out without it
    CHECK(c["points_reduced"].get<long long>() >= 0);
    CHECK(c["pgs_residual_mean_m_per_s"].get<double>() >= 0.0);
    CHECK(c["pgs_residual_mean_m_per_s"].get<double>() <=
          c["pgs_residual_max_m_per_s"].get<double>());
  }
}
