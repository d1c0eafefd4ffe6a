lightnav_add_bench(bench_mapping SOURCES bench_mapping.cpp DEPS lightnav::mapping lightnav::render)
# The paper room's mapping route and its pose sampling are the tests' (one definition of the drive).
target_include_directories(bench_mapping PRIVATE ${PROJECT_SOURCE_DIR}/tests/mapping)
