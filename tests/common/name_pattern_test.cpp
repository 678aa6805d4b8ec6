// NamePattern: the same answers as std::regex_match on the syntax it accepts, every shipped
// robot's actuator patterns included; a clear refusal of the rest; linear time on the patterns
// that make a backtracking matcher explode.
#include "common/name_pattern.hpp"

#include <catch2/catch.hpp>
#include <regex>
#include <string>
#include <vector>

#include "common/error.hpp"

using Catch::Matchers::Contains;
using ogmp::NamePattern;

namespace {

// Every name below against both matchers.
void check_like_std_regex(const std::string& pattern, const std::vector<std::string>& names) {
  const NamePattern ours(pattern);
  const std::regex theirs(pattern);
  for (const std::string& name : names) {
    CAPTURE(pattern, name);
    CHECK(ours.matches(name) == std::regex_match(name, theirs));
  }
}

const std::vector<std::string> kNames = {
    // Every actuated joint name of the four shipped robots' URDFs.
    "LL_HR", "LL_HAA", "LL_HFE", "LL_KFE", "LL_FFE", "LL_FAA", "LR_HR", "LR_HAA", "LR_HFE",
    "LR_KFE", "LR_FFE", "LR_FAA", "L_hip_joint", "L_hip2_joint", "L_thigh_joint", "L_calf_joint",
    "L_toe_joint", "R_hip_joint", "R_hip2_joint", "R_thigh_joint", "R_calf_joint", "R_toe_joint",
    "left_hip_yaw_joint", "left_hip_roll_joint", "left_hip_pitch_joint", "left_knee_joint",
    "left_ankle_joint", "left_ankle_pitch_joint", "left_ankle_roll_joint", "torso_joint",
    "waist_yaw_joint", "left_shoulder_pitch_joint", "left_shoulder_roll_joint",
    "left_shoulder_yaw_joint", "left_elbow_joint", "left_wrist_roll_joint", "right_knee_joint",
    "right_elbow_joint",
    // Near misses and edge cases.
    "", "_", "LL_", "LX_HR", "L_hip_joint_", "_knee_joint", "knee_joint", "a", "ab", "abc", "aab",
    "ba", "a.b", "a*b", "[x]", "x-y", "x]", "-", "Z", "a|b"};

}  // namespace

TEST_CASE("every shipped robot's actuator patterns match as std::regex_match does",
          "[name_pattern]") {
  for (const char* p :
       {".*_(hip_.*|knee)_joint|torso_joint", ".*_(hip_.*|knee)_joint|waist_yaw_joint",
        ".*_(shoulder_.*|elbow)_joint", ".*_(shoulder_.*|elbow|wrist_roll)_joint",
        ".*_ankle_.*_joint", ".*_ankle_joint", "L[LR]_(HR|HAA)", "L[LR]_FAA", "L[LR]_FFE",
        "L[LR]_HFE", "L[LR]_KFE", "[LR]_(hip|hip2)_joint", "[LR]_(thigh|calf|toe)_joint"}) {
    check_like_std_regex(p, kNames);
  }
}

TEST_CASE("the rest of the syntax matches as std::regex_match does", "[name_pattern]") {
  for (const char* p : {"a",
                        "ab",
                        "a*",
                        "a+",
                        "a?",
                        "a*b",
                        "a+b",
                        "a?b",
                        "(ab)*",
                        "(ab)+",
                        "(a|b)*",
                        "(a|b)+c",
                        "a|",
                        "|a",
                        "()",
                        "(a|)b",
                        "((a))",
                        "(a*)*",
                        "(a*)+b",
                        "(a?)*",
                        ".",
                        ".*",
                        ".+",
                        "a.b",
                        "[ab]",
                        "[a-c]*",
                        "[^a]",
                        "[^a-z]*",
                        "[-x]",
                        "[x-]",
                        "\\.",
                        "a\\*b",
                        "\\[x\\]",
                        "[\\]]",
                        "x\\-y",
                        "a\\|b",
                        "L[LR]_[A-Z]+",
                        "[a-z]+_[a-z0-9]*"}) {
    check_like_std_regex(p, kNames);
  }
}

TEST_CASE("a pattern outside the syntax is refused, saying what and where", "[name_pattern]") {
  auto refusal = [](const std::string& p) {
    try {
      NamePattern pattern(p);
    } catch (const ogmp::Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // The fuzzer's input that kept std::regex busy for more than 10 s.
  CHECK_THAT(refusal(".**_(shoulder_.*|elbow)_joint"),
             Contains("nothing to repeat") && Contains("at character 3"));
  CHECK_THAT(refusal("*a"), Contains("'*' with nothing to repeat") && Contains("character 1"));
  CHECK_THAT(refusal("a|+"), Contains("'+' with nothing to repeat"));
  CHECK_THAT(refusal("(?a)"), Contains("'?' with nothing to repeat"));
  CHECK_THAT(refusal("a+?"), Contains("a quantifier after '+'"));
  CHECK_THAT(refusal("a{2}"), Contains("repeat count"));
  CHECK_THAT(refusal("a*{2}"), Contains("a quantifier after '*'"));
  CHECK_THAT(refusal("(ab"), Contains("'(' without its ')'"));
  CHECK_THAT(refusal("ab)"), Contains("unmatched ')'") && Contains("at character 3"));
  CHECK_THAT(refusal("[ab"), Contains("'[' without its ']'"));
  CHECK_THAT(refusal("a]"), Contains("']' without its '['"));
  CHECK_THAT(refusal("[]"), Contains("empty class"));
  CHECK_THAT(refusal("[z-a]"), Contains("end comes before its start"));
  CHECK_THAT(refusal("^a"), Contains("anchors"));
  CHECK_THAT(refusal("a$"), Contains("anchors"));
  CHECK_THAT(refusal("\\d+"), Contains("only punctuation may be escaped"));
  CHECK_THAT(refusal("a\\"), Contains("nothing after it"));
  CHECK_THAT(refusal(std::string(NamePattern::kMaxLength + 1, 'a')), Contains("at most 1024"));
  CHECK_THAT(refusal("(a|b"), Contains("joint pattern \"(a|b\""));
}

TEST_CASE("nested repeats that make a backtracking matcher exponential match in one pass",
          "[name_pattern]") {
  // (a*)*b against a^n: a backtracking matcher tries every way of splitting the a's; the state
  // sets here hold a handful of states per character. The answers are checked, not the time.
  const NamePattern nested("(a*)*(a*)*(a*)*b");
  const std::string as(2000, 'a');
  CHECK_FALSE(nested.matches(as));
  CHECK(nested.matches(as + "b"));
  const NamePattern dots("(.*)*_(.*)*_(.*)*x");
  CHECK_FALSE(dots.matches(std::string(500, '_') + "y"));
  CHECK(dots.matches(std::string(500, '_') + "x"));
}
