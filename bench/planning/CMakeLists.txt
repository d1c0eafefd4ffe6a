lightnav_add_bench(bench_planning SOURCES bench_cbf_plan.cpp DEPS lightnav::planning)
lightnav_add_bench(bench_baselines SOURCES bench_baselines.cpp DEPS lightnav::planning)
