lightnav_add_test(test_ldl
  SOURCES test_sparse_ldl.cpp test_ma27_interface.cpp
  DEPS lightnav::ldl lightnav::ipopt_ldl Eigen3::Eigen)
