lightnav_add_module(ldl
  SOURCES src/symmetric_pattern.cpp src/pivot_order.cpp src/ldl_factor.cpp src/sparse_ldl.cpp)
set_target_properties(lightnav_ldl PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Ipopt's linear solver "ma27": lightnav's LDL' in the shared library Ipopt loads as libhsl.so
# (include/lightnav/ldl/ipopt_linear_solver.h). Installed beside the modules in lib/lightnav, so it
# cannot shadow a real HSL library on the system.
add_library(lightnav_ipopt_ldl SHARED src/ma27_interface.cpp)
add_library(lightnav::ipopt_ldl ALIAS lightnav_ipopt_ldl)
target_include_directories(lightnav_ipopt_ldl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(lightnav_ipopt_ldl PRIVATE lightnav_ldl)
set_target_properties(lightnav_ipopt_ldl PROPERTIES OUTPUT_NAME hsl EXPORT_NAME ipopt_ldl)
install(TARGETS lightnav_ipopt_ldl EXPORT lightnavTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/lightnav)
