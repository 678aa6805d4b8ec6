#pragma once
// The runs committed under results/ that tests evaluate or load, named in one place so that a run
// moved or renamed there changes here only.
#include <string>

namespace ogmp::test {

// results/NAME of this checkout.
inline std::string committed_run(const std::string& name) {
  return std::string(OGMP_SOURCE_DIR) + "/results/" + name;
}

// The policy most of those tests use: Berkeley Humanoid soccer-kick, the run that meets the
// paper's figures (docs/results.md).
inline std::string bh_soccer_kick_run() {
  return committed_run("soccer-kick-berkeley_humanoid-offset-free-ball");
}

}  // namespace ogmp::test
