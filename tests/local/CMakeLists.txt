lightnav_add_test(test_local
  SOURCES band_checker.cpp test_teb_options.cpp test_teb_nlp.cpp test_teb_planner.cpp
  DEPS lightnav::local)
