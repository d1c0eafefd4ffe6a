lightnav_add_test(test_architecture SOURCES test_module_graph.cpp DEPS lightnav::common)
target_compile_definitions(test_architecture PRIVATE LIGHTNAV_MODULE_GRAPH="${PROJECT_BINARY_DIR}/module_graph.txt")
