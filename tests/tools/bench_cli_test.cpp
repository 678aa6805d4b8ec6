// `ogmp bench ...` as a user runs it: every bench verb at tiny sizes writes the JSON it
// promises, with each compared figure a finite ratio measured in the same run; bad input is
// named. (Timings are never asserted: only that they were measured and are consistent.)
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_ogmp.hpp"

using Catch::Matchers::Contains;
using nlohmann::json;
using ogmp::test::check_fails_with;
using ogmp::test::read_json;
using ogmp::test::Result;
using ogmp::test::run_ogmp;
using ogmp::test::scratch;

namespace {

bool positive_finite(const json& v) {
  return v.is_number() && std::isfinite(v.get<double>()) && v.get<double>() > 0;
}

}  // namespace

#ifdef OGMP_HAVE_ENGINE
TEST_CASE("ogmp bench all writes every section, each ratio measured in the run",
          "[cli][bench][integration]") {
  const auto out = scratch("bench_all.json");
  const Result r =
      run_ogmp("bench all --json " + out.string() +
               " --robots hector_v1 berkeley_humanoid --threads 2 --engine-envs 8 --engine-steps 3"
               " --task-envs 8 --task-steps 6 --ppo-envs 16 --mujoco-envs 4 --mujoco-steps 3"
               " --e2e-envs 16 --e2e-iterations 2");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const json j = read_json(out);
  CHECK(j.at("threads") == 2);

  // Engine: one entry per robot, our pool against the bare Bullet loop and 2 threads against 1.
  REQUIRE(j.at("engine").size() == 2);
  CHECK(j["engine"][0].at("robot") == "hector_v1");
  CHECK(j["engine"][1].at("robot") == "berkeley_humanoid");
  for (const json& e : j["engine"]) {
    CHECK(e.at("envs") == 8);
    CHECK(positive_finite(e.at("overhead_ratio")));
    CHECK(positive_finite(e.at("thread_scaling")));
    CHECK(positive_finite(e.at("bytes_per_env")));
  }

  // Task terms against the physics of the same envs: the fields, not how fast (a busy
  // neighbour on the machine changes any wall-time ratio).
  const json& task = j.at("task");
  CHECK(task.at("envs") == 8);
  CHECK(task.at("steps") == 6);
  CHECK(task.at("threads") == 2);
  CHECK(positive_finite(task.at("physics_us_per_env_step")));
  CHECK(positive_finite(task.at("task_us_per_env_step")));
  CHECK(positive_finite(task.at("task_over_physics")));

  // PPO update against the GEMM peak measured in the same run.
  const json& ppo = j.at("ppo");
  CHECK(ppo.at("envs") == 16);
  CHECK(ppo.at("memory") == "lstm");
  CHECK(ppo.at("memory_hidden") == 128);
  CHECK(positive_finite(ppo.at("fraction_of_peak")));
  CHECK(positive_finite(ppo.at("inference_samples_per_s")));

  // MuJoCo on the same robot, when the peer is built.
  const json& mujoco = j.at("mujoco");
  if (mujoco.contains("skipped")) {
    CHECK_THAT(mujoco["skipped"].get<std::string>(), Contains("libmujoco-dev"));
  } else {
    CHECK(mujoco.at("robot") == "berkeley_humanoid");
    CHECK(positive_finite(mujoco.at("ours_over_mujoco")));
    CHECK(mujoco.at("both_stand") == true);
  }

  // End to end: the iteration's time split adds up; env steps are envs x 32.
  const json& last = j.at("end_to_end").at("last");
  CHECK(j["end_to_end"].at("iterations").size() == 2);
  CHECK(last.at("env_steps") == 16 * 32);
  const double env = last.at("seconds_env"), physics = last.at("seconds_physics"),
               task_s = last.at("seconds_task"), total = last.at("seconds_total");
  CHECK(physics > 0);
  CHECK(physics + task_s <= env * 1.0001);
  CHECK(env + last.at("seconds_inference").get<double>() +
            last.at("seconds_learner").get<double>() <=
        total * 1.0001);
  CHECK(positive_finite(last.at("env_steps_per_s_per_core")));
  // One training setup per learner-products variant this build runs, Eigen first (the
  // top-level figures are its own); each variant's iterations and learner share.
  const json& variants = j["end_to_end"].at("variants");
  REQUIRE(!variants.empty());
  CHECK(variants[0].at("products") == "eigen");
  CHECK(j["end_to_end"].at("products") == "eigen");
  for (const json& v : variants) {
    INFO(v.at("products"));
    CHECK(v.at("iterations").size() == 2);
    const double share = v.at("last").at("learner_share");
    CHECK(share > 0.0);
    CHECK(share < 1.0);
  }
  std::filesystem::remove(out);
}

TEST_CASE("ogmp bench all runs only the sections asked for, and refuses an unknown one",
          "[cli][bench][integration]") {
  const auto out = scratch("bench_all_sections.json");
  Result r = run_ogmp(
      "bench all --sections end_to_end --e2e-products eigen --threads 1"
      " --e2e-envs 8 --e2e-iterations 1 --json " +
      out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const json j = read_json(out);
  CHECK(!j.contains("engine"));
  CHECK(!j.contains("ppo"));
  REQUIRE(j.at("end_to_end").at("variants").size() == 1);
  CHECK(j["end_to_end"]["variants"][0].at("products") == "eigen");
  std::filesystem::remove(out);

  r = run_ogmp("bench all --sections physics");
  CHECK(r.status != 0);
  CHECK_THAT(r.output, Contains("--sections entry 'physics'"));
  r = run_ogmp("bench all --sections end_to_end --e2e-products eigen,mkl");
  CHECK(r.status != 0);
  CHECK_THAT(r.output, Contains("--e2e-products entry 'mkl'"));
}

TEST_CASE("ogmp bench all --e2e-set changes the end-to-end config, and refuses a bad key",
          "[cli][bench][integration]") {
  const auto out = scratch("bench_all_e2e_set.json");
  Result r = run_ogmp(
      "bench all --sections end_to_end --e2e-products eigen --threads 1 --e2e-envs 8"
      " --e2e-iterations 1 --e2e-set env.contact_solver=bullet --json " +
      out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("bullet contact solver"));  // the task default is "ogmp"
  const json j = read_json(out);
  CHECK(j.at("end_to_end").at("contact_solver") == "bullet");
  CHECK(j["end_to_end"].at("overrides") == json::array({"env.contact_solver=bullet"}));
  std::filesystem::remove(out);

  r = run_ogmp("bench all --sections end_to_end --e2e-products eigen --e2e-set env.no_such_key=1");
  CHECK(r.status != 0);
  CHECK_THAT(r.output, Contains("env.no_such_key"));
}

TEST_CASE("ogmp bench engine and bench task write their JSON", "[cli][bench][integration]") {
  const auto engine_json = scratch("bench_engine.json");
  Result r =
      run_ogmp("bench engine --robot unitree_h1 --envs 4 --steps 2 --rounds 1 --threads 2 --json " +
               engine_json.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const json e = read_json(engine_json);
  CHECK(e.at("robot") == "unitree_h1");
  CHECK(e.at("steps") == 2);
  CHECK(positive_finite(e.at("seconds").at("pool_1_thread")));
  CHECK(positive_finite(e.at("seconds").at("pool_k_threads")));
  CHECK(positive_finite(e.at("overhead_ratio")));

  const auto task_json = scratch("bench_task.json");
  r = run_ogmp(
      "bench task --task move-box --robot hector_v1 --envs 4 --steps 3 --threads 1 --json " +
      task_json.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const json t = read_json(task_json);
  CHECK(t.at("task") == "move-box");
  CHECK(positive_finite(t.at("physics_us_per_env_step")));
  CHECK(positive_finite(t.at("task_us_per_env_step")));
  std::filesystem::remove(engine_json);
  std::filesystem::remove(task_json);
}

TEST_CASE("ogmp bench mujoco records the Bullet levers it ran with", "[cli][bench][integration]") {
  const auto mujoco_json = scratch("bench_mujoco_levers.json");
  const Result r = run_ogmp(
      "bench mujoco --robot hector_v1 --envs 2 --steps 2 --rounds 1 --solver-iterations 5 "
      "--contact-threshold 0 --json " +
      mujoco_json.string());
  INFO(r.output);
  if (r.status != 0 && r.output.find("libmujoco-dev") != std::string::npos) {
    SUCCEED("built without MuJoCo: the verb says so and measures nothing");
    return;
  }
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("5 solver iterations") && Contains("threshold 0 m"));
  const json m = read_json(mujoco_json);
  CHECK(m.at("bullet_solver_iterations") == 5);
  CHECK(m.at("bullet_contact_threshold") == 0.0);
  CHECK(positive_finite(m.at("ours_over_mujoco")));
  std::filesystem::remove(mujoco_json);
}

TEST_CASE("bench verbs name bad input", "[cli][bench][bad_input]") {
  check_fails_with("bench engine --robot atlas --envs 2", {"robot 'atlas'", "atlas.toml"});

  check_fails_with("bench mujoco --robot atlas", {"robot 'atlas'"});

  check_fails_with("bench mujoco --robot hector_v1 --wobble -1", {"--wobble must be >= 0"});

  check_fails_with("bench mujoco --robot hector_v1 --contact-threshold -0.5",
                   {"--contact-threshold"});

  check_fails_with("bench mujoco --robot hector_v1 --solver-iterations 0", {"--solver-iterations"});

  check_fails_with("bench task --task reach-avoid",
                   {"'reach-avoid' is not a loco-manipulation task"});

  check_fails_with("bench ppo --envs 0", {"must be positive"});

  check_fails_with("bench ppo --envs 4 --peer --peer-script /nonexistent/peer.py",
                   {"peer script '/nonexistent/peer.py' not found"});
}
#endif

TEST_CASE("ogmp bench ppo writes its JSON", "[cli][bench]") {
  const auto out = scratch("bench_ppo.json");
  const Result r = run_ogmp(
      "bench ppo --envs 8 --steps 4 --rounds 1 --threads 1 --memory gru --json " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const json j = read_json(out);
  CHECK(j.at("memory") == "gru");
  CHECK(j.at("envs") == 8);
  CHECK(j.at("steps") == 4);
  CHECK(positive_finite(j.at("update_samples_per_s")));
  CHECK(positive_finite(j.at("gemm_peak_gflops")));
  CHECK(positive_finite(j.at("fraction_of_peak")));
  std::filesystem::remove(out);
}

TEST_CASE("ogmp bench ppo --peer compares against PyTorch, or says what it needs",
          "[cli][bench][integration]") {
  const auto out = scratch("bench_ppo_peer.json");
  const Result r =
      run_ogmp("bench ppo --envs 8 --steps 4 --rounds 1 --threads 1 --peer --json " + out.string());
  INFO(r.output);
  const bool have_torch = std::system("/usr/bin/python3 -c 'import torch' > /dev/null 2>&1") == 0;
  if (have_torch) {
    REQUIRE(r.status == 0);
    const json j = read_json(out);
    CHECK(positive_finite(j.at("peer_update_ratio")));
    CHECK(positive_finite(j.at("peer_inference_ratio")));
    CHECK(j.at("peer").at("envs") == 8);
    CHECK_THAT(r.output, Contains("ours / peer: update"));
  } else {
    CHECK(r.status != 0);
    CHECK_THAT(r.output, Contains("the peer failed (needs python3-torch"));
  }
  // A Python that cannot run the peer is reported as such, wherever torch is installed.
  const Result bad = run_ogmp(
      "bench ppo --envs 8 --steps 4 --rounds 1 --threads 1 --peer --peer-python /bin/false");
  CHECK(bad.status != 0);
  CHECK_THAT(bad.output, Contains("the peer failed (needs python3-torch"));
  std::filesystem::remove(out);
}

TEST_CASE("ogmp bench mujoco --warm-start runs on the ogmp solver and is refused on Bullet's",
          "[cli][bench][integration]") {
  const auto mujoco_json = scratch("bench_mujoco_warm_start.json");
  const Result r = run_ogmp(
      "bench mujoco --robot hector_v1 --envs 2 --steps 5 --rounds 1 --contact-solver ogmp "
      "--warm-start 0.85 --json " +
      mujoco_json.string());
  INFO(r.output);
  if (r.status != 0 && r.output.find("libmujoco-dev") != std::string::npos) {
    SUCCEED("built without MuJoCo: the verb says so and measures nothing");
    return;
  }
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("warm start 0.85"));
  const json m = read_json(mujoco_json);
  CHECK(m.at("bullet_warm_start").get<double>() == Approx(0.85));
  // Standing on its soles, most points persist from one substep to the next.
  CHECK(m.at("warm_started_points_per_solve").get<double>() > 0.0);
  std::filesystem::remove(mujoco_json);

  const Result bullet = run_ogmp(
      "bench mujoco --robot hector_v1 --envs 2 --steps 2 --rounds 1 --contact-solver bullet "
      "--warm-start 0.85");
  INFO(bullet.output);
  CHECK(bullet.status > 0);
  CHECK_THAT(bullet.output, Contains("--warm-start needs --contact-solver ogmp"));
}
