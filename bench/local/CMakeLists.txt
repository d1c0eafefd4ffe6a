lightnav_add_bench(bench_teb SOURCES bench_teb.cpp DEPS lightnav::local)
