# Benchmark peers: the MuJoCo model of each robot must be the same robot as the engine's
# (joints, limits, mass, dt), and a wrong MJCF must be refused with a message naming it.
ogmp_test(bench_tests
  SOURCES
    mujoco_peer_test.cpp
  LIBS ogmp::bench_mujoco)
