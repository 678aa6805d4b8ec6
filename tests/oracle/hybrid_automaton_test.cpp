#include "oracle/hybrid_automaton.hpp"

#include <catch2/catch.hpp>

using namespace ogmp::oracle;

namespace {

// Three modes like the loco-manipulation oracle: 0 -> 1, 0 -> 2, 1 -> 0, 1 -> 2, 2 -> 1.
ModeGraph three_modes() {
  ModeGraph g({"reach", "manipulate", "detach"}, {0, 1, 2});
  g.permit(0, 1);
  g.permit(0, 2);
  g.permit(1, 0);
  g.permit(1, 2);
  g.permit(2, 1);
  return g;
}

ModeArray modes(std::initializer_list<int> v) {
  ModeArray m(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (int x : v) m[i++] = x;
  return m;
}

}  // namespace

TEST_CASE("only permitted jumps are taken", "[oracle]") {
  HybridAutomaton ha(three_modes(), 30, 3);
  ha.begin(Mask::Ones(3), modes({0, 2, 1}));
  ha.transition(modes({2, 0, 0}));  // 0->2 allowed, 2->0 forbidden, 1->0 allowed
  CHECK(ha.mode()[0] == 2);
  CHECK(ha.mode()[1] == 2);
  CHECK(ha.mode()[2] == 0);
  CHECK(ha.switched()[0] == 1);
  CHECK(ha.switched()[1] == 0);
  CHECK(ha.switched()[2] == 1);
  CHECK(ha.previous_mode()[0] == 0);
}

TEST_CASE("replanning happens on a jump and at the end of the horizon", "[oracle]") {
  HybridAutomaton ha(three_modes(), 3, 2);
  ha.begin(Mask::Ones(2), modes({0, 0}));
  CHECK(ha.replan()[0] == 1);
  ha.finish_replan();
  for (int step = 1; step <= 3; ++step) {
    ha.advance_phase();
    CHECK(ha.phase()[0] == step);
    ha.transition(modes({0, step == 1 ? 1 : 1}));
    // env 1 jumps at step 1 and replans; env 0 replans only when the horizon (3) is reached.
    CHECK(ha.replan()[0] == (step == 3 ? 1 : 0));
    CHECK(ha.replan()[1] == (step == 1 ? 1 : 0));
    ha.finish_replan();
  }
  CHECK(ha.phase()[0] == 0);
  CHECK(ha.phase()[1] == 2);
}

TEST_CASE("preference penalises a drop below the highest rank only", "[oracle][preference]") {
  HybridAutomaton ha(three_modes(), 30, 1);
  Eigen::ArrayXf p;
  ha.begin(Mask::Ones(1), modes({0}));
  ha.preference(p);
  CHECK(p[0] == 0.0f);
  ha.transition(modes({1}));  // reach -> manipulate: rank rises
  ha.preference(p);
  CHECK(p[0] == 0.0f);
  ha.transition(modes({1}));  // staying is fine
  ha.preference(p);
  CHECK(p[0] == 0.0f);
  ha.transition(modes({0}));  // back to reach: below the max rank 1
  ha.preference(p);
  CHECK(p[0] == -1.0f);
  ha.transition(modes({1}));  // returning to the max rank is not penalised
  ha.preference(p);
  CHECK(p[0] == 0.0f);
  ha.transition(modes({2}));
  ha.transition(modes({1}));  // detach -> manipulate: below max rank 2
  ha.preference(p);
  CHECK(p[0] == -1.0f);
  ha.begin(Mask::Ones(1), modes({0}));  // a new episode forgets the maximum
  ha.preference(p);
  CHECK(p[0] == 0.0f);
}

TEST_CASE("equal ranks are never penalised", "[oracle][preference]") {
  ModeGraph g({"a", "b"}, {1, 1});
  g.permit(0, 1);
  g.permit(1, 0);
  HybridAutomaton ha(g, 10, 1);
  Eigen::ArrayXf p;
  ha.begin(Mask::Ones(1), modes({0}));
  ha.transition(modes({1}));
  ha.transition(modes({0}));
  ha.preference(p);
  CHECK(p[0] == 0.0f);
}
