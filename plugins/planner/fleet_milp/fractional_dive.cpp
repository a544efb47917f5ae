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

namespace {

struct Change {
  int col;
  double lb, ub;  // previous bounds
};

// One dive: the state that lives from round to round.
class Dive {
 public:
  Dive(OsiClpSolverInterface& solver, const std::vector<int>& integers, const Deadline& deadline,
       const NeighbourhoodSearch& search, MilpReport& rep, const sdk::Log& log)
      : solver_(solver),
        integers_(integers),
        deadline_(deadline),
        rep_(rep),
        search_(search),
        log_(log),
        clp_(solver.getModelPtr()),
        max_iterations0_(clp_->maximumIterations()) {}

  std::vector<double> run(int& rounds) {
    const int n = solver_.getNumCols();
    std::vector<double> result;
    rounds = 0;
    bool optimal = solver_.isProvenOptimal();
    while (!deadline_.passed() && optimal) {
      ++rounds;
      const double* x = solver_.getColSolution();
      std::vector<std::pair<double, int>> frac = fractional(x);
      if (frac.empty()) {
        result.assign(x, x + n);
        break;
      }
      if (search_ && frac.size() <= kEndGameColumns && 2 * frac.size() <= end_game_at_) {
        end_game_at_ = frac.size();
        std::vector<double> found = end_game(x, frac.size());
        if (!found.empty()) {
          result = std::move(found);
          break;
        }
        x = solver_.getColSolution();
      }
      std::sort(frac.begin(), frac.end());
      if (!round(frac, std::vector<double>(x, x + n))) break;
      optimal = solver_.isProvenOptimal();
    }
    return result;
  }

 private:
  // (distance to the nearest integer, column) of every fractional integer column.
  std::vector<std::pair<double, int>> fractional(const double* x) const {
    std::vector<std::pair<double, int>> frac;
    for (int c : integers_) {
      const double f = x[c] - std::floor(x[c]);
      if (f > 1e-6 && f < 1.0 - 1e-6) frac.push_back({std::min(f, 1.0 - f), c});
    }
    return frac;
  }

  // The neighbourhood of the LP point x (with `fractional` fractional columns): every integer
  // column between its floor and ceiling, handed to the search. The bounds are restored.
  std::vector<double> end_game(const double* x, std::size_t fractional) {
    std::vector<Change> changes;
    for (int c : integers_) {
      const double lo = std::floor(x[c] + 1e-6), hi = std::ceil(x[c] - 1e-6);
      changes.push_back({c, solver_.getColLower()[c], solver_.getColUpper()[c]});
      solver_.setColBounds(c, std::max(lo, changes.back().lb), std::min(hi, changes.back().ub));
    }
    const Clock::time_point s0 = Clock::now();
    std::vector<double> found = search_(deadline_);
    for (const Change& ch : changes) solver_.setColBounds(ch.col, ch.lb, ch.ub);
    if (log_.enabled(sdk::LogLevel::debug))
      log_.debug("planner: dive: neighbourhood of " + std::to_string(fractional) +
                 " fractional columns: " + (found.empty() ? "no schedule" : "a schedule") + " in " +
                 fmt("%.3f s", seconds_since(s0)));
    return found;
  }

  // Rounds a batch of the columns `frac` (sorted, nearest to an integer first) of the LP point
  // xs and re-solves; on failure undoes it and retries at half the size, then a single column
  // the other way round. Returns whether the LP moved to a new optimal point.
  bool round(const std::vector<std::pair<double, int>>& frac, const std::vector<double>& xs) {
    const std::unique_ptr<CoinWarmStart> basis(solver_.getWarmStart());
    bool moved = false;
    for (int flip = 0; flip < 2 && !moved; ++flip) {
      std::size_t size = std::min(batch_, frac.size());
      while (size >= 1 && !deadline_.passed()) {
        std::vector<Change> changes;
        for (std::size_t q = 0; q < size; ++q) {
          const int c = frac[q].second;
          const double v = xs[static_cast<std::size_t>(c)];
          const bool up = (v - std::floor(v) >= 0.5) != (flip == 1);
          changes.push_back({c, solver_.getColLower()[c], solver_.getColUpper()[c]});
          if (up)
            solver_.setColLower(c, std::ceil(v));
          else
            solver_.setColUpper(c, std::floor(v));
        }
        const Clock::time_point r0 = Clock::now();
        clp_->setMaximumIterations(3 * good_iterations_);
        resolve_lp(solver_, deadline_, rep_);
        clp_->setMaximumIterations(max_iterations0_);
        if (log_.enabled(sdk::LogLevel::debug))
          log_.debug("planner: dive: " + std::to_string(frac.size()) + " fractional, rounded " +
                     std::to_string(size) + (flip ? " (flipped)" : "") + ": " +
                     (solver_.isProvenOptimal() ? "LP " + fmt("%.3f", solver_.getObjValue())
                                                : std::string("infeasible or stopped")) +
                     ", " + std::to_string(solver_.getIterationCount()) + " iterations, " +
                     fmt("%.3f s", seconds_since(r0)));
        if (solver_.isProvenOptimal()) {
          moved = true;
          // Double after a first-try success; after a failure stay at the size that worked.
          batch_ =
              size == std::min(batch_, frac.size()) ? std::min<std::size_t>(2 * size, 1024) : size;
          good_iterations_ = std::max(500, solver_.getIterationCount());
          break;
        }
        // Undo: the bounds and the basis of the last optimal LP (whose solution is xs).
        for (const Change& ch : changes) solver_.setColBounds(ch.col, ch.lb, ch.ub);
        solver_.setWarmStart(basis.get());
        if (size == 1) break;
        size /= 2;
      }
      if (flip == 0 && !moved) batch_ = 1;
    }
    return moved;
  }

  OsiClpSolverInterface& solver_;
  const std::vector<int>& integers_;
  const Deadline deadline_;
  MilpReport& rep_;
  const NeighbourhoodSearch& search_;
  const sdk::Log& log_;
  ClpSimplex* clp_;
  const int max_iterations0_;
  std::size_t batch_ = 64;
  // A re-solve that takes far more iterations than the last successful one is usually heading
  // for infeasibility: it is stopped and counted as a failure.
  int good_iterations_ = 2000;
  // The end game runs again only once the fractional columns have halved since its last run.
  std::size_t end_game_at_ = std::numeric_limits<std::size_t>::max();
};

}  // namespace

std::vector<double> fractional_dive(OsiClpSolverInterface& solver, const std::vector<int>& integers,
                                    const Deadline& deadline, int& rounds,
                                    const NeighbourhoodSearch& search, MilpReport& rep,
                                    const sdk::Log& log) {
  const int n = solver.getNumCols();
  const std::vector<double> lb0(solver.getColLower(), solver.getColLower() + n);
  const std::vector<double> ub0(solver.getColUpper(), solver.getColUpper() + n);
  std::vector<double> result = Dive(solver, integers, deadline, search, rep, log).run(rounds);
  for (int c = 0; c < n; ++c)
    solver.setColBounds(c, lb0[static_cast<std::size_t>(c)], ub0[static_cast<std::size_t>(c)]);
  return result;
}

}  // namespace vertisim::plugins::planner
