#include "solver_deadline.hpp"

#include <algorithm>

#include "ClpSimplex.hpp"

namespace vertisim::plugins::planner {

int ClpDeadlineEvents::event(Event which) {
  if (which != endOfIteration || !deadline_.passed()) return -1;  // carry on
  ++stops_->lp;
  return 0;  // stop: status 5
}

CbcEventHandler::CbcAction CbcDeadlineEvents::event(CbcEvent which) {
  if ((which != node && which != treeStatus) || !deadline_.passed()) return noAction;
  ++stops_->search;
  return stop;
}

std::shared_ptr<DeadlineStops> watch_deadline(OsiClpSolverInterface& solver,
                                              const Deadline& deadline) {
  auto stops = std::make_shared<DeadlineStops>();
  const ClpDeadlineEvents events(deadline, stops);
  solver.getModelPtr()->passInEventHandler(&events);  // CLP keeps a copy
  return stops;
}

ClpDeadlineEvents* deadline_events(OsiClpSolverInterface& solver) {
  return dynamic_cast<ClpDeadlineEvents*>(solver.getModelPtr()->eventHandler());
}

long lp_deadline_stops(OsiClpSolverInterface& solver) {
  const ClpDeadlineEvents* events = deadline_events(solver);
  return events ? events->stops().lp.load() : 0;
}

void limit_lp_seconds(OsiClpSolverInterface& solver, double seconds) {
  ClpSimplex* clp = solver.getModelPtr();
  const double s = std::max(0.01, seconds);
  clp->setMaximumWallSeconds(s);
  clp->setMaximumSeconds(s);  // CPU time never runs ahead of the wall clock here
}

bool lp_stopped_on_time(OsiClpSolverInterface& solver) {
  const ClpSimplex* clp = solver.getModelPtr();
  return clp->status() == 5 || (clp->status() == 3 && clp->secondaryStatus() == 9);
}

void mark_lp_stopped_on_time(OsiClpSolverInterface& solver) {
  ClpSimplex* clp = solver.getModelPtr();
  clp->setProblemStatus(3);
  clp->setSecondaryStatus(9);
}

}  // namespace vertisim::plugins::planner
