#include "fractional_dive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include "ClpSimplex.hpp"
#include "cbc_driver.hpp"
#include "text.hpp"

namespace vertisim::plugins::planner {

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

}  // namespace vertisim::plugins::planner
