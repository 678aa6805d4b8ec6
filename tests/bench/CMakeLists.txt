# The benchmarks' shared table printer; the benchmark peers: the MuJoCo model of each robot
# must be the same robot as the engine's (joints, limits, mass, dt), and a wrong MJCF must be
# refused with a message naming it (the MuJoCo peer is optional: libmujoco-dev).
ogmp_test(bench_tests SOURCES bench_table_test.cpp LIBS ogmp::bench)
if(TARGET ogmp_bench_mujoco)
  target_sources(bench_tests PRIVATE mujoco_peer_test.cpp)
  target_link_libraries(bench_tests PRIVATE ogmp::bench_mujoco)
endif()
