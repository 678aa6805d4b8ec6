# The ONNX reader/evaluator on hand-made graphs, the exporter's round trip against rl's
# inference policy, and the export/eval CLI. Built only where interop/ is (libonnx-dev).
find_package(Protobuf QUIET)
find_package(ONNX CONFIG QUIET)  # imported targets are per directory
ogmp_test(interop_tests SOURCES
  onnx_builder.hpp
  onnx_nodes_test.cpp
  onnx_refusals_test.cpp
  export_round_trip_test.cpp
  export_cli_test.cpp
  joint_order_test.cpp
  LIBS ogmp::interop ogmp::tasks onnx_proto protobuf::libprotobuf nlohmann_json::nlohmann_json)
ogmp_test_runs_cli(interop_tests)
if(TARGET ogmp_engine_mujoco)
  target_compile_definitions(interop_tests PRIVATE OGMP_HAVE_MUJOCO_PHYSICS=1)
endif()
