#pragma once
// How an episode of one mode's policy (the multi-policy baseline, docs/multi-policy.md) ends
// when the oracle leaves that mode: into a higher rank the policy has done its job and hands
// the env over; into a lower one it failed.
namespace ogmp::tasks {

enum class SingleModeEnd { kStays, kHandoff, kFailed };

// mode_before: the mode during the step; mode_after: after the step's transition.
inline SingleModeEnd single_mode_end(int single_mode, const int* ranks, int mode_before,
                                     int mode_after) {
  if (mode_before != single_mode || mode_after == single_mode) return SingleModeEnd::kStays;
  return ranks[mode_after] > ranks[single_mode] ? SingleModeEnd::kHandoff : SingleModeEnd::kFailed;
}

}  // namespace ogmp::tasks
