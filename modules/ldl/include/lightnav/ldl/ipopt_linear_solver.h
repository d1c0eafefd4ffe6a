#pragma once
// lightnav's LDL' as Ipopt's linear solver.
//
// Ipopt 3.11 (Debian) loads HSL solvers at run time from a library named libhsl.so. The library
// lightnav_ipopt_ldl is built under that name (src/ma27_interface.cpp: the MA27 calling
// convention, implemented with lightnav::ldl, no HSL code) and linked into every program that
// calls ipoptLinearSolverName(); the dynamic loader then finds it already loaded when Ipopt asks
// for "libhsl.so", so Ipopt's "ma27" runs lightnav's factorization.

#include <string>

namespace lightnav::ldl {

/// The value of Ipopt's `linear_solver` option that selects lightnav's LDL' ("ma27").
const char* ipoptLinearSolverName();

/// Sets Ipopt's linear solver in `options` (an Ipopt::OptionsList; a template, so this header needs
/// no Ipopt header): `solver` "ldl", lightnav's LDL' (no MC19 scaling: that is HSL's), or "mumps".
template <typename IpoptOptionsList>
void selectIpoptLinearSolver(IpoptOptionsList& options, const std::string& solver) {
  if (solver == "ldl") {
    options.SetStringValue("linear_solver", ipoptLinearSolverName());
    options.SetStringValue("linear_system_scaling", "none");
  } else {
    options.SetStringValue("linear_solver", "mumps");
    options.SetIntegerValue("mumps_mem_percent", 5);  // a small work-space reserve: less per-call cost
  }
}

}  // namespace lightnav::ldl
