# MuJoCo physics behind the engine's pool interface (optional: libmujoco-dev): the same reset
# state as the Bullet pool, standing under the same PD, free fall against the analytic curve,
# contact flags, thread-count independence, and clear refusals.
# sim2sim_measure_test.cpp is a hidden measurement ("[.sim2sim]", docs/interop.md).
ogmp_test(engine_mujoco_tests SOURCES mujoco_pool_test.cpp sim2sim_measure_test.cpp
  LIBS ogmp::engine_mujoco ogmp::engine ogmp::tasks ogmp::app TBB::tbb)
