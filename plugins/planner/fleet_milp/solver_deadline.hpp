#pragma once
// The deadline inside CLP and CBC. CLP's own time limit (setMaximumSeconds) counts CPU seconds,
// which fall behind the wall clock on a loaded machine; here every LP gets a wall-clock limit,
// and event handlers stop an LP (at the end of a simplex iteration) or a branch-and-cut search
// (at a node) once the deadline has passed. Copies that CBC makes of the solver and of its
// model keep their handler and count their stops in the same place.

#include <atomic>
#include <memory>

#include "CbcEventHandler.hpp"
#include "ClpEventHandler.hpp"
#include "OsiClpSolverInterface.hpp"
#include "deadline.hpp"

namespace vertisim::plugins::planner {

// Stop decisions at the deadline, shared by a handler and its copies (CBC may run threads).
struct DeadlineStops {
  std::atomic<long> lp{0};      // LPs stopped by ClpDeadlineEvents
  std::atomic<long> search{0};  // searches stopped by CbcDeadlineEvents
};

// Stops an LP at the end of the first simplex iteration after the deadline: CLP returns with
// status 5 ("stopped by event handler").
class ClpDeadlineEvents final : public ClpEventHandler {
 public:
  ClpDeadlineEvents(Deadline deadline, std::shared_ptr<DeadlineStops> stops)
      : deadline_(std::move(deadline)), stops_(std::move(stops)) {}
  int event(Event which) override;
  ClpEventHandler* clone() const override { return new ClpDeadlineEvents(*this); }
  const DeadlineStops& stops() const { return *stops_; }
  const Deadline& deadline() const { return deadline_; }
  void set_deadline(Deadline deadline) { deadline_ = std::move(deadline); }

 private:
  Deadline deadline_;
  std::shared_ptr<DeadlineStops> stops_;
};

// Stops a branch-and-cut search at the first node (or tree status report) after the deadline:
// CBC returns with status 5, secondary status 5.
class CbcDeadlineEvents final : public CbcEventHandler {
 public:
  CbcDeadlineEvents(Deadline deadline, std::shared_ptr<DeadlineStops> stops)
      : deadline_(std::move(deadline)), stops_(std::move(stops)) {}
  CbcAction event(CbcEvent which) override;
  CbcEventHandler* clone() const override { return new CbcDeadlineEvents(*this); }

 private:
  Deadline deadline_;
  std::shared_ptr<DeadlineStops> stops_;
};

// Attaches a ClpDeadlineEvents for `deadline` to the solver's CLP model (replacing any other
// event handler). Its stops are counted in the returned record.
std::shared_ptr<DeadlineStops> watch_deadline(OsiClpSolverInterface& solver,
                                              const Deadline& deadline);
// The solver's ClpDeadlineEvents, or null.
ClpDeadlineEvents* deadline_events(OsiClpSolverInterface& solver);
// LPs the solver's ClpDeadlineEvents has stopped so far, CBC's copies included (0 without one).
long lp_deadline_stops(OsiClpSolverInterface& solver);

// Gives the next LP solves `seconds` (> 0) of wall clock and of CPU time.
void limit_lp_seconds(OsiClpSolverInterface& solver, double seconds);

// The last LP solve stopped at its time limit or at the deadline (CLP status 3 with secondary
// status 9, or status 5).
bool lp_stopped_on_time(OsiClpSolverInterface& solver);
// Marks the LP as stopped on time without solving it (status 3, secondary 9): what a solve
// that the deadline keeps from starting leaves behind, so that no earlier status is read.
void mark_lp_stopped_on_time(OsiClpSolverInterface& solver);

}  // namespace vertisim::plugins::planner
