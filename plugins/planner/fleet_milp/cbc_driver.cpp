#include "cbc_driver.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <system_error>
#include <type_traits>
#include <utility>

#include "CbcModel.hpp"
#include "CbcSolver.hpp"
#include "ClpSimplex.hpp"
#include "ClpSolve.hpp"
#include "CoinPackedMatrix.hpp"
#include "deadline.hpp"
#include "solver_deadline.hpp"
#include "text.hpp"

namespace vertisim::plugins::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
static_assert(std::is_same_v<ColumnStart, CoinBigIndex>);

// Passed to CbcMain1; it needs a function pointer.
int cbc_callback(CbcModel*, int) {
  return 0;
}

}  // namespace

std::mutex& cbc_mutex() {
  static std::mutex m;
  return m;
}

namespace {

// Runs `solve` on the LP within the deadline, or marks it stopped when the deadline has passed
// already; counts it in the report.
template <class Solve>
void timed_lp(OsiClpSolverInterface& solver, const Deadline& deadline, MilpReport& rep,
              Solve solve) {
  const double seconds = deadline.remaining();
  if (seconds <= 0.0) {
    mark_lp_stopped_on_time(solver);
    return;
  }
  ++rep.lp_solves;
  limit_lp_seconds(solver, seconds);
  solve();
  if (lp_stopped_on_time(solver)) ++rep.lp_stopped;
}

}  // namespace

void initial_lp(OsiClpSolverInterface& solver, const Deadline& deadline, MilpReport& rep) {
  timed_lp(solver, deadline, rep, [&] {
    ClpSolve options;
    options.setSolveType(ClpSolve::usePrimal);
    options.setPresolveType(ClpSolve::presolveOn);
    solver.setSolveOptions(options);
    solver.initialSolve();
  });
}

void resolve_lp(OsiClpSolverInterface& solver, const Deadline& deadline, MilpReport& rep,
                bool dual) {
  timed_lp(solver, deadline, rep, [&] {
    solver.setHintParam(OsiDoDualInResolve, dual, OsiHintDo);
    solver.resolve();
  });
}

CbcOutcome run_cbc(OsiClpSolverInterface& solver, CbcLogHandler& handler, const MilpOptions& opt,
                   const Deadline& deadline, MilpReport& rep, double increment, double cutoff,
                   long max_nodes) {
  CbcOutcome r;
  const double seconds = deadline.remaining();
  if (seconds <= 0.0) {  // not started
    r.time_limit = true;
    return r;
  }
  ++rep.cbc_runs;
  // CBC starts with an initial solve of the LP handed over: from the basis already there
  // (the caller solved it), not from scratch after a presolve.
  solver.setHintParam(OsiDoPresolveInInitial, false, OsiHintDo);
  // The deadline reaches every part of the run: -sec (elapsed time) for CBC's own loops, the
  // event handler below for its search, and for its LPs (after preprocessing, at the nodes) the
  // wall-clock limit and the solver's deadline handler, which the copies CBC makes inherit.
  // CBC's LPs get a grace period past the deadline: the search handler stops the search at its
  // next node first, with a bound CBC can vouch for. Only an LP that runs on past the grace
  // (the root LP after preprocessing, say) is cut, and then nothing CBC says is trusted.
  const double grace = 0.02 * seconds + 0.2;
  ClpDeadlineEvents* lp_events = deadline_events(solver);
  const std::optional<Deadline> lp_deadline =
      lp_events ? std::optional<Deadline>(lp_events->deadline()) : std::nullopt;
  if (lp_events) lp_events->set_deadline(lp_deadline->later(grace));
  limit_lp_seconds(solver, seconds + grace);
  const long lp_stops0 = lp_deadline_stops(solver);
  auto stops = std::make_shared<DeadlineStops>();
  CbcModel model(solver);
  if (lp_events) lp_events->set_deadline(*lp_deadline);  // CBC's copies keep the grace
  model.passInMessageHandler(&handler);
  model.solver()->passInMessageHandler(&handler);
  const CbcDeadlineEvents events(deadline, stops);
  model.passInEventHandler(&events);  // CBC keeps a copy
  CbcSolverUsefulData data;
  data.useSignalHandler_ = false;
  CbcMain0(model, data);
  model.passInMessageHandler(&handler);
  model.solver()->passInMessageHandler(&handler);

  std::vector<std::string> args = {"vertisim_planner"};
  auto arg = [&](std::string k, std::string v) {
    args.push_back(std::move(k));
    args.push_back(std::move(v));
  };
  const int level = std::clamp(opt.log_level, 0, 4);
  arg("-log", std::to_string(level));
  arg("-slog", std::to_string(level > 1 ? level - 1 : 0));
  arg("-timeMode", "elapsed");
  arg("-sec", fmt("%.3f", std::max(0.01, seconds)));
  arg("-ratio", fmt("%.9g", std::max(0.0, opt.relative_gap)));
  if (opt.threads > 1) arg("-threads", std::to_string(opt.threads));
  if (opt.seed != 0) {
    const auto s = static_cast<int>(opt.seed % 2147483646ULL) + 1;
    arg("-randomCbcSeed", std::to_string(s));
    arg("-randomSeed", std::to_string(s));
  }
  if (increment > 0.0) arg("-increment", fmt("%.12g", increment));
  if (std::isfinite(cutoff)) arg("-cutoff", fmt("%.12g", cutoff));
  if (max_nodes >= 0) arg("-maxNodes", std::to_string(max_nodes));
  args.push_back("-solve");
  args.push_back("-quit");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  CbcMain1(static_cast<int>(argv.size()), argv.data(), model, cbc_callback, data);

  // An LP the deadline cut short inside CBC looks infeasible to it: its node is pruned and its
  // bound is wrong, so neither CBC's proof nor its bound counts then.
  const bool lps_cut = lp_deadline_stops(solver) > lp_stops0;
  r.search_stops = stops->search.load();
  r.time_limit = model.isSecondsLimitReached() || r.search_stops > 0 || lps_cut;
  r.proven_infeasible = model.isProvenInfeasible() && !lps_cut;
  r.finished = model.status() == 0 && !r.time_limit;
  r.nodes = model.getNodeCount();
  r.node_limit = model.status() == 1 && model.secondaryStatus() == 3;  // CBC: "max nodes"
  if (model.bestSolution() != nullptr && model.getObjValue() < 1e40) {
    r.has_solution = true;
    r.solution.assign(model.bestSolution(), model.bestSolution() + solver.getNumCols());
    r.objective = model.getObjValue();
  }
  r.bound = lps_cut ? -kInf : model.getBestPossibleObjValue();
  rep.cbc_deadline_stops += r.search_stops;
  if (r.time_limit) ++rep.cbc_stopped;
  return r;
}

Stage stage_of(const CbcOutcome& r, double plausible) {
  Stage st;
  st.finished = r.finished;
  st.bound = std::abs(r.bound) < plausible ? r.bound : -kInf;
  if (r.has_solution)
    st.kind = Stage::solution;
  else if (r.proven_infeasible && !r.time_limit)
    st.kind = Stage::infeasible;
  else
    st.kind = r.time_limit ? Stage::no_solution_time : Stage::no_solution_other;
  return st;
}

bool write_model(OsiClpSolverInterface& solver, const std::vector<int>& integers,
                 const std::string& file) {
  const std::string written = file + ".part";
  std::error_code ec;
  std::filesystem::remove(written, ec);
  // ClpModel's writer, uncompressed, to exactly this name (the Osi one may append ".gz"), on a
  // copy that is told which columns are integer (the solver keeps that on the Osi side).
  try {
    ClpSimplex copy(*solver.getModelPtr());
    for (int c : integers) copy.setInteger(c);
    if (copy.writeMps(written.c_str(), 0, 2, 1.0) != 0) return false;
  } catch (...) {  // CoinMpsIO throws CoinError when it cannot open the file
    return false;
  }
  if (!std::filesystem::exists(written, ec)) return false;
  std::error_code renamed;
  std::filesystem::rename(written, file, renamed);
  if (renamed) {  // e.g. `file` is a folder; the cleanup's own outcome must not hide this
    std::error_code ignored;
    std::filesystem::remove(written, ignored);
    return false;
  }
  return true;
}

bool load_arc_model(const sdk::PlanningInputs& in, const MilpOptions& opt, CbcLogHandler& handler,
                    ArcModel& a, MilpReport& rep, const sdk::Log& log, const Deadline& deadline) {
  const Clock::time_point b0 = Clock::now();
  a.bm = build_model(in, opt, deadline);
  if (a.bm.out_of_time) {
    a.bm = BuiltModel{};
    rep.build_s += seconds_since(b0);
    return false;
  }
  ColumnModel& m = a.bm.m;
  rep.charge_columns_removed = a.bm.charge_columns_removed;
  rep.plan.rows = m.rows();
  rep.plan.columns = m.columns();
  rep.plan.integer_columns = static_cast<std::int64_t>(m.integers.size());
  a.solver.passInMessageHandler(&handler);
  a.solver.getModelPtr()->passInMessageHandler(&handler);
  {
    CoinPackedMatrix matrix(true, m.rows(), m.columns(), static_cast<CoinBigIndex>(m.index.size()),
                            m.value.data(), m.index.data(), m.start.data(), nullptr);
    a.solver.loadProblem(matrix, m.collb.data(), m.colub.data(), m.obj.data(), m.rowlb.data(),
                         m.rowub.data());
  }
  a.solver.setInteger(m.integers.data(), static_cast<int>(m.integers.size()));
  rep.build_s += seconds_since(b0);
  if (log.enabled(sdk::LogLevel::info))
    log.info("planner: " + std::string(to_string(opt.formulation)) + " MILP, " +
             std::to_string(in.vertiports) + " vertiports x " + std::to_string(in.steps) +
             " steps x " + std::to_string(in.soc_levels + 1) +
             " levels: " + std::to_string(m.rows()) + " rows, " + std::to_string(m.columns()) +
             " columns (" + std::to_string(m.integers.size()) + " integer), " +
             std::to_string(a.bm.charge_columns_removed) +
             " dominated charge sessions removed; built in " + fmt("%.3f s", rep.build_s));
  return true;
}

Schedule arc_schedule(const ColumnModel& m, const std::vector<double>& x) {
  Schedule s;
  for (int c = 0; c < m.columns(); ++c) {
    const ColInfo& ci = m.info[static_cast<std::size_t>(c)];
    if (ci.kind != ColKind::flight && ci.kind != ColKind::charge) continue;
    const long long v = std::llround(x[static_cast<std::size_t>(c)]);
    if (v <= 0) continue;
    if (ci.kind == ColKind::flight)
      s.flights.push_back({ci.a, ci.b, ci.t, ci.c, static_cast<int>(v)});
    else
      s.charges.push_back({ci.a, ci.t, ci.b, ci.c, static_cast<int>(v)});
  }
  return s;
}

Stage run_arc_cbc(ArcModel& a, const MilpOptions& opt, CbcLogHandler& handler,
                  const Deadline& deadline, double increment, double cutoff, MilpReport& rep) {
  if (deadline.passed()) {  // not started
    Stage st;
    st.kind = Stage::no_solution_time;
    return st;
  }
  const Clock::time_point mip0 = Clock::now();
  // The LP handed over was just optimised: a bound far beyond its value is not believable.
  const double plausible =
      a.solver.isProvenOptimal() ? 1e3 * std::max(1e3, std::abs(a.solver.getObjValue())) : 1e9;
  const CbcOutcome r = run_cbc(a.solver, handler, opt, deadline, rep, increment, cutoff);
  rep.mip_s += seconds_since(mip0);
  Stage st = stage_of(r, plausible);
  if (st.kind == Stage::solution) st.schedule = arc_schedule(a.bm.m, r.solution);
  return st;
}

}  // namespace vertisim::plugins::planner
