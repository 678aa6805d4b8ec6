ogmp_test(tools_tests SOURCES cli_test.cpp LIBS ogmp::common nlohmann_json::nlohmann_json)
add_dependencies(tools_tests ogmp)
