lightnav_add_bench(bench_render SOURCES bench_render.cpp DEPS lightnav::render)
