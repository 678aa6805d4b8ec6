#pragma once
// A task as three tables of named terms, after Isaac Lab's manager-based environments:
//   reward terms          (name, weight key, function)
//   observation segments  (name, size, writer)
//   episode metrics       (name, kind, function)
// The env spec (names, observation layout, metric kinds), the config reading of the weights and
// the per-term logging all follow from the tables, so adding a term is one row in one place.
//
// Each table is a constexpr std::array in the task's own header. The hot loops expand a table
// at compile time (one direct, inlinable call per row), so a table costs no dispatch per env.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/config.hpp"
#include "rl/vec_env.hpp"

namespace ogmp::tasks {

// A weight's magnitude beyond this is a typo, and beyond float's range it would become inf.
inline constexpr double kMaxRewardWeight = 1e6;

// One reward term: logged as `name`, weighted by the config value at `weight_key`, computed
// unweighted by `fn` from the task's per-env inputs `In`.
template <typename In>
struct RewardTerm {
  std::string_view name;
  std::string_view weight_key;
  float (*fn)(const In&);
  bool regularisation = false;  // off (weight 0) where the task's robot is not regularised
  double weight_min = -kMaxRewardWeight;  // config range check (at most kMaxRewardWeight)
};

// A segment's length: fixed entries plus entries per robot joint.
struct SegmentSize {
  int fixed = 0;
  int per_joint = 0;
  constexpr int of(int joints) const { return fixed + per_joint * joints; }
};
constexpr SegmentSize entries(int n) {
  return {n, 0};
}
constexpr SegmentSize per_joint(int n) {
  return {0, n};
}

// The slice of one env's observation column a segment writes.
using ObservationSlice = Eigen::VectorBlock<Eigen::MatrixXf::ColXpr>;

// One observation segment: `write` fills env e's slice from the task's inputs `In`.
template <typename In>
struct ObservationSegment {
  std::string_view name;
  SegmentSize size;
  void (*write)(const In&, int e, ObservationSlice out);
};

// One episode metric: `fn` gives a finished episode's value from the task's inputs `In`.
template <typename In>
struct EpisodeMetric {
  std::string_view name;
  rl::MetricKind kind;
  float (*fn)(const In&);
};

// The row count of a table given as a template argument.
template <const auto& Table>
constexpr size_t table_size = std::tuple_size_v<std::remove_cvref_t<decltype(Table)>>;

template <typename Table>
std::vector<std::string> term_names(const Table& table) {
  std::vector<std::string> out;
  for (const auto& row : table) out.emplace_back(row.name);
  return out;
}

// Index of the row called `name`; -1 if none (tests and tools look terms up by name).
template <typename Table>
int term_index(const Table& table, std::string_view name) {
  for (size_t k = 0; k < table.size(); ++k) {
    if (table[k].name == name) return static_cast<int>(k);
  }
  return -1;
}

// The weights of a reward table from the config, in table order; a regularisation term's weight
// is multiplied by 0 where `regularize` is false (the product, not a bare 0: same bits as w * 0).
template <typename In, size_t N>
std::array<float, N> read_weights(const Config& c, const std::array<RewardTerm<In>, N>& table,
                                  bool regularize = true) {
  std::array<float, N> w{};
  const float reg = regularize ? 1.0f : 0.0f;
  for (size_t k = 0; k < N; ++k) {
    const float v =
        static_cast<float>(c.real(table[k].weight_key, table[k].weight_min, kMaxRewardWeight));
    w[k] = table[k].regularisation ? reg * v : v;
  }
  return w;
}

// Evaluates every term of `Table` for one env into `terms` (weighted, table order).
template <const auto& Table, typename In, typename Weights, typename Out>
void write_reward_terms(const Weights& w, const In& in, Out&& terms) {
  [&]<size_t... K>(std::index_sequence<K...>) {
    ((terms[K] = w[K] * Table[K].fn(in)), ...);
  }
  (std::make_index_sequence<table_size<Table>>{});
}

// Where each segment of `Table` starts in the observation, for a robot with `joints` joints.
template <typename Table>
std::vector<rl::ObservationRange> observation_layout(const Table& table, int joints) {
  std::vector<rl::ObservationRange> out;
  int offset = 0;
  for (const auto& seg : table) {
    out.push_back({std::string(seg.name), offset, seg.size.of(joints)});
    offset += seg.size.of(joints);
  }
  return out;
}

// The observation's length for a robot with `joints` joints (constexpr: a task without joints
// can name its size at compile time).
template <typename Table>
constexpr int observation_size(const Table& table, int joints) {
  int n = 0;
  for (const auto& seg : table) n += seg.size.of(joints);
  return n;
}

inline int observation_size(const std::vector<rl::ObservationRange>& layout) {
  return layout.empty() ? 0 : layout.back().offset + layout.back().size;
}

// Writes every segment of `Table` into env e's observation column `obs`.
template <const auto& Table, typename In>
void write_observation(const In& in, int e, const std::vector<rl::ObservationRange>& layout,
                       Eigen::MatrixXf::ColXpr obs) {
  [&]<size_t... K>(std::index_sequence<K...>) {
    (Table[K].write(in, e, obs.segment(layout[K].offset, layout[K].size)), ...);
  }
  (std::make_index_sequence<table_size<Table>>{});
}

// A finished episode's metrics for one env into `out` (table order).
template <const auto& Table, typename In, typename Out>
void write_episode_metrics(const In& in, Out&& out) {
  [&]<size_t... K>(std::index_sequence<K...>) {
    ((out[K] = Table[K].fn(in)), ...);
  }
  (std::make_index_sequence<table_size<Table>>{});
}

template <typename Table>
std::vector<rl::MetricKind> metric_kinds(const Table& table) {
  std::vector<rl::MetricKind> out;
  for (const auto& row : table) out.push_back(row.kind);
  return out;
}

// The spec entries that follow from a task's three tables.
template <typename Rewards, typename Segments, typename Metrics>
void describe_tables(rl::EnvSpec& spec, const Rewards& rewards, const Segments& segments,
                     const Metrics& metrics, int joints) {
  spec.reward_terms = term_names(rewards);
  spec.observation_segments = observation_layout(segments, joints);
  spec.obs_dim = observation_size(spec.observation_segments);
  spec.episode_metrics = term_names(metrics);
  spec.episode_metric_kinds = metric_kinds(metrics);
}

}  // namespace ogmp::tasks
