// The multi-policy baseline through the command line: three tiny single-mode runs, evaluated
// together by --mode-policies and as a directory holding mode_policies.toml, and every bad
// combination refused with a message that names the mode or run.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/tools/run_ogmp.hpp"

namespace fs = std::filesystem;
using ogmp::test::check_fails_with;
using ogmp::test::run_ogmp;

namespace {

fs::path unique_dir() {
  std::string tmpl = (fs::temp_directory_path() / "ogmp_mode_policies_XXXXXX").string();
  REQUIRE(mkdtemp(tmpl.data()) != nullptr);
  return tmpl;
}

void train_tiny(const fs::path& out, const std::string& robot, const std::string& mode,
                const std::string& extra = "") {
  const auto r =
      run_ogmp("train --task soccer-kick --robot " + robot +
               " --envs 4 --iterations 1 --threads 1 --no-eval --set env.single_mode=" + mode +
               " --set train.steps_per_env=8 " + extra + " --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
}

}  // namespace

#ifdef OGMP_HAVE_ENGINE
TEST_CASE("ogmp eval --mode-policies switches three single-mode runs and refuses bad sets",
          "[tools][integration]") {
  const fs::path dir = unique_dir();
  for (const char* mode : {"reach", "manipulate", "detach"})
    train_tiny(dir / mode, "berkeley_humanoid", mode);
  const std::string reach = "reach=" + (dir / "reach").string();
  const std::string manipulate = "manipulate=" + (dir / "manipulate").string();
  const std::string detach = "detach=" + (dir / "detach").string();

  const fs::path json = dir / "eval.json";
  const auto ok = run_ogmp("eval --mode-policies " + reach + "," + manipulate + "," + detach +
                           " --episodes 2 --threads 1 --json " + json.string());
  INFO(ok.output);
  REQUIRE(ok.status == 0);
  CHECK_THAT(ok.output, Catch::Matchers::Contains("Multi-policy evaluation of soccer-kick"));
  CHECK_THAT(ok.output, Catch::Matchers::Contains("success"));
  const nlohmann::json j = ogmp::test::read_json(json);
  CHECK(j["episodes"] == 2);
  CHECK(j["mode_policies"]["manipulate"] == (dir / "manipulate").string());
  // Trained on the default "ogmp" contact solver, evaluated on it; --contact-solver reaches the
  // shared config as for one run (it was silently ignored here once).
  CHECK(j.contains("ogmp_contact_solver"));
  const fs::path on_bullet = dir / "bullet.json";
  const auto bullet =
      run_ogmp("eval --mode-policies " + reach + "," + manipulate + "," + detach +
               " --episodes 2 --threads 1 --contact-solver bullet --json " + on_bullet.string());
  INFO(bullet.output);
  REQUIRE(bullet.status == 0);
  CHECK_FALSE(ogmp::test::read_json(on_bullet).contains("ogmp_contact_solver"));
  CHECK_THAT(ok.output, Catch::Matchers::Contains("ogmp contact solver:"));
  CHECK_THAT(bullet.output, !Catch::Matchers::Contains("ogmp contact solver:"));
  // The settings are the first mode's run's (reach), in whatever order the runs are named.
  train_tiny(dir / "reach-bullet", "berkeley_humanoid", "reach", "--set env.contact_solver=bullet");
  for (const std::string& order :
       {"reach=" + (dir / "reach-bullet").string() + "," + manipulate + "," + detach,
        detach + "," + manipulate + ",reach=" + (dir / "reach-bullet").string()}) {
    const auto r = run_ogmp("eval --mode-policies " + order + " --episodes 2 --threads 1");
    INFO(r.output);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.output, !Catch::Matchers::Contains("ogmp contact solver:"));
  }

  // The same three as a directory: ogmp eval --run prints the same table.
  const fs::path mp = dir / "baseline";
  fs::create_directories(mp);
  std::ofstream(mp / "mode_policies.toml") << "[policies]\nreach = \"../reach\"\nmanipulate = "
                                              "\"../manipulate\"\ndetach = \"../detach\"\n";
  const auto as_dir = run_ogmp("eval --run " + mp.string() + " --episodes 2 --threads 1");
  INFO(as_dir.output);
  REQUIRE(as_dir.status == 0);
  const auto table = [](const std::string& out) {
    const size_t from = out.find("success"), to = out.find("\nWrote");
    return out.substr(from, to == std::string::npos ? std::string::npos : to - from);
  };
  CHECK(table(as_dir.output) == table(ok.output));

  check_fails_with("eval --mode-policies " + reach + "," + manipulate,
                   {"no policy for mode 'detach'"});
  check_fails_with("eval --mode-policies " + reach + "," + reach + "," + detach,
                   {"mode 'reach' is given twice"});
  check_fails_with("eval --mode-policies " + reach + ",kick=" + (dir / "detach").string(),
                   {"no mode 'kick'", "reach, manipulate, detach"});
  check_fails_with(
      "eval --mode-policies " + reach + ",manipulate=" + (dir / "detach").string() + "," + detach,
      {"env.single_mode = \"detach\"", "not for mode 'manipulate'"});
  check_fails_with("eval --mode-policies reach", {"not MODE=RUN_DIR"});
  train_tiny(dir / "g1-detach", "unitree_g1", "detach");
  check_fails_with("eval --mode-policies " + reach + "," + manipulate +
                       ",detach=" + (dir / "g1-detach").string(),
                   {"policy for soccer-kick with unitree_g1", "one task and robot"});
  check_fails_with("eval --run " + mp.string() + " --mode-policies " + reach,
                   {"either --run or --mode-policies"});
  fs::remove_all(dir);
}
#endif
