# Viewer tests: recordings against the engine's poses, the scene geometry (slope terrain, hulls),
# reading recordings back (bad input), the PNG codec, and the replay page in headless Chromium.
# The browser tests ([browser]) carry the ctest label `viewer`: `ctest -L viewer`.
add_executable(viewer_tests recording_test.cpp replay_file_test.cpp png_image_test.cpp browser_test.cpp)
add_dependencies(ogmp_tests viewer_tests)
set_target_properties(viewer_tests PROPERTIES UNITY_BUILD OFF)
set_target_properties(viewer_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
target_link_libraries(viewer_tests PRIVATE ogmp_test_main ogmp::viewer ogmp::tasks nlohmann_json::nlohmann_json)
ogmp_test_pch(viewer_tests)
target_compile_definitions(viewer_tests PRIVATE OGMP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" OGMP_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
ogmp_test_runs_cli(viewer_tests)
catch_discover_tests(viewer_tests TEST_SPEC "~[browser]~[slow]~[integration]~[.]" EXTRA_ARGS --warn NoTests
  PROPERTIES LABELS unit)
# [integration]: cases that run the ogmp command (the sanitizer builds do not build it).
catch_discover_tests(viewer_tests TEST_SPEC "[integration]~[browser]~[slow]~[.]" TEST_PREFIX "integration: "
  EXTRA_ARGS --warn NoTests PROPERTIES LABELS integration)
catch_discover_tests(viewer_tests TEST_SPEC "[browser]~[slow]~[.]" TEST_PREFIX "viewer: " EXTRA_ARGS --warn NoTests
  PROPERTIES LABELS viewer)
