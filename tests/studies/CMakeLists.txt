lightnav_add_test(test_studies
  SOURCES test_mapping_route.cpp test_scenario_format_doc.cpp test_exploration.cpp test_bench_jobs.cpp
  DEPS lightnav::studies lightnav::world lightnav::planning)
