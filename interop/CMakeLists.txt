# Policies in and out: ONNX export in Isaac Lab's convention, and a reader/evaluator for such
# graphs usable as an rl::InferencePolicy. Optional: it needs Debian's libonnx-dev and
# libprotobuf-dev; without them ogmp builds as before and `ogmp export` / `--policy` say so.
find_package(Protobuf QUIET)
if(Protobuf_FOUND)
  find_package(ONNX CONFIG QUIET)
endif()
if(NOT (Protobuf_FOUND AND TARGET onnx_proto))
  message(STATUS "interop: libonnx-dev or libprotobuf-dev not found; `ogmp export` and `--policy FILE.onnx` are disabled")
  return()
endif()

add_library(ogmp_interop
  onnx_graph.cpp
  onnx_node.cpp
  onnx_policy.cpp
  policy_export.cpp
  deployment_info.cpp
  joint_order.cpp
)
add_library(ogmp::interop ALIAS ogmp_interop)
target_include_directories(ogmp_interop PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ogmp_interop PUBLIC ogmp::rl ogmp::common nlohmann_json::nlohmann_json TBB::tbb
  PRIVATE onnx_proto protobuf::libprotobuf)
target_compile_definitions(ogmp_interop PUBLIC OGMP_HAVE_ONNX=1)
# The sidecar reads the robot model and the task's observation layout.
if(TARGET ogmp_tasks)
  target_sources(ogmp_interop PRIVATE run_deployment.cpp)
  target_link_libraries(ogmp_interop PUBLIC ogmp::tasks)
endif()
