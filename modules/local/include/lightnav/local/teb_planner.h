#pragma once
// The Timed-Elastic-Band local planner (after Rösmann et al., teb_local_planner) as one sparse NLP
// per control cycle, solved by Ipopt (kept behind a pimpl: no Ipopt header here). docs/teb.md.
//
// Each plan(): the reference window ahead of the car (max_global_plan_lookahead_dist) gives the band's
// end; the previous band, pruned to the car's new pose and resized, is the starting point (a fresh
// band along the window when there is none, warm_start is off, or the car or the end jumped); Ipopt
// optimises it under hard kinematic, limit and obstacle constraints; every constraint evaluated on
// Ipopt's final point decides Ok (if not, fresh bands that pass the obstacles later, then on their
// other sides, are tried); the command is the first segment's (v, omega). Not thread-safe: one
// planner per thread.
#include <memory>

#include "lightnav/local/local_problem.h"
#include "lightnav/local/teb_band.h"
#include "lightnav/local/teb_options.h"

namespace lightnav::local {

class TebPlanner {
 public:
  explicit TebPlanner(const TebOptions& options);
  ~TebPlanner();
  TebPlanner(TebPlanner&&) noexcept;
  TebPlanner& operator=(TebPlanner&&) noexcept;

  // One control cycle. Throws lightnav::Error for invalid input only (a non-finite number, an empty
  // reference, non-positive limits); an infeasible problem or a solver failure is a status, with a
  // stop command.
  LocalPlan plan(const LocalProblem& problem);
  // Forgets the warm band: the next plan() starts from a fresh band.
  void reset();
  const TebOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightnav::local
