// A stored run config without a key whose default changed reads as the run ran: with the earlier
// default. New runs get the current one, and a stored value always wins.
#include "app/earlier_defaults.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <tuple>
#include <vector>

#include "app/run_config.hpp"
#include "app/trainer.hpp"
#include "engine/robot_model.hpp"
#include "rl/checkpoint.hpp"
#include "tasks/loco_manipulation/loco_manipulation_settings.hpp"
#include "tests/support/temp_dir.hpp"

using namespace ogmp;

TEST_CASE("a run config recorded before env.contact_solver's default changed keeps Bullet's",
          "[app][config]") {
  // What a run of the new default records, and what a run recorded before the key existed holds.
  CHECK(app::task_config("soccer-kick", "", {}).string("env.contact_solver") == "ogmp");
  const std::string before = "task = 'soccer-kick'\nrobot = 'unitree_g1'\n[env]\nnum_envs = 8\n";
  const Config old_run = app::load_stored_config(before, "a checkpoint's config");
  CHECK(old_run.string("env.contact_solver") == "bullet");
  CHECK(old_run.integer("env.num_envs") == 8);  // the rest of the stored config still applies
  CHECK_THAT(old_run.origin("env.contact_solver"),
             Catch::Matchers::Contains("the default before this key's change"));
  // A stored value wins either way.
  for (const char* solver : {"bullet", "ogmp"}) {
    const Config c = app::load_stored_config(
        before + "contact_solver = '" + std::string(solver) + "'\n", "a checkpoint's config");
    CHECK(c.string("env.contact_solver") == solver);
  }
  // The run directory's config.toml is read the same way.
  const test::TempDir dir("earlier_defaults");
  std::ofstream(dir / "config.toml") << before;
  CHECK(app::load_run_config(dir.path().string()).string("env.contact_solver") == "bullet");
  // A task without the key is left alone.
  const Config reach_avoid = app::load_stored_config("task = 'reach-avoid'\n", "stored");
  CHECK_FALSE(reach_avoid.has("env.contact_solver"));
}

TEST_CASE("a run config recorded before detach could start moving keeps its start at rest",
          "[app][config]") {
  const Config now = app::task_config("soccer-kick", "", {});
  CHECK(now.reals("env.single_mode_detach_base_speed") == std::vector<double>{0.5, 1.0});
  const std::string before = "task = 'soccer-kick'\n[env]\nsingle_mode = 'detach'\n";
  const Config old_run = app::load_stored_config(before, "a checkpoint's config");
  CHECK(old_run.reals("env.single_mode_detach_base_speed") == std::vector<double>{0.0, 0.0});
  const Config stored = app::load_stored_config(
      before + "single_mode_detach_base_speed = [0.5, 1.0]\n", "a checkpoint's config");
  CHECK(stored.reals("env.single_mode_detach_base_speed") == std::vector<double>{0.5, 1.0});
}

TEST_CASE("a G1 or H1 run recorded before the damping cut keeps its earlier damping",
          "[app][config]") {
  const std::string before = "task = 'soccer-kick'\nrobot = 'unitree_g1'\n[env]\nnum_envs = 8\n";
  const Config old_run = app::load_stored_config(before, "a checkpoint's config");
  CHECK_FALSE(old_run.boolean("env.damping_below_bound"));
  CHECK(tasks::actuator_profile(old_run, "unitree_g1") == "unbounded_damping");
  const Config now = app::task_config("soccer-kick", "unitree_g1", {});
  CHECK(now.boolean("env.damping_below_bound"));
  CHECK(tasks::actuator_profile(now, "unitree_g1") == "default");
  // The two G1s: kd 3 / 2 (legs / ankles) before, 1 / 0.5 now; kp as it was.
  const auto earlier = engine::load_robot("unitree_g1", "unbounded_damping");
  const auto current = engine::load_robot("unitree_g1");
  for (const auto& [joint, kd_before, kd_now] : {std::tuple{"left_hip_yaw_joint", 3.0, 1.0},
                                                 {"waist_yaw_joint", 3.0, 1.0},
                                                 {"right_ankle_roll_joint", 2.0, 0.5}}) {
    int j = 0;
    while (current->joint_names[size_t(j)] != joint) ++j;
    INFO(joint);
    CHECK(earlier->actuators[size_t(j)].kd == kd_before);
    CHECK(current->actuators[size_t(j)].kd == kd_now);
    CHECK(earlier->actuators[size_t(j)].kp == current->actuators[size_t(j)].kp);
  }
  // H1 likewise; a robot whose damping did not change keeps "default" either way, and another
  // profile is never replaced.
  CHECK(tasks::actuator_profile(
            app::load_stored_config("task = 'soccer-kick'\nrobot = 'unitree_h1'\n", "stored"),
            "unitree_h1") == "unbounded_damping");
  CHECK(tasks::actuator_profile(old_run, "berkeley_humanoid") == "default");
  Config reference = old_run;
  reference.set("env.actuators=\"reference\"", "test");
  CHECK(tasks::actuator_profile(reference, "berkeley_humanoid") == "reference");
}

TEST_CASE("a run recorded before a default changed resumes its own checkpoint", "[app][config]") {
  // config.toml and the checkpoint both lack the key: read the same way, they agree (the
  // checkpoint was once read on the current defaults and refused its own run).
  const std::string before = "task = 'soccer-kick'\nrobot = 'unitree_g1'\n[env]\nnum_envs = 8\n";
  const test::TempDir dir("earlier_defaults_resume");
  std::ofstream(dir / "config.toml") << before;
  const Config run_config = app::load_run_config(dir.path().string());
  rl::Checkpoint ck;
  ck.put("config", before);
  ck.put_array("counters", Eigen::Matrix<long long, 3, 1>(16, 1, 1));
  ck.write(dir / "latest.ckpt");
  CHECK_NOTHROW(app::check_checkpoint_belongs(dir / "latest.ckpt", run_config, dir.path()));
  // A checkpoint that does record a different value is still another run's.
  ck.put("config", before + "single_mode_detach_base_speed = [0.5, 1.0]\n");
  ck.write(dir / "other.ckpt");
  CHECK_THROWS_WITH(app::check_checkpoint_belongs(dir / "other.ckpt", run_config, dir.path()),
                    Catch::Matchers::Contains("another configuration"));
}

TEST_CASE("a run recorded before body damping was modelled keeps running without it",
          "[app][config]") {
  const std::string before = "task = 'soccer-kick'\nrobot = 'unitree_g1'\n[env]\nnum_envs = 8\n";
  const Config old_run = app::load_stored_config(before, "a checkpoint's config");
  CHECK_FALSE(old_run.boolean("env.link_damping"));
  CHECK_FALSE(tasks::LocoManipulationSettings::from_config(old_run).link_damping);
  const Config now = app::task_config("soccer-kick", "unitree_g1", {});
  CHECK(now.boolean("env.link_damping"));
  CHECK(tasks::LocoManipulationSettings::from_config(now).link_damping);
  const Config stored = app::load_stored_config(before + "link_damping = true\n", "stored");
  CHECK(stored.boolean("env.link_damping"));
}
