#include "fleet_bounds.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <type_traits>
#include <vector>

#include "ClpSimplex.hpp"
#include "CoinPackedMatrix.hpp"
#include "cbc_driver.hpp"
#include "fleet_model.hpp"
#include "plan_check.hpp"
#include "solver_deadline.hpp"

namespace vertisim::plugins::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
static_assert(std::is_same_v<ColumnStart, CoinBigIndex>);

}  // namespace

double energy_free_lp(const sdk::PlanningInputs& in, const Deadline& deadline, MilpReport* rep) {
  if (deadline.passed()) return -1.0;  // not built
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
        m.add_col(static_cast<double>((static_cast<long long>(t) + tau) / S),
                  std::max(0, in.flight_demand[ix]), kInf, false, {ColKind::flight, i, j, 0, t},
                  e.data(), 2);
      }
    }
  CoinPackedMatrix matrix(true, m.rows(), m.columns(), static_cast<CoinBigIndex>(m.index.size()),
                          m.value.data(), m.index.data(), m.start.data(), nullptr);
  ClpSimplex lp;
  lp.setLogLevel(0);
  lp.loadProblem(matrix, m.collb.data(), m.colub.data(), m.obj.data(), m.rowlb.data(),
                 m.rowub.data());
  const double seconds = deadline.remaining();
  if (seconds <= 0.0) return -1.0;  // not started
  auto stops = std::make_shared<DeadlineStops>();
  const ClpDeadlineEvents events(deadline, stops);
  lp.passInEventHandler(&events);
  if (std::isfinite(seconds)) {
    lp.setMaximumWallSeconds(seconds);
    lp.setMaximumSeconds(seconds);
  }
  lp.primal();
  if (rep) {
    ++rep->lp_solves;
    if (lp.status() == 5 || (lp.status() == 3 && lp.secondaryStatus() == 9)) ++rep->lp_stopped;
    rep->lp_deadline_stops += stops->lp.load();
  }
  if (!lp.isProvenOptimal()) return -1.0;
  return lp.objectiveValue();
}

int energy_free_fleet_bound(const sdk::PlanningInputs& in) {
  if (!check_inputs(in).empty()) return 0;
  std::lock_guard<std::mutex> lock(cbc_mutex());
  const double v = energy_free_lp(in, Deadline::never());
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

long long flights_at_least(const sdk::PlanningInputs& in, double lp) {
  if (!(lp > 0.0) || !std::isfinite(lp)) return 0;
  const auto n = static_cast<long long>(std::ceil(lp - 1e-4 * std::max(1.0, std::fabs(lp))));
  return in.vertiports == 2 && n % 2 != 0 ? n + 1 : n;
}

}  // namespace vertisim::plugins::planner
