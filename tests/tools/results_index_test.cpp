// Every run that results/index.json names still loads and evaluates with the current build:
// a change that breaks a committed checkpoint (a network shape, a config key, the checkpoint
// format) fails here. Slow (each evaluation builds its worlds): `tools/test --all`.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/tools/run_ogmp.hpp"

namespace fs = std::filesystem;
using ogmp::test::run_ogmp;

TEST_CASE("every run named in results/index.json evaluates", "[tools][slow]") {
  const fs::path root = OGMP_SOURCE_DIR;
  std::ifstream in(root / "results" / "index.json");
  REQUIRE(in.good());
  const nlohmann::json index = nlohmann::json::parse(in);
  REQUIRE(index.contains("rows"));
  int evaluated = 0;
  for (const auto& [row, entry] : index["rows"].items()) {
    if (entry["run"].is_null()) continue;  // no run for this row yet (its status says why)
    const fs::path run = root / entry["run"].get<std::string>();
    INFO(row << ": " << run.string());
    REQUIRE(fs::is_directory(run));
    const auto r = run_ogmp("eval --run " + run.string() + " --episodes 3 --threads 2");
    INFO(r.output);
    CHECK(r.status == 0);
    CHECK_THAT(r.output, Catch::Matchers::Contains("success"));
    ++evaluated;
  }
  CHECK(evaluated > 0);
}

TEST_CASE("results/index.json names each row once with a known status", "[tools]") {
  const fs::path root = OGMP_SOURCE_DIR;
  std::ifstream in(root / "results" / "index.json");
  REQUIRE(in.good());
  const nlohmann::json index = nlohmann::json::parse(in);
  for (const auto& [row, entry] : index["rows"].items()) {
    INFO(row);
    REQUIRE(entry.contains("run"));
    REQUIRE(entry.contains("status"));
    const std::string status = entry["status"].get<std::string>();
    CHECK((status == "meets targets" || status == "below targets" || status == "training" ||
           status == "not started"));
    if (!entry["run"].is_null()) CHECK(fs::is_directory(root / entry["run"].get<std::string>()));
    if (status == "not started") CHECK(entry["run"].is_null());
  }
}
