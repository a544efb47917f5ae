#include "fleet_milp.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "CbcModel.hpp"
#include "CbcSolver.hpp"
#include "ClpSimplex.hpp"
#include "ClpSolve.hpp"
#include "CoinPackedMatrix.hpp"
#include "OsiClpSolverInterface.hpp"
#include "cbc_log.hpp"
#include "coarse_pass.hpp"

namespace vertisim::plugins::planner {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();
// The dive's end game: at most this many fractional columns, at most this long per attempt.
constexpr std::size_t kEndGameColumns = 600;
constexpr double kEndGameSeconds = 20.0;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// t modulo S in [0, S).
int wrap(long long t, int steps) {
  const long long r = t % steps;
  return static_cast<int>(r < 0 ? r + steps : r);
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// "step 37 (03:05)"
std::string at_step(const sdk::PlanningInputs& in, int t) {
  const double s = static_cast<double>(t) * in.step_s;
  const int hh = static_cast<int>(s / 3600.0);
  const int mm = static_cast<int>(std::fmod(s, 3600.0) / 60.0);
  char buf[48];
  std::snprintf(buf, sizeof buf, "step %d (%02d:%02d)", t, hh, mm);
  return buf;
}

std::string route(int i, int j) {
  return std::to_string(i) + "->" + std::to_string(j);
}

std::mutex& cbc_mutex() {
  static std::mutex m;
  return m;
}

// Session lengths d[x][y] for every pair of levels; -1 when x >= y or unreachable.
struct ChargeTable {
  int levels = 0;  // K + 1
  std::vector<int> steps;
  int at(int x, int y) const {
    return steps[static_cast<std::size_t>(x) * static_cast<std::size_t>(levels) +
                 static_cast<std::size_t>(y)];
  }
};

// d_xy for every pair (sdk::PlanningInputs::charge_steps, the one definition the host shares).
ChargeTable make_charge_table(const sdk::PlanningInputs& in) {
  ChargeTable table;
  const int L = in.soc_levels + 1;
  table.levels = L;
  table.steps.assign(static_cast<std::size_t>(L) * static_cast<std::size_t>(L), -1);
  for (int x = 0; x < L; ++x)
    for (int y = x + 1; y < L; ++y)
      table.steps[static_cast<std::size_t>(x) * static_cast<std::size_t>(L) +
                  static_cast<std::size_t>(y)] = in.charge_steps(x, y);
  return table;
}

// x -> y is dominated when some z in (x, y) splits it into two sessions x -> z -> y with the
// same total length: the chain occupies the charger in exactly the same steps, crosses the
// same cuts and ends in the same state, so removing x -> y loses no solution (by induction on
// y - x every removed session decomposes into kept ones).
std::vector<char> undominated_charges(const ChargeTable& table) {
  const int L = table.levels;
  std::vector<char> keep(static_cast<std::size_t>(L) * static_cast<std::size_t>(L), 0);
  for (int x = 0; x < L; ++x) {
    for (int y = x + 1; y < L; ++y) {
      const int d = table.at(x, y);
      if (d < 0) continue;
      bool dominated = false;
      for (int z = x + 1; z < y && !dominated; ++z) {
        const int a = table.at(x, z);
        const int b = table.at(z, y);
        dominated = a > 0 && b > 0 && a + b == d;
      }
      keep[static_cast<std::size_t>(x) * static_cast<std::size_t>(L) +
           static_cast<std::size_t>(y)] = dominated ? 0 : 1;
    }
  }
  return keep;
}

bool charging_allowed(const sdk::PlanningInputs& in, int i) {
  return in.chargers.empty() || in.chargers[static_cast<std::size_t>(i)] != 0;
}

bool parking_limited(const sdk::PlanningInputs& in, int i) {
  return !in.parking_pads.empty() && in.parking_pads[static_cast<std::size_t>(i)] >= 0;
}

bool charger_limited(const sdk::PlanningInputs& in, int i) {
  return !in.chargers.empty() && in.chargers[static_cast<std::size_t>(i)] >= 0;
}

// ---------------------------------------------------------------------------------------------
// Column-major model in CLP's arrays.

enum class ColKind : std::uint8_t { idle, flight, charge, fleet };

struct ColInfo {
  ColKind kind;
  int a;  // vertiport i
  int b;  // idle: level k; flight: destination j; charge: from level x
  int c;  // flight: level k; charge: to level y
  int t;  // step
};

struct Entry {
  int row;
  double value;
};

struct ColumnModel {
  std::vector<CoinBigIndex> start{0};
  std::vector<int> index;
  std::vector<double> value;
  std::vector<double> collb, colub, obj;
  std::vector<int> integers;
  std::vector<ColInfo> info;
  std::vector<double> rowlb, rowub;

  int add_row(double lb, double ub) {
    rowlb.push_back(lb);
    rowub.push_back(ub);
    return static_cast<int>(rowlb.size()) - 1;
  }

  // Entries are merged by row (a wrap-around may hit a row twice) and zeros dropped.
  int add_col(double cost, double lb, double ub, bool integer, ColInfo ci, Entry* e, int n) {
    std::sort(e, e + n, [](const Entry& p, const Entry& q) { return p.row < q.row; });
    for (int m = 0; m < n;) {
      int row = e[m].row;
      double v = 0.0;
      while (m < n && e[m].row == row) v += e[m++].value;
      if (v != 0.0) {
        index.push_back(row);
        value.push_back(v);
      }
    }
    start.push_back(static_cast<CoinBigIndex>(index.size()));
    collb.push_back(lb);
    colub.push_back(ub);
    obj.push_back(cost);
    const int col = static_cast<int>(info.size());
    if (integer) integers.push_back(col);
    info.push_back(ci);
    return col;
  }

  int columns() const { return static_cast<int>(info.size()); }
  int rows() const { return static_cast<int>(rowlb.size()); }
};

struct BuiltModel {
  ColumnModel m;
  int fleet_col = -1;
  std::vector<int> cap_rows;  // every charger-capacity row
  std::vector<int> pad_rows;  // every parking row
  std::int64_t charge_columns_removed = 0;
  long long demanded_flights = 0;
};

BuiltModel build_model(const sdk::PlanningInputs& in, const MilpOptions& opt) {
  BuiltModel out;
  ColumnModel& m = out.m;
  const int S = in.steps;
  const int V = in.vertiports;
  const int K = in.soc_levels;
  const int L = K + 1;
  const bool strong = opt.formulation == Formulation::strengthened;
  const double alpha = opt.flight_weight;
  const ChargeTable table = make_charge_table(in);
  const std::vector<char> keep = undominated_charges(table);

  auto B = [&](int i, int k, int t) { return (i * L + k) * S + t; };
  for (int r = 0; r < V * L * S; ++r) m.add_row(0.0, 0.0);

  std::vector<int> demand_row(in.flight_demand.size(), -1);
  for (int i = 0; i < V; ++i)
    for (int j = 0; j < V; ++j)
      for (int t = 0; t < S; ++t) {
        const std::size_t ix = in.index(i, j, t);
        if (i != j && in.flight_demand[ix] > 0) {
          demand_row[ix] = m.add_row(in.flight_demand[ix], kInf);
          out.demanded_flights += in.flight_demand[ix];
        }
      }

  std::vector<int> cap_base(static_cast<std::size_t>(V), -1);
  for (int i = 0; i < V; ++i) {
    if (!charger_limited(in, i)) continue;
    if (strong && !charging_allowed(in, i)) continue;  // no session columns at i at all
    cap_base[static_cast<std::size_t>(i)] = m.rows();
    for (int t = 0; t < S; ++t)
      out.cap_rows.push_back(
          m.add_row(-kInf, static_cast<double>(in.chargers[static_cast<std::size_t>(i)])));
  }
  // Parking at i in step t: idle through t, charging in t, boarding for a departure in t and
  // landing for an arrival at step t + 1 (conservative: a pad may serve both in one step).
  std::vector<int> pad_base(static_cast<std::size_t>(V), -1);
  for (int i = 0; i < V; ++i) {
    if (!parking_limited(in, i)) continue;
    pad_base[static_cast<std::size_t>(i)] = m.rows();
    for (int t = 0; t < S; ++t)
      out.pad_rows.push_back(
          m.add_row(-kInf, static_cast<double>(in.parking_pads[static_cast<std::size_t>(i)])));
  }
  auto pad_row = [&](int i, long long t) {
    const int base = pad_base[static_cast<std::size_t>(i)];
    return base < 0 ? -1 : base + wrap(t, S);
  };
  const int fleet_row = strong ? m.add_row(0.0, 0.0) : -1;

  // Fleet coefficient of an arc (the number of times it spans the cut counted as the fleet).
  auto crossing = [&](int t, int length) { return static_cast<double>((t + length) / S); };

  // Places a column's fleet coefficient: in the objective (plain) or in the fleet row.
  std::vector<Entry> e;
  auto add = [&](double fleet_coef, double cost, bool integer, ColInfo ci) {
    if (fleet_coef != 0.0) {
      if (strong)
        e.push_back({fleet_row, -fleet_coef});
      else
        cost += fleet_coef;
    }
    m.add_col(cost, 0.0, kInf, integer, ci, e.data(), static_cast<int>(e.size()));
  };

  if (strong) {
    Entry f{fleet_row, 1.0};
    out.fleet_col = m.add_col(1.0, 0.0, kInf, true, {ColKind::fleet, 0, 0, 0, 0}, &f, 1);
  }

  // Flights.
  for (int i = 0; i < V; ++i)
    for (int j = 0; j < V; ++j) {
      if (i == j) continue;
      for (int t = 0; t < S; ++t) {
        const std::size_t ix = in.index(i, j, t);
        const int tau = in.flight_steps[ix];
        const int kappa = in.flight_levels[ix];
        const int kmin = opt.forbid_below_reserve ? std::max(1, kappa) : 1;
        const int arrive = wrap(static_cast<long long>(t) + tau, S);
        for (int k = kmin; k <= K; ++k) {
          e.clear();
          e.push_back({B(i, k, t), -1.0});
          e.push_back({B(j, std::max(0, k - kappa), arrive), 1.0});
          if (demand_row[ix] >= 0) e.push_back({demand_row[ix], 1.0});
          if (const int r = pad_row(i, t); r >= 0) e.push_back({r, 1.0});
          if (const int r = pad_row(j, static_cast<long long>(arrive) - 1); r >= 0)
            e.push_back({r, 1.0});
          const double fc = opt.count_boundary_aircraft ? crossing(t, tau) : 0.0;
          add(fc, alpha, true, {ColKind::flight, i, j, k, t});
        }
      }
    }

  // Charge sessions.
  for (int i = 0; i < V; ++i) {
    if (strong && !charging_allowed(in, i)) continue;
    for (int x = 0; x < L; ++x)
      for (int y = x + 1; y < L; ++y) {
        const int d = table.at(x, y);
        if (d < 0) continue;
        const bool kept = keep[static_cast<std::size_t>(x) * static_cast<std::size_t>(L) +
                               static_cast<std::size_t>(y)];
        if (strong && !kept) {
          out.charge_columns_removed += S;
          continue;
        }
        for (int t = 0; t < S; ++t) {
          e.clear();
          e.push_back({B(i, x, t), -1.0});
          e.push_back({B(i, y, wrap(static_cast<long long>(t) + d, S)), 1.0});
          if (cap_base[static_cast<std::size_t>(i)] >= 0)
            for (int s = 0; s < d; ++s)
              e.push_back(
                  {cap_base[static_cast<std::size_t>(i)] + wrap(static_cast<long long>(t) + s, S),
                   1.0});
          if (pad_base[static_cast<std::size_t>(i)] >= 0)
            for (int s = 0; s < d; ++s)
              e.push_back({pad_row(i, static_cast<long long>(t) + s), 1.0});
          const double fc = opt.count_boundary_aircraft ? crossing(t, d) : (t == 0 ? 1.0 : 0.0);
          add(fc, 0.0, true, {ColKind::charge, i, x, y, t});
        }
      }
  }

  // Idle: n(i, k, t) carried from step t-1 into step t. Integer in the plain form; continuous
  // in the strengthened one (exact: with integer flights and sessions every n(i,k,·) is an
  // integer offset of n(i,k,0), and rounding n(i,k,0) down to its integer lower bound keeps
  // every n >= 0 and does not increase the fleet).
  for (int i = 0; i < V; ++i)
    for (int k = 0; k < L; ++k)
      for (int t = 0; t < S; ++t) {
        e.clear();
        e.push_back({B(i, k, t), 1.0});
        e.push_back({B(i, k, wrap(static_cast<long long>(t) - 1, S)), -1.0});
        if (const int r = pad_row(i, static_cast<long long>(t) - 1); r >= 0) e.push_back({r, 1.0});
        const double fc =
            opt.count_boundary_aircraft ? (t == 0 ? 1.0 : 0.0) : (t == wrap(1, S) ? 1.0 : 0.0);
        add(fc, 0.0, !strong, {ColKind::idle, i, k, 0, t});
      }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Flows of a plan: what arrives, leaves and spans each cut.

struct Flows {
  int S = 0, V = 0, L = 0;
  std::vector<long long> in, out;     // (i * L + k) * S + t
  std::vector<long long> spanning;    // per cut c: aircraft on a flight or charge across it
  std::vector<long long> occupancy;   // i * S + t: sessions in progress
  std::vector<long long> ground;      // i * S + t: charging, boarding or landing (not idle)
  std::vector<long long> served;      // flights per (i, j, t)
  std::vector<std::string> problems;  // malformed records
  long long flights = 0;

  std::size_t node(int i, int k, int t) const {
    return (static_cast<std::size_t>(i) * static_cast<std::size_t>(L) +
            static_cast<std::size_t>(k)) *
               static_cast<std::size_t>(S) +
           static_cast<std::size_t>(t);
  }
};

Flows compute_flows(const sdk::PlanningInputs& in, const sdk::Plan& plan,
                    std::size_t max_problems) {
  Flows f;
  f.S = in.steps;
  f.V = in.vertiports;
  f.L = in.soc_levels + 1;
  const std::size_t nodes =
      static_cast<std::size_t>(f.V) * static_cast<std::size_t>(f.L) * static_cast<std::size_t>(f.S);
  f.in.assign(nodes, 0);
  f.out.assign(nodes, 0);
  f.spanning.assign(static_cast<std::size_t>(f.S), 0);
  f.occupancy.assign(static_cast<std::size_t>(f.V) * static_cast<std::size_t>(f.S), 0);
  f.ground.assign(f.occupancy.size(), 0);
  auto ground = [&](int i, long long t) -> long long& {
    return f.ground[static_cast<std::size_t>(i) * static_cast<std::size_t>(f.S) +
                    static_cast<std::size_t>(wrap(t, f.S))];
  };
  f.served.assign(in.flight_demand.size(), 0);
  auto problem = [&](std::string s) {
    if (f.problems.size() < max_problems) f.problems.push_back(std::move(s));
  };
  auto span = [&](int t, int length, long long count) {
    for (int s = 1; s <= length; ++s)
      f.spanning[static_cast<std::size_t>(wrap(static_cast<long long>(t) + s, f.S))] += count;
  };
  const int K = in.soc_levels;
  for (const sdk::PlannedFlight& p : plan.flights) {
    const std::string what = "flight " + route(p.origin, p.destination) + " at step " +
                             std::to_string(p.departure_step) + " level " +
                             std::to_string(p.soc_level);
    if (p.origin < 0 || p.origin >= f.V || p.destination < 0 || p.destination >= f.V ||
        p.origin == p.destination || p.departure_step < 0 || p.departure_step >= f.S) {
      problem(what + ": vertiport or step out of range");
      continue;
    }
    if (p.count < 1) {
      problem(what + ": count " + std::to_string(p.count) + " < 1");
      continue;
    }
    if (p.soc_level < 0 || p.soc_level > K) {
      problem(what + ": level outside [0, " + std::to_string(K) + "]");
      continue;
    }
    const std::size_t ix = in.index(p.origin, p.destination, p.departure_step);
    const int tau = in.flight_steps[ix];
    const int kappa = in.flight_levels[ix];
    if (p.soc_level == 0) problem(what + ": departs at level 0 (the reserve)");
    if (p.soc_level < kappa)
      problem(what + ": uses " + std::to_string(kappa) + " levels and would land " +
              std::to_string(kappa - p.soc_level) + " level(s) below the reserve");
    f.out[f.node(p.origin, p.soc_level, p.departure_step)] += p.count;
    f.in[f.node(p.destination, std::max(0, p.soc_level - kappa),
                wrap(static_cast<long long>(p.departure_step) + tau, f.S))] += p.count;
    f.served[ix] += p.count;
    f.flights += p.count;
    ground(p.origin, p.departure_step) += p.count;
    ground(p.destination, static_cast<long long>(p.departure_step) + tau - 1) += p.count;
    span(p.departure_step, tau, p.count);
  }
  for (const sdk::PlannedCharge& c : plan.charges) {
    const std::string what = "charge at " + std::to_string(c.vertiport) + " step " +
                             std::to_string(c.start_step) + " levels " +
                             std::to_string(c.from_level) + "->" + std::to_string(c.to_level);
    if (c.vertiport < 0 || c.vertiport >= f.V || c.start_step < 0 || c.start_step >= f.S ||
        c.from_level < 0 || c.to_level > K || c.from_level >= c.to_level) {
      problem(what + ": vertiport, step or levels out of range");
      continue;
    }
    if (c.count < 1) {
      problem(what + ": count " + std::to_string(c.count) + " < 1");
      continue;
    }
    const int d = in.charge_steps(c.from_level, c.to_level);
    if (d < 0) {
      problem(what + ": target level unreachable (a charge time is not finite)");
      continue;
    }
    if (!charging_allowed(in, c.vertiport)) problem(what + ": vertiport has no charger");
    f.out[f.node(c.vertiport, c.from_level, c.start_step)] += c.count;
    f.in[f.node(c.vertiport, c.to_level, wrap(static_cast<long long>(c.start_step) + d, f.S))] +=
        c.count;
    for (int s = 0; s < d; ++s) {
      f.occupancy[static_cast<std::size_t>(c.vertiport) * static_cast<std::size_t>(f.S) +
                  static_cast<std::size_t>(wrap(static_cast<long long>(c.start_step) + s, f.S))] +=
          c.count;
      ground(c.vertiport, static_cast<long long>(c.start_step) + s) += c.count;
    }
    span(c.start_step, d, c.count);
  }
  return f;
}

// Smallest initial idle per (i, k) that keeps every n(i, k, t) >= 0.
std::vector<int> minimal_initial_idle(const Flows& f) {
  std::vector<int> idle(static_cast<std::size_t>(f.V) * static_cast<std::size_t>(f.L), 0);
  for (int i = 0; i < f.V; ++i)
    for (int k = 0; k < f.L; ++k) {
      long long bal = 0, low = 0;
      for (int t = 0; t < f.S; ++t) {
        bal += f.in[f.node(i, k, t)] - f.out[f.node(i, k, t)];
        low = std::min(low, bal);
      }
      idle[static_cast<std::size_t>(i) * static_cast<std::size_t>(f.L) +
           static_cast<std::size_t>(k)] = static_cast<int>(-low);
    }
  return idle;
}

std::vector<int> cut_counts(const sdk::PlanningInputs& in, const sdk::Plan& plan, const Flows& f) {
  std::vector<long long> idle(static_cast<std::size_t>(f.V) * static_cast<std::size_t>(f.L), 0);
  for (std::size_t q = 0; q < idle.size() && q < plan.initial_idle.size(); ++q)
    idle[q] = plan.initial_idle[q];
  std::vector<int> counts(static_cast<std::size_t>(in.steps), 0);
  for (int t = 0; t < f.S; ++t) {
    long long total = f.spanning[static_cast<std::size_t>(t)];
    for (long long v : idle) total += v;
    counts[static_cast<std::size_t>(t)] = static_cast<int>(total);
    for (int i = 0; i < f.V; ++i)
      for (int k = 0; k < f.L; ++k)
        idle[static_cast<std::size_t>(i) * static_cast<std::size_t>(f.L) +
             static_cast<std::size_t>(k)] += f.in[f.node(i, k, t)] - f.out[f.node(i, k, t)];
  }
  return counts;
}

// ---------------------------------------------------------------------------------------------
// LP helpers.

// Solves the current LP from scratch (primal simplex after presolve: on this model it is much
// faster than CLP's default dual; see docs/performance.md).
void initial_lp(OsiClpSolverInterface& solver, double seconds) {
  solver.getModelPtr()->setMaximumSeconds(std::max(0.01, seconds));
  ClpSolve options;
  options.setSolveType(ClpSolve::usePrimal);
  options.setPresolveType(ClpSolve::presolveOn);
  solver.setSolveOptions(options);
  solver.initialSolve();
}

// Re-solves from the current basis: primal simplex after objective changes, dual after bound
// changes.
void resolve_lp(OsiClpSolverInterface& solver, double seconds, bool dual = false) {
  solver.getModelPtr()->setMaximumSeconds(std::max(0.01, seconds));
  solver.setHintParam(OsiDoDualInResolve, dual, OsiHintDo);
  solver.resolve();
}

// ---------------------------------------------------------------------------------------------
// Fractional diving: the primal heuristic at a fixed fleet.
//
// From an optimal LP solution, rounds a batch of the integer columns whose values are closest to
// an integer (lower bound raised to ceil(x) when the fraction is >= 0.5, upper bound lowered to
// floor(x) otherwise), re-solves the LP with the primal simplex from the current basis (the
// dual simplex, the usual choice after bound changes, is 5-20x slower here) and repeats until
// the LP solution is integral. The batch doubles after a success. A batch that makes the LP
// infeasible is undone and retried at half the size; a single column is then tried the other way
// round. Once few columns are fractional (where rounding tends to fail batch after batch), the
// end game hands the neighbourhood of the LP point to `search` (branch and cut with every
// integral column fixed and every fractional one between its floor and ceiling): a small MIP
// that is solved, or found empty, in seconds. Returns the integral solution, or an empty vector.
// The column bounds are restored on return.
using NeighbourhoodSearch = std::function<std::vector<double>(double seconds)>;

std::vector<double> fractional_dive(OsiClpSolverInterface& solver, const std::vector<int>& integers,
                                    Clock::time_point deadline, int& rounds,
                                    const NeighbourhoodSearch& search, const sdk::Log& log) {
  const int n = solver.getNumCols();
  const std::vector<double> lb0(solver.getColLower(), solver.getColLower() + n);
  const std::vector<double> ub0(solver.getColUpper(), solver.getColUpper() + n);
  auto seconds = [&]() { return std::chrono::duration<double>(deadline - Clock::now()).count(); };
  std::vector<double> result;
  std::size_t batch = 64;
  // A re-solve that takes far more iterations than the last successful one is usually heading
  // for infeasibility: it is stopped and counted as a failure.
  int good_iterations = 2000;
  ClpSimplex* clp = solver.getModelPtr();
  const int max_iterations0 = clp->maximumIterations();
  struct Change {
    int col;
    double lb, ub;  // previous bounds
  };
  rounds = 0;
  std::size_t end_game_at = std::numeric_limits<std::size_t>::max();
  bool optimal = solver.isProvenOptimal();
  while (Clock::now() < deadline && optimal) {
    ++rounds;
    const double* x = solver.getColSolution();
    std::vector<std::pair<double, int>> frac;  // (distance to the nearest integer, column)
    for (int c : integers) {
      const double f = x[c] - std::floor(x[c]);
      if (f > 1e-6 && f < 1.0 - 1e-6) frac.push_back({std::min(f, 1.0 - f), c});
    }
    if (frac.empty()) {
      result.assign(x, x + n);
      break;
    }
    if (search && frac.size() <= kEndGameColumns && 2 * frac.size() <= end_game_at) {
      end_game_at = frac.size();
      std::vector<Change> changes;
      for (int c : integers) {
        const double lo = std::floor(x[c] + 1e-6), hi = std::ceil(x[c] - 1e-6);
        changes.push_back({c, solver.getColLower()[c], solver.getColUpper()[c]});
        solver.setColBounds(c, std::max(lo, changes.back().lb), std::min(hi, changes.back().ub));
      }
      const Clock::time_point s0 = Clock::now();
      std::vector<double> found = search(std::min(seconds(), kEndGameSeconds));
      for (const Change& ch : changes) solver.setColBounds(ch.col, ch.lb, ch.ub);
      if (log.enabled(sdk::LogLevel::debug))
        log.debug("planner: dive: neighbourhood of " + std::to_string(frac.size()) +
                  " fractional columns: " + (found.empty() ? "no schedule" : "a schedule") +
                  " in " + fmt("%.3f s", seconds_since(s0)));
      if (!found.empty()) {
        result = std::move(found);
        break;
      }
      x = solver.getColSolution();
    }
    std::sort(frac.begin(), frac.end());
    const std::vector<double> xs(x, x + n);
    const std::unique_ptr<CoinWarmStart> basis(solver.getWarmStart());
    bool moved = false;
    for (int flip = 0; flip < 2 && !moved; ++flip) {
      std::size_t size = std::min(batch, frac.size());
      while (size >= 1 && Clock::now() < deadline) {
        std::vector<Change> changes;
        for (std::size_t q = 0; q < size; ++q) {
          const int c = frac[q].second;
          const double v = xs[static_cast<std::size_t>(c)];
          const bool up = (v - std::floor(v) >= 0.5) != (flip == 1);
          changes.push_back({c, solver.getColLower()[c], solver.getColUpper()[c]});
          if (up)
            solver.setColLower(c, std::ceil(v));
          else
            solver.setColUpper(c, std::floor(v));
        }
        const Clock::time_point r0 = Clock::now();
        clp->setMaximumIterations(3 * good_iterations);
        resolve_lp(solver, seconds());
        clp->setMaximumIterations(max_iterations0);
        if (log.enabled(sdk::LogLevel::debug))
          log.debug("planner: dive: " + std::to_string(frac.size()) + " fractional, rounded " +
                    std::to_string(size) + (flip ? " (flipped)" : "") + ": " +
                    (solver.isProvenOptimal() ? "LP " + fmt("%.3f", solver.getObjValue())
                                              : std::string("infeasible or stopped")) +
                    ", " + std::to_string(solver.getIterationCount()) + " iterations, " +
                    fmt("%.3f s", seconds_since(r0)));
        if (solver.isProvenOptimal()) {
          moved = true;
          // Double after a first-try success; after a failure stay at the size that worked.
          batch =
              size == std::min(batch, frac.size()) ? std::min<std::size_t>(2 * size, 1024) : size;
          good_iterations = std::max(500, solver.getIterationCount());
          break;
        }
        // Undo: the bounds and the basis of the last optimal LP (whose solution is xs).
        for (const Change& ch : changes) solver.setColBounds(ch.col, ch.lb, ch.ub);
        solver.setWarmStart(basis.get());
        if (size == 1) break;
        size /= 2;
      }
      if (flip == 0 && !moved) batch = 1;
    }
    if (!moved) break;
    optimal = solver.isProvenOptimal();
  }
  for (int c = 0; c < n; ++c)
    solver.setColBounds(c, lb0[static_cast<std::size_t>(c)], ub0[static_cast<std::size_t>(c)]);
  return result;
}

// Passed to CbcMain1; it needs a function pointer.
int cbc_callback(CbcModel*, int) {
  return 0;
}

struct CbcOutcome {
  bool has_solution = false;
  bool proven_infeasible = false;
  bool time_limit = false;
  bool finished = false;  // search completed (optimal, or stopped by the gap setting)
  std::vector<double> solution;
  double objective = kInf;
  double bound = -kInf;
};

CbcOutcome run_cbc(OsiClpSolverInterface& solver, CbcLogHandler& handler, const MilpOptions& opt,
                   double seconds, double increment, double cutoff = kInf) {
  // CBC starts with an initial solve of the LP handed over: from the basis already there
  // (the caller solved it), not from scratch after a presolve.
  solver.setHintParam(OsiDoPresolveInInitial, false, OsiHintDo);
  // CBC's -sec governs its search; its LP solves before that (after preprocessing) stop at the
  // solver's own limit, which the copy below inherits. A root LP stopped this way gives CBC no
  // bound (stage_of drops what it reports then).
  solver.getModelPtr()->setMaximumSeconds(std::max(0.01, seconds));
  CbcModel model(solver);
  model.passInMessageHandler(&handler);
  model.solver()->passInMessageHandler(&handler);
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
  args.push_back("-solve");
  args.push_back("-quit");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  CbcMain1(static_cast<int>(argv.size()), argv.data(), model, cbc_callback, data);

  CbcOutcome r;
  r.time_limit = model.isSecondsLimitReached();
  r.proven_infeasible = model.isProvenInfeasible();
  r.finished = model.status() == 0 && !r.time_limit;
  if (model.bestSolution() != nullptr && model.getObjValue() < 1e40) {
    r.has_solution = true;
    r.solution.assign(model.bestSolution(), model.bestSolution() + solver.getNumCols());
    r.objective = model.getObjValue();
  }
  r.bound = model.getBestPossibleObjValue();
  return r;
}

// Energy-free min-cost circulation (see energy_free_fleet_bound).
double energy_free_lp(const sdk::PlanningInputs& in) {
  const int S = in.steps, V = in.vertiports;
  ColumnModel m;
  for (int r = 0; r < V * S; ++r) m.add_row(0.0, 0.0);
  std::array<Entry, 2> e{};
  for (int i = 0; i < V; ++i)
    for (int t = 0; t < S; ++t) {
      e[0] = {i * S + t, 1.0};
      e[1] = {i * S + wrap(static_cast<long long>(t) - 1, S), -1.0};
      m.add_col(t == 0 ? 1.0 : 0.0, 0.0, kInf, false, {ColKind::idle, i, 0, 0, t}, e.data(), 2);
    }
  for (int i = 0; i < V; ++i)
    for (int j = 0; j < V; ++j) {
      if (i == j) continue;
      for (int t = 0; t < S; ++t) {
        const std::size_t ix = in.index(i, j, t);
        const int tau = in.flight_steps[ix];
        e[0] = {i * S + t, -1.0};
        e[1] = {j * S + wrap(static_cast<long long>(t) + tau, S), 1.0};
        m.add_col(static_cast<double>((t + tau) / S), std::max(0, in.flight_demand[ix]), kInf,
                  false, {ColKind::flight, i, j, 0, t}, e.data(), 2);
      }
    }
  CoinPackedMatrix matrix(true, m.rows(), m.columns(), static_cast<CoinBigIndex>(m.index.size()),
                          m.value.data(), m.index.data(), m.start.data(), nullptr);
  ClpSimplex lp;
  lp.setLogLevel(0);
  lp.loadProblem(matrix, m.collb.data(), m.colub.data(), m.obj.data(), m.rowlb.data(),
                 m.rowub.data());
  lp.primal();
  if (!lp.isProvenOptimal()) return -1.0;
  return lp.objectiveValue();
}

}  // namespace

const char* to_string(Formulation f) {
  return f == Formulation::plain ? "plain" : "strengthened";
}

std::vector<std::string> check_inputs(const sdk::PlanningInputs& in) {
  std::vector<std::string> p;
  if (in.vertiports < 1)
    p.push_back("vertiports must be >= 1, got " + std::to_string(in.vertiports));
  if (in.steps < 1) p.push_back("steps must be >= 1, got " + std::to_string(in.steps));
  if (!(in.step_s > 0.0) || !std::isfinite(in.step_s))
    p.push_back("step_s must be a positive number of seconds, got " + fmt("%g", in.step_s));
  if (in.soc_levels < 1)
    p.push_back("soc_levels must be >= 1, got " + std::to_string(in.soc_levels));
  if (!p.empty()) return p;
  const std::size_t n = static_cast<std::size_t>(in.vertiports) *
                        static_cast<std::size_t>(in.vertiports) *
                        static_cast<std::size_t>(in.steps);
  auto size_check = [&](const std::vector<int>& v, const char* name) {
    if (v.size() != n)
      p.push_back(std::string(name) + " has " + std::to_string(v.size()) +
                  " entries, expected vertiports^2 * steps = " + std::to_string(n));
  };
  size_check(in.flight_demand, "flight_demand");
  size_check(in.flight_steps, "flight_steps");
  size_check(in.flight_levels, "flight_levels");
  if (in.charge_time_s.size() != static_cast<std::size_t>(in.soc_levels))
    p.push_back("charge_time_s has " + std::to_string(in.charge_time_s.size()) +
                " entries, expected soc_levels = " + std::to_string(in.soc_levels));
  if (!in.chargers.empty() && in.chargers.size() != static_cast<std::size_t>(in.vertiports))
    p.push_back("chargers has " + std::to_string(in.chargers.size()) +
                " entries, expected vertiports = " + std::to_string(in.vertiports) +
                " (or none: no limit)");
  if (!in.parking_pads.empty() && in.parking_pads.size() != static_cast<std::size_t>(in.vertiports))
    p.push_back("parking_pads has " + std::to_string(in.parking_pads.size()) +
                " entries, expected vertiports = " + std::to_string(in.vertiports) +
                " (or none: no limit)");
  if (!p.empty()) return p;
  for (std::size_t k = 0; k < in.charge_time_s.size(); ++k)
    if (std::isnan(in.charge_time_s[k]) || in.charge_time_s[k] < 0.0)
      p.push_back("charge_time_s[" + std::to_string(k) + "] (level " + std::to_string(k) + "->" +
                  std::to_string(k + 1) + ") must be >= 0 (or infinite: unreachable), got " +
                  fmt("%g", in.charge_time_s[k]));
  for (int i = 0; i < in.vertiports; ++i)
    for (int j = 0; j < in.vertiports; ++j)
      for (int t = 0; t < in.steps; ++t) {
        const std::size_t ix = in.index(i, j, t);
        const std::string where = route(i, j) + " at " + at_step(in, t);
        if (in.flight_demand[ix] < 0) p.push_back("flight_demand " + where + " is negative");
        if (i == j) {
          if (in.flight_demand[ix] != 0)
            p.push_back("flight_demand " + where + " is on the diagonal");
          continue;
        }
        if (in.flight_steps[ix] < 1)
          p.push_back("flight_steps " + where + " must be >= 1, got " +
                      std::to_string(in.flight_steps[ix]));
        if (in.flight_levels[ix] < 0)
          p.push_back("flight_levels " + where + " must be >= 0, got " +
                      std::to_string(in.flight_levels[ix]));
        if (p.size() >= 20) return p;
      }
  return p;
}

std::vector<std::string> structural_infeasibilities(const sdk::PlanningInputs& in,
                                                    bool forbid_below_reserve) {
  std::vector<std::string> p;
  if (!check_inputs(in).empty()) return p;
  const int K = in.soc_levels;
  bool any_charger = false;
  for (int i = 0; i < in.vertiports; ++i) any_charger = any_charger || charging_allowed(in, i);
  std::size_t more = 0;
  auto add = [&](std::string s) {
    if (p.size() < 10)
      p.push_back(std::move(s));
    else
      ++more;
  };
  for (int i = 0; i < in.vertiports; ++i)
    for (int j = 0; j < in.vertiports; ++j)
      for (int t = 0; t < in.steps; ++t) {
        const std::size_t ix = in.index(i, j, t);
        const int f = i == j ? 0 : in.flight_demand[ix];
        if (f <= 0) continue;
        const int kappa = in.flight_levels[ix];
        const std::string what = "demand of " + std::to_string(f) + " flight(s) " + route(i, j) +
                                 " at " + at_step(in, t) +
                                 " uses kappa = " + std::to_string(kappa) + " level(s)";
        const int padless =
            parking_limited(in, i) && in.parking_pads[static_cast<std::size_t>(i)] == 0   ? i
            : parking_limited(in, j) && in.parking_pads[static_cast<std::size_t>(j)] == 0 ? j
                                                                                          : -1;
        if (padless >= 0) {
          add(what + " but vertiport " + std::to_string(padless) +
              " has no parking pad: no aircraft can board or land there");
          continue;
        }
        if (forbid_below_reserve && kappa > K) {
          add(what + " but only K = " + std::to_string(K) +
              " levels lie above the reserve: no SoC level can serve it without landing below the "
              "reserve");
          continue;
        }
        if (kappa >= 1 && !any_charger) {
          add(what + " and no vertiport has a charger: a periodic day cannot restore the energy");
          continue;
        }
        // A departure at level k must later be recharged through levels k-kappa+1..k.
        bool servable = !forbid_below_reserve || kappa == 0;
        for (int k = std::max(1, kappa); k <= K && !servable; ++k) {
          bool finite = true;
          for (int l = std::max(1, k - kappa + 1); l <= k; ++l)
            finite = finite && std::isfinite(in.charge_time_s[static_cast<std::size_t>(l - 1)]);
          servable = finite;
        }
        if (!servable)
          add(what +
              " but every departure level needs a recharge through a level whose charge "
              "time is infinite");
      }
  if (more > 0)
    p.push_back("... and " + std::to_string(more) + " more demanded step(s) like these");
  return p;
}

int energy_free_fleet_bound(const sdk::PlanningInputs& in) {
  if (!check_inputs(in).empty()) return 0;
  std::lock_guard<std::mutex> lock(cbc_mutex());
  const double v = energy_free_lp(in);
  if (v < 0.0) return 0;
  return static_cast<int>(std::ceil(v - 1e-6));
}

int deficit_fleet_without_repositioning(const sdk::PlanningInputs& in) {
  if (!check_inputs(in).empty()) return -1;
  const int S = in.steps, V = in.vertiports;
  std::vector<long long> net(static_cast<std::size_t>(V) * static_cast<std::size_t>(S), 0);
  long long in_air = 0;
  for (int i = 0; i < V; ++i)
    for (int j = 0; j < V; ++j) {
      if (i == j) continue;
      for (int t = 0; t < S; ++t) {
        const std::size_t ix = in.index(i, j, t);
        const long long f = in.flight_demand[ix];
        if (f <= 0) continue;
        const int tau = in.flight_steps[ix];
        net[static_cast<std::size_t>(i) * static_cast<std::size_t>(S) +
            static_cast<std::size_t>(t)] += f;
        net[static_cast<std::size_t>(j) * static_cast<std::size_t>(S) +
            static_cast<std::size_t>(wrap(static_cast<long long>(t) + tau, S))] -= f;
        in_air += f * ((t + tau) / S);
      }
    }
  long long total = in_air;
  for (int i = 0; i < V; ++i) {
    long long cum = 0, peak = 0;
    for (int t = 0; t < S; ++t) {
      cum += net[static_cast<std::size_t>(i) * static_cast<std::size_t>(S) +
                 static_cast<std::size_t>(t)];
      peak = std::max(peak, cum);
    }
    if (cum != 0)
      return -1;  // departures and arrivals differ: no periodic schedule without repositioning
    total += peak;
  }
  return static_cast<int>(total);
}

std::vector<int> aircraft_at_cuts(const sdk::PlanningInputs& in, const sdk::Plan& plan) {
  if (!check_inputs(in).empty()) return {};
  const Flows f = compute_flows(in, plan, 0);
  return cut_counts(in, plan, f);
}

std::vector<std::string> verify_plan(const sdk::PlanningInputs& in, const sdk::Plan& plan,
                                     std::size_t max_problems) {
  std::vector<std::string> p = check_inputs(in);
  if (!p.empty()) {
    p.insert(p.begin(), "inputs are malformed");
    return p;
  }
  auto problem = [&](std::string s) {
    if (p.size() < max_problems) p.push_back(std::move(s));
  };
  const int S = in.steps, V = in.vertiports, L = in.soc_levels + 1;
  const std::size_t cells = static_cast<std::size_t>(V) * static_cast<std::size_t>(L);
  if (plan.initial_idle.size() != cells) {
    problem("initial_idle has " + std::to_string(plan.initial_idle.size()) +
            " entries, expected vertiports * (K + 1) = " + std::to_string(cells));
    return p;
  }
  for (std::size_t q = 0; q < cells; ++q)
    if (plan.initial_idle[q] < 0)
      problem("initial_idle at vertiport " + std::to_string(q / static_cast<std::size_t>(L)) +
              " level " + std::to_string(q % static_cast<std::size_t>(L)) + " is negative");
  Flows f = compute_flows(in, plan, max_problems);
  for (std::string& s : f.problems) problem(std::move(s));

  // Demand.
  for (int i = 0; i < V; ++i)
    for (int j = 0; j < V; ++j)
      for (int t = 0; t < S; ++t) {
        const std::size_t ix = in.index(i, j, t);
        if (i != j && f.served[ix] < in.flight_demand[ix])
          problem("demand " + route(i, j) + " at " + at_step(in, t) + ": " +
                  std::to_string(f.served[ix]) + " flight(s) planned, " +
                  std::to_string(in.flight_demand[ix]) + " demanded");
      }

  // Conservation at every (i, k, t) and closure of the periodic day.
  std::vector<long long> idle(plan.initial_idle.begin(), plan.initial_idle.end());
  std::vector<long long> parked = f.ground;  // + idle through each step, below
  for (int t = 0; t < S; ++t)
    for (int i = 0; i < V; ++i)
      for (int k = 0; k < L; ++k) {
        long long& n = idle[static_cast<std::size_t>(i) * static_cast<std::size_t>(L) +
                            static_cast<std::size_t>(k)];
        const long long available = n + f.in[f.node(i, k, t)];
        const long long used = f.out[f.node(i, k, t)];
        if (used > available)
          problem("vertiport " + std::to_string(i) + " level " + std::to_string(k) + " " +
                  at_step(in, t) + ": " + std::to_string(used) +
                  " aircraft depart or start charging but only " + std::to_string(available) +
                  " are there");
        n = available - used;
        parked[static_cast<std::size_t>(i) * static_cast<std::size_t>(S) +
               static_cast<std::size_t>(t)] += n;
      }
  for (int i = 0; i < V; ++i)
    for (int k = 0; k < L; ++k) {
      const std::size_t q =
          static_cast<std::size_t>(i) * static_cast<std::size_t>(L) + static_cast<std::size_t>(k);
      if (idle[q] != plan.initial_idle[q])
        problem("the day does not close at vertiport " + std::to_string(i) + " level " +
                std::to_string(k) + ": " + std::to_string(idle[q]) + " idle after step " +
                std::to_string(S - 1) + ", " + std::to_string(plan.initial_idle[q]) + " at step 0");
    }

  // The same number of aircraft at every cut, equal to the fleet.
  const std::vector<int> cuts = cut_counts(in, plan, f);
  for (int c = 0; c < S; ++c)
    if (cuts[static_cast<std::size_t>(c)] != plan.fleet_size) {
      problem("fleet_size is " + std::to_string(plan.fleet_size) + " but " +
              std::to_string(cuts[static_cast<std::size_t>(c)]) +
              " aircraft are present at the cut before " + at_step(in, c) +
              " (idle + in flight + charging)");
      break;
    }
  if (!cuts.empty()) {
    const auto [lo, hi] = std::minmax_element(cuts.begin(), cuts.end());
    if (*lo != *hi)
      problem("aircraft are not conserved over the day: between " + std::to_string(*lo) + " and " +
              std::to_string(*hi) + " present at the cuts");
  }

  // Charger capacity.
  if (!in.chargers.empty())
    for (int i = 0; i < V; ++i) {
      const int cap = in.chargers[static_cast<std::size_t>(i)];
      if (cap < 0) continue;
      for (int t = 0; t < S; ++t) {
        const long long busy =
            f.occupancy[static_cast<std::size_t>(i) * static_cast<std::size_t>(S) +
                        static_cast<std::size_t>(t)];
        if (busy > cap) {
          problem("vertiport " + std::to_string(i) + " " + at_step(in, t) + ": " +
                  std::to_string(busy) + " charge sessions in progress, " + std::to_string(cap) +
                  " charger(s)");
          break;
        }
      }
    }
  // Parking.
  for (int i = 0; i < V; ++i) {
    if (!parking_limited(in, i)) continue;
    const int cap = in.parking_pads[static_cast<std::size_t>(i)];
    for (int t = 0; t < S; ++t) {
      const long long n = parked[static_cast<std::size_t>(i) * static_cast<std::size_t>(S) +
                                 static_cast<std::size_t>(t)];
      if (n > cap) {
        problem("vertiport " + std::to_string(i) + " " + at_step(in, t) + ": " + std::to_string(n) +
                " aircraft on the ground (idle, charging, boarding or landing), " +
                std::to_string(cap) + " parking pad(s)");
        break;
      }
    }
  }
  return p;
}

// ---------------------------------------------------------------------------------------------
// The solve driver.

namespace {

// A schedule before it becomes a Plan: records may repeat (they are merged).
struct Schedule {
  std::vector<sdk::PlannedFlight> flights;
  std::vector<sdk::PlannedCharge> charges;
};

// Merges and sorts the records, then derives initial idle (the least that keeps every idle
// count >= 0), the fleet (aircraft at the cut before step 0, or the paper's count) and the
// objective.
void assemble_plan(const sdk::PlanningInputs& in, const MilpOptions& opt, Schedule s,
                   sdk::Plan& plan) {
  std::sort(s.flights.begin(), s.flights.end(), [](const auto& p, const auto& q) {
    return std::tie(p.departure_step, p.origin, p.destination, p.soc_level) <
           std::tie(q.departure_step, q.origin, q.destination, q.soc_level);
  });
  std::sort(s.charges.begin(), s.charges.end(), [](const auto& p, const auto& q) {
    return std::tie(p.start_step, p.vertiport, p.from_level, p.to_level) <
           std::tie(q.start_step, q.vertiport, q.from_level, q.to_level);
  });
  plan.flights.clear();
  plan.charges.clear();
  for (const sdk::PlannedFlight& f : s.flights) {
    if (!plan.flights.empty()) {
      sdk::PlannedFlight& b = plan.flights.back();
      if (b.departure_step == f.departure_step && b.origin == f.origin &&
          b.destination == f.destination && b.soc_level == f.soc_level) {
        b.count += f.count;
        continue;
      }
    }
    plan.flights.push_back(f);
  }
  for (const sdk::PlannedCharge& c : s.charges) {
    if (!plan.charges.empty()) {
      sdk::PlannedCharge& b = plan.charges.back();
      if (b.start_step == c.start_step && b.vertiport == c.vertiport &&
          b.from_level == c.from_level && b.to_level == c.to_level) {
        b.count += c.count;
        continue;
      }
    }
    plan.charges.push_back(c);
  }
  const Flows flows = compute_flows(in, plan, 0);
  plan.initial_idle = minimal_initial_idle(flows);
  if (opt.count_boundary_aircraft) {
    const std::vector<int> cuts = cut_counts(in, plan, flows);
    plan.fleet_size = cuts.empty() ? 0 : cuts.front();
  } else {
    // The paper's count: idle during step 0 (carried into step 1) plus sessions starting in 0.
    long long naive = 0;
    for (int i = 0; i < flows.V; ++i)
      for (int k = 0; k < flows.L; ++k)
        naive += plan.initial_idle[static_cast<std::size_t>(i) * static_cast<std::size_t>(flows.L) +
                                   static_cast<std::size_t>(k)] +
                 flows.in[flows.node(i, k, 0)] - flows.out[flows.node(i, k, 0)];
    for (const sdk::PlannedCharge& c : plan.charges)
      if (c.start_step == 0) naive += c.count;
    plan.fleet_size = static_cast<int>(naive);
  }
  plan.objective = plan.fleet_size + opt.flight_weight * static_cast<double>(flows.flights);
}

long long flight_count(const sdk::Plan& plan) {
  long long n = 0;
  for (const sdk::PlannedFlight& f : plan.flights) n += f.count;
  return n;
}

// Outcome of one CBC run.
struct Stage {
  enum Kind { solution, infeasible, no_solution_time, no_solution_other } kind = no_solution_other;
  Schedule schedule;
  bool finished = false;  // CBC completed its search
  double bound = -kInf;   // CBC's best possible objective
};

// `plausible`: the largest believable bound. CBC stopped inside its root LP reports values of
// the size of CLP's infeasibility weights (1e10 and up) as its best bound; those are no bound.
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

// Writes the loaded MILP as MPS under a temporary name, then renames it: a reader never sees a
// half-written file. Returns false when the file could not be written.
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
  std::filesystem::rename(written, file, ec);
  if (ec) std::filesystem::remove(written, ec);
  return !ec;
}

// The arc model loaded into CLP.
struct ArcModel {
  BuiltModel bm;
  OsiClpSolverInterface solver;
};

void load_arc_model(const sdk::PlanningInputs& in, const MilpOptions& opt, CbcLogHandler& handler,
                    ArcModel& a, MilpReport& rep, const sdk::Log& log) {
  const Clock::time_point b0 = Clock::now();
  a.bm = build_model(in, opt);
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

// `increment`: the least improvement of a new solution (exact when objective values of integer
// solutions are spaced by more than that); `cutoff`: only solutions below it count.
Stage run_arc_cbc(ArcModel& a, const MilpOptions& opt, CbcLogHandler& handler, double seconds,
                  double increment, double cutoff, MilpReport& rep) {
  const Clock::time_point mip0 = Clock::now();
  // The LP handed over was just optimised: a bound far beyond its value is not believable.
  const double plausible =
      a.solver.isProvenOptimal() ? 1e3 * std::max(1e3, std::abs(a.solver.getObjValue())) : 1e9;
  const CbcOutcome r = run_cbc(a.solver, handler, opt, seconds, increment, cutoff);
  rep.mip_s += seconds_since(mip0);
  Stage st = stage_of(r, plausible);
  if (st.kind == Stage::solution) st.schedule = arc_schedule(a.bm.m, r.solution);
  return st;
}

// The least number of flights of a schedule whose flights LP (or branch-and-cut bound) is `lp`:
// its ceiling, with a tolerance for CLP's and CBC's. With two vertiports the number is even:
// over a periodic day each vertiport sees as many departures as arrivals (sum its flow balance
// over the day), so there are as many flights A -> B as B -> A.
long long flights_at_least(const sdk::PlanningInputs& in, double lp) {
  if (!(lp > 0.0) || !std::isfinite(lp)) return 0;
  const auto n = static_cast<long long>(std::ceil(lp - 1e-4 * std::max(1.0, std::fabs(lp))));
  return in.vertiports == 2 && n % 2 != 0 ? n + 1 : n;
}

}  // namespace

MilpReport solve_fleet_milp_report(const sdk::PlanningInputs& in, const MilpOptions& opt,
                                   const sdk::Log& log) {
  const Clock::time_point t0 = Clock::now();
  const Clock::time_point deadline =
      t0 + std::chrono::duration_cast<Clock::duration>(
               std::chrono::duration<double>(std::max(0.0, opt.time_limit_s)));
  MilpReport rep;
  sdk::Plan& plan = rep.plan;
  const double alpha = opt.flight_weight;
  auto remaining = [&]() { return std::chrono::duration<double>(deadline - Clock::now()).count(); };
  auto finish = [&]() -> MilpReport& {
    plan.solve_s = seconds_since(t0);
    return rep;
  };

  if (std::vector<std::string> bad = check_inputs(in); !bad.empty()) {
    plan.status = sdk::PlanStatus::error;
    plan.message = "invalid planning inputs: " + bad.front();
    for (std::size_t q = 1; q < bad.size() && q < 5; ++q) plan.message += "; " + bad[q];
    log.error("planner: " + plan.message);
    return finish();
  }
  if (!(opt.flight_weight >= 0.0) || !std::isfinite(opt.flight_weight) ||
      !(opt.time_limit_s > 0.0)) {
    plan.status = sdk::PlanStatus::error;
    plan.message = "invalid options: flight_weight must be >= 0 and time_limit > 0";
    return finish();
  }
  if (std::vector<std::string> why = structural_infeasibilities(in, opt.forbid_below_reserve);
      !why.empty()) {
    plan.status = sdk::PlanStatus::infeasible;
    plan.message = "infeasible: " + why.front();
    for (std::size_t q = 1; q < why.size(); ++q) plan.message += "; " + why[q];
    log.warn("planner: " + plan.message);
    return finish();
  }

  const bool strong = opt.formulation == Formulation::strengthened;
  // The coarse pass (before the solver lock: it is a solve of its own).
  std::optional<Schedule> lifted;
  if (strong && opt.coarse_first && opt.count_boundary_aircraft && opt.forbid_below_reserve &&
      in.soc_levels >= 24 && in.soc_levels % 2 == 0) {
    const Clock::time_point c0 = Clock::now();
    const sdk::PlanningInputs coarse = coarse_inputs(in);
    MilpOptions copt = opt;
    copt.time_limit_s = 0.4 * opt.time_limit_s;
    copt.model_file.clear();
    log.info("planner: coarse pass on " + std::to_string(coarse.soc_levels) + " levels first");
    const MilpReport cr = solve_fleet_milp_report(coarse, copt, log);
    if (cr.plan.status == sdk::PlanStatus::optimal || cr.plan.status == sdk::PlanStatus::feasible)
      if (std::optional<LiftedSchedule> l = lift_schedule(in, coarse, cr.plan))
        lifted = Schedule{std::move(l->flights), std::move(l->charges)};
    rep.coarse_s = seconds_since(c0);
    log.info("planner: coarse pass: " + std::string(sdk::to_string(cr.plan.status)) +
             (lifted ? ", fleet " + std::to_string(cr.plan.fleet_size) + " lifted to " +
                           std::to_string(in.soc_levels) + " levels"
                     : std::string(", nothing to lift")) +
             " in " + fmt("%.3f s", rep.coarse_s));
  }

  std::lock_guard<std::mutex> lock(cbc_mutex());
  // Objective values of different integer solutions differ by at least α (fleet and flights
  // are integers and α · flights < 1).
  const double spacing = alpha > 0.0 ? alpha * (1.0 - 1e-3) : 1e-9;
  CbcLogHandler handler(log);
  handler.setLogLevel(std::clamp(opt.log_level, 0, 4));

  // The incumbent schedule and what is proven about it.
  bool have = false;
  bool proven = false;
  double bound = -kInf;
  std::string how;
  auto take = [&](Schedule s) {
    sdk::Plan candidate;
    assemble_plan(in, opt, std::move(s), candidate);
    if (!have || candidate.objective < plan.objective - 1e-9) {
      plan.flights = std::move(candidate.flights);
      plan.charges = std::move(candidate.charges);
      plan.initial_idle = std::move(candidate.initial_idle);
      plan.fleet_size = candidate.fleet_size;
      plan.objective = candidate.objective;
      have = true;
    }
  };
  auto fail = [&](sdk::PlanStatus status, std::string message) {
    plan.status = status;
    plan.message = std::move(message);
    plan.best_bound = bound;
    log.warn("planner: " + plan.message);
    return finish();
  };
  auto time_message = [&](const std::string& when) {
    return "time limit (" + fmt("%g s", opt.time_limit_s) + ") reached " + when + "; bound " +
           fmt("%.6f", bound);
  };

  if (strong && opt.count_boundary_aircraft) {
    const double ef = energy_free_lp(in);
    rep.energy_free_bound = ef < 0.0 ? 0 : static_cast<int>(std::ceil(ef - 1e-6));
  }
  ArcModel arc;
  load_arc_model(in, opt, handler, arc, rep, log);
  OsiClpSolverInterface& solver = arc.solver;
  const ColumnModel& m = arc.bm.m;
  if (!opt.model_file.empty()) {
    if (!write_model(solver, m.integers, opt.model_file)) {
      plan.status = sdk::PlanStatus::error;
      plan.message = "could not write the model to '" + opt.model_file +
                     "' (does its folder exist and is it writable?)";
      log.error("planner: " + plan.message);
      return finish();
    }
    log.info("planner: model written to '" + opt.model_file + "' (MPS, " +
             to_string(opt.formulation) + " formulation)");
  }
  const int F = arc.bm.fleet_col;

  // The plain form solves fleet + α · flights scaled by 1/α: integer costs (1/α per aircraft,
  // 1 per flight) that CLP's tolerances and CBC's bounds resolve reliably, where α-sized costs
  // (100 x CLP's dual tolerance) can leave a solution one flight above the optimum.
  const double objective_scale = !strong && alpha > 0.0 ? alpha : 1.0;
  if (objective_scale != 1.0)
    for (int c = 0; c < m.columns(); ++c)
      solver.setObjCoeff(c, m.obj[static_cast<std::size_t>(c)] / objective_scale);

  // Root LP relaxation.
  const Clock::time_point lp0 = Clock::now();
  initial_lp(solver, remaining());
  if (solver.isProvenPrimalInfeasible()) {
    std::string why = "the LP relaxation is infeasible";
    // Which limits are the cause: lift the parking limits, then the charger limits as well.
    if (!arc.bm.pad_rows.empty()) {
      for (int r : arc.bm.pad_rows) solver.setRowUpper(r, kInf);
      resolve_lp(solver, remaining());
      if (solver.isProvenOptimal())
        why +=
            "; without the parking limits it is feasible: the vertiports have too few parking "
            "pads for the aircraft this demand needs on the ground";
    }
    if (!arc.bm.cap_rows.empty() && !solver.isProvenOptimal()) {
      for (int r : arc.bm.cap_rows) solver.setRowUpper(r, kInf);
      resolve_lp(solver, remaining());
      if (solver.isProvenOptimal())
        why += std::string("; without the charger limits") +
               (arc.bm.pad_rows.empty() ? "" : " (and the parking limits)") +
               " it is feasible: the chargers cannot supply the energy the demand needs";
    }
    rep.lp_s += seconds_since(lp0);
    bound = kInf;
    return fail(sdk::PlanStatus::infeasible, "infeasible: " + why);
  }
  if (!solver.isProvenOptimal()) {
    rep.lp_s += seconds_since(lp0);
    return fail(sdk::PlanStatus::time_limit_no_solution, time_message("while solving the root LP"));
  }
  rep.lp_bound = solver.getObjValue() * objective_scale;
  bound = rep.lp_bound;
  int fleet_lo = 0;
  if (log.enabled(sdk::LogLevel::debug))
    log.debug("planner: root LP " + fmt("%.6f", rep.lp_bound) + " in " +
              fmt("%.3f s", seconds_since(lp0)) + ", " +
              std::to_string(solver.getIterationCount()) + " iterations");

  if (strong) {
    std::unique_ptr<CoinWarmStart> basis1(solver.getWarmStart());
    // Fleet-only LP: ceil(min F) bounds every integer solution's fleet. The tolerances below
    // absorb CLP's (primal-feasible, dual-within-1e-7) optimality: they can only weaken a bound.
    for (int c = 0; c < m.columns(); ++c) solver.setObjCoeff(c, c == F ? 1.0 : 0.0);
    resolve_lp(solver, remaining());
    std::vector<double> rc2;
    if (solver.isProvenOptimal()) {
      rep.fleet_lp_bound = solver.getObjValue();
      fleet_lo = static_cast<int>(std::ceil(rep.fleet_lp_bound - 1e-3));
      rc2.assign(solver.getReducedCost(), solver.getReducedCost() + m.columns());
    }
    fleet_lo = std::max(fleet_lo, rep.energy_free_bound);
    rep.fleet_lower_bound = fleet_lo;
    if (log.enabled(sdk::LogLevel::debug))
      log.debug("planner: fleet LP " + fmt("%.6f", rep.fleet_lp_bound) + " after " +
                fmt("%.3f s", seconds_since(lp0)) + ", " +
                std::to_string(solver.getIterationCount()) + " iterations");
    // From here on the fleet is fixed and the objective is the number of flights, with unit
    // costs: minimising it is minimising fleet + α · flights, and unlike α-sized costs (100 x
    // CLP's dual tolerance) unit costs give LP optima and CBC cutoffs that can be trusted.
    for (int c = 0; c < m.columns(); ++c)
      solver.setObjCoeff(c,
                         m.info[static_cast<std::size_t>(c)].kind == ColKind::flight ? 1.0 : 0.0);
    solver.setWarmStart(basis1.get());
    // Flights LP at the fleet bound: with fleet = fleet_lo, at least ceil(N_LP) flights.
    solver.setColBounds(F, fleet_lo, fleet_lo);
    resolve_lp(solver, remaining());
    long long flights_lo = 0;
    if (solver.isProvenOptimal()) {
      const double n = solver.getObjValue();
      flights_lo = flights_at_least(in, n);
      rep.flights_lp = n;
    }
    flights_lo =
        std::max(flights_lo, flights_at_least(in, static_cast<double>(arc.bm.demanded_flights)));
    rep.flights_lower_bound = flights_lo;
    bound = std::max(bound, fleet_lo + alpha * static_cast<double>(flights_lo));
    rep.lp_s += seconds_since(lp0);
    if (log.enabled(sdk::LogLevel::info))
      log.info("planner: root LP " + fmt("%.6f", rep.lp_bound) + ", fleet LP " +
               fmt("%.4f", rep.fleet_lp_bound) + " (energy-free " +
               std::to_string(rep.energy_free_bound) + "): fleet >= " + std::to_string(fleet_lo) +
               ", flights >= " + std::to_string(flights_lo) + " at that fleet; LPs " +
               fmt("%.3f s", rep.lp_s));

    // The lifted coarse schedule is the first incumbent, once it passes the K-level checks.
    if (lifted) {
      sdk::Plan candidate;
      assemble_plan(in, opt, *lifted, candidate);
      if (verify_plan(in, candidate, 1).empty()) {
        rep.coarse_fleet = candidate.fleet_size;
        take(std::move(*lifted));
        log.info("planner: lifted coarse schedule: fleet " + std::to_string(plan.fleet_size) +
                 ", " + std::to_string(flight_count(plan)) + " flights");
      } else {
        log.warn("planner: the lifted coarse schedule failed verification; not used");
      }
    }

    // Branch and cut at a fixed fleet: fleet_lo first, then fleet_lo + 1, ... while CBC proves
    // each infeasible; the first fleet with a schedule is the optimal fleet. At a fixed fleet the
    // objective is the number of flights, an integer: CBC's increment is 1 (any better solution
    // has at least one flight fewer). Reduced-cost fixing (exact) shrinks each run:
    // with the fleet LP optimum F0 and its reduced costs d, every LP solution x has
    // fleet >= F0 + Σ d_j x_j, so at fleet F an integer column with d_j > F - F0 is 0.
    // Fixes the fleet at f, fixes the columns reduced-cost fixing excludes at f and re-optimises
    // the LP with primal simplex (CBC's own initial solve would use the dual simplex, which is
    // far slower on this model). CBC starts from this basis.
    auto fix_fleet = [&](int f) {
      for (int c : m.integers) solver.setColUpper(c, kInf);
      solver.setColBounds(F, f, f);
      std::int64_t fixed = 0;
      const double slack = f - rep.fleet_lp_bound + 1e-3;
      for (int c : m.integers)
        if (c != F && !rc2.empty() && rc2[static_cast<std::size_t>(c)] > slack) {
          solver.setColUpper(c, 0.0);
          ++fixed;
        }
      rep.columns_fixed = fixed;
      const Clock::time_point r0 = Clock::now();
      resolve_lp(solver, remaining());
      rep.lp_s += seconds_since(r0);
      return fixed;
    };
    // The least number of flights of a schedule at the fixed fleet f (the LP just solved).
    auto flights_bound = [&](int f) {
      long long n = flights_at_least(in, static_cast<double>(arc.bm.demanded_flights));
      if (solver.isProvenOptimal()) n = std::max(n, flights_at_least(in, solver.getObjValue()));
      return f == fleet_lo ? std::max(n, flights_lo) : n;
    };
    // The fractional dive from the optimal LP at the fixed fleet f; its schedule, if any, is
    // taken as the incumbent. Returns whether it found one.
    std::map<int, bool> dived;  // fleets the dive has run at
    auto dive = [&](int f, long long flights_here) {
      dived[f] = true;
      // The dive looks for a schedule with at most flights_here flights. With N_F and d the
      // flights LP optimum and its reduced costs, every such schedule has Σ d_j x_j <=
      // flights_here - N_F, so an integer column with d_j above that is 0 in it: the dive runs
      // with those columns fixed (its LPs get smaller); CBC gets them back.
      std::vector<int> dive_fixed;
      const double* d = solver.getReducedCost();
      const double* ub = solver.getColUpper();
      const double room =
          std::max(0.0, static_cast<double>(flights_here) - solver.getObjValue()) + 1e-6;
      for (int c : m.integers)
        if (c != F && ub[c] > 0.0 && d[c] > room) dive_fixed.push_back(c);
      for (int c : dive_fixed) solver.setColUpper(c, 0.0);
      if (log.enabled(sdk::LogLevel::info))
        log.info("planner: dive at fleet " + std::to_string(f) + ": flights LP " +
                 fmt("%.4f", solver.getObjValue()) + ", reduced costs above " + fmt("%.4f", room) +
                 " fix " + std::to_string(dive_fixed.size()) + " more integer columns");
      const Clock::time_point d0 = Clock::now();
      const double budget = std::min(remaining(), 0.3 * remaining() + 1.0);
      int rounds = 0;
      const NeighbourhoodSearch search = [&](double seconds) {
        CbcOutcome r = run_cbc(solver, handler, opt, seconds, 1.0 - 1e-3);
        return r.has_solution ? std::move(r.solution) : std::vector<double>{};
      };
      std::vector<double> x = fractional_dive(
          solver, m.integers,
          d0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget)),
          rounds, search, log);
      rep.dive_s += seconds_since(d0);
      rep.dive_rounds += rounds;
      for (int c : dive_fixed) solver.setColUpper(c, kInf);
      if (!x.empty()) take(arc_schedule(m, x));
      if (log.enabled(sdk::LogLevel::info))
        log.info("planner: fractional dive at fleet " + std::to_string(f) + ", " +
                 std::to_string(rounds) + " rounds in " + fmt("%.3f s", seconds_since(d0)) + ": " +
                 (x.empty() ? std::string("no schedule")
                            : std::to_string(flight_count(plan)) + " flights (bound " +
                                  std::to_string(flights_here) + ")"));
      return !x.empty();
    };

    for (int fleet = fleet_lo; !proven && remaining() > 0.0; ++fleet) {
      const std::int64_t fixed = fix_fleet(fleet);
      if (log.enabled(sdk::LogLevel::info))
        log.info("planner: fleet " + std::to_string(fleet) + ": reduced-cost fixing removed " +
                 std::to_string(fixed) + " of " + std::to_string(m.integers.size()) +
                 " integer columns");
      if (solver.isProvenPrimalInfeasible()) {
        rep.fleet_lower_bound = fleet + 1;
        bound = std::max(bound, fleet + 1 + alpha * static_cast<double>(arc.bm.demanded_flights));
        continue;
      }
      // The flights LP at this fleet bounds the flights of every schedule with this fleet.
      const long long flights_here = flights_bound(fleet);
      // An incumbent at this fleet (found while looking at a smaller one) may meet it already.
      if (have && plan.fleet_size == fleet && flight_count(plan) <= flights_here) {
        proven = true;
        how = fleet == fleet_lo ? "meets the LP bounds on fleet and flights"
                                : "lower fleets proven infeasible, flights at the LP bound";
        break;
      }
      // Primal heuristic: a schedule meeting the flights bound is optimal without branching.
      if (solver.isProvenOptimal() && remaining() > 0.0 && !dived[fleet]) {
        if (dive(fleet, flights_here) && plan.fleet_size <= fleet &&
            flight_count(plan) <= flights_here) {
          proven = true;
          how = fleet == fleet_lo ? "meets the LP bounds on fleet and flights"
                                  : "lower fleets proven infeasible, flights at the LP bound";
          break;
        }
        resolve_lp(solver, remaining());
      }
      // No schedule at all yet: dive at the next fleets for one to fall back on (with its gap)
      // should branch and cut not settle this fleet in time, then come back to this fleet.
      // They may use half of the remaining time; branch and cut keeps the other half.
      if (!have) {
        const double keep = 0.5 * remaining();
        for (int more = fleet + 1; more <= fleet + 3 && !have && remaining() > keep; ++more) {
          fix_fleet(more);
          if (solver.isProvenOptimal()) dive(more, flights_bound(more));
        }
        fix_fleet(fleet);
      }
      const bool improve = have && plan.fleet_size == fleet;
      const double cutoff = improve ? static_cast<double>(flight_count(plan)) - 0.5 : kInf;
      Stage s = run_arc_cbc(arc, opt, handler, remaining(), 1.0 - 1e-3, cutoff, rep);
      if (improve && s.kind == Stage::infeasible) {
        proven = true;  // nothing with fewer flights exists at this fleet
        how = "branch and cut proved that no schedule with fewer flights exists";
        break;
      }
      if (improve && s.kind != Stage::solution) {
        if (s.bound > -1e30)
          bound = std::max(
              bound, std::min(plan.objective,
                              fleet + alpha * static_cast<double>(std::max(
                                                  flights_at_least(in, s.bound), flights_here))));
        break;  // time limit with the dive's incumbent
      }
      if (s.kind == Stage::solution) {
        take(std::move(s.schedule));
        const auto nb = static_cast<double>(flights_at_least(in, s.bound));
        bound = std::max(
            bound, std::min(fleet + alpha * std::max<double>(nb, static_cast<double>(flights_here)),
                            plan.objective));
        if (s.finished && nb >= static_cast<double>(flight_count(plan))) {
          proven = true;
          how = fleet == fleet_lo ? "fleet at its LP bound, flights by branch and cut"
                                  : "lower fleets proven infeasible, flights by branch and cut";
        }
        break;
      }
      if (s.kind != Stage::infeasible) {
        if (s.bound > -1e30)
          bound =
              std::max(bound, fleet + alpha * static_cast<double>(std::max(
                                                  flights_at_least(in, s.bound), flights_here)));
        break;  // time limit (or CBC gave up)
      }
      rep.fleet_lower_bound = fleet + 1;  // proven: no schedule with this fleet
      bound = std::max(bound, fleet + 1 + alpha * static_cast<double>(arc.bm.demanded_flights));
    }
  } else {
    rep.lp_s += seconds_since(lp0);
    if (remaining() > 0.0) {
      // Scaled objective values of integer solutions are integers when 1/α is one.
      const double per_aircraft = 1.0 / objective_scale;
      const bool integral =
          objective_scale != 1.0 && std::abs(per_aircraft - std::round(per_aircraft)) < 1e-6;
      Stage s = run_arc_cbc(arc, opt, handler, remaining(), integral ? 1.0 - 1e-3 : 0.0, kInf, rep);
      if (s.bound > -1e30) s.bound *= objective_scale;
      if (s.kind == Stage::solution) {
        take(std::move(s.schedule));
        bound = std::max(bound, std::min(s.bound, plan.objective));
        if (s.finished && s.bound >= plan.objective - spacing) {
          proven = true;
          how = "branch and cut";
        }
      } else if (s.kind == Stage::infeasible) {
        bound = kInf;
        return fail(sdk::PlanStatus::infeasible,
                    "infeasible: CBC proved that no integer schedule exists (the LP relaxation is "
                    "feasible; check "
                    "charger limits and the charge times against the demand)");
      } else {
        bound = std::max(bound, s.bound);
      }
    }
  }
  if (!have)
    return fail(sdk::PlanStatus::time_limit_no_solution,
                time_message("without an integer solution"));

  const long long flights = flight_count(plan);
  if (proven) bound = plan.objective;
  plan.best_bound = std::min(plan.objective, bound);
  const double gap_abs = plan.objective - plan.best_bound;
  plan.relative_gap = plan.objective > 0.0 ? std::max(0.0, gap_abs / plan.objective) : 0.0;
  if (gap_abs < spacing) {
    plan.status = sdk::PlanStatus::optimal;
    plan.best_bound = plan.objective;
    plan.relative_gap = 0.0;
    plan.message = "optimal (" + (how.empty() ? std::string("bounds met") : how) + "): fleet " +
                   std::to_string(plan.fleet_size) + ", " + std::to_string(flights) + " flights";
  } else {
    plan.status = sdk::PlanStatus::feasible;
    plan.message =
        std::string(remaining() <= 0.0 ? "time limit reached" : "stopped at the relative gap") +
        ": fleet " + std::to_string(plan.fleet_size) + ", objective " +
        fmt("%.6f", plan.objective) + ", bound " + fmt("%.6f", plan.best_bound) + ", gap " +
        fmt("%.3g %%", 100.0 * plan.relative_gap);
  }
  if (alpha * static_cast<double>(flights) >= 0.5)
    log.warn(
        "planner: flight_weight x flights = " + fmt("%.3f", alpha * static_cast<double>(flights)) +
        " is not small against 1: the objective may trade aircraft for flights");
  plan.message += "; rows " + std::to_string(plan.rows) + ", columns " +
                  std::to_string(plan.columns) + ", LP bound " + fmt("%.6f", rep.lp_bound);
  rep.verification = verify_plan(in, plan);
  if (!rep.verification.empty() && opt.count_boundary_aircraft && opt.forbid_below_reserve) {
    plan.status = sdk::PlanStatus::error;
    plan.message = "the solver's plan failed verification: " + rep.verification.front();
    log.error("planner: " + plan.message);
  }
  finish();
  if (log.enabled(sdk::LogLevel::info))
    log.info("planner: " + std::string(sdk::to_string(plan.status)) + ", " + plan.message +
             "; total " + fmt("%.3f s", plan.solve_s) + " (build " + fmt("%.3f", rep.build_s) +
             ", LP " + fmt("%.3f", rep.lp_s) + ", branch and cut " + fmt("%.3f", rep.mip_s) + ")");
  return rep;
}

sdk::Plan solve_fleet_milp(const sdk::PlanningInputs& inputs, const MilpOptions& options,
                           const sdk::Log& log) {
  return solve_fleet_milp_report(inputs, options, log).plan;
}

}  // namespace vertisim::plugins::planner
