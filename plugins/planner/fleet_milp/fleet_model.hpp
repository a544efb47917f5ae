#pragma once
// The time-expanded arc model of docs/optimizer.md §1 and §3 as column-major arrays, ready to be
// loaded into CLP in one call (cbc_driver.hpp does that). No solver is involved here: this file
// includes no COIN header.
//
// Indices: vertiports i, j in [0, V); steps t in [0, S), taken modulo S (the periodic day); SoC
// levels k in [0, K], level 0 = the reserve, L = K + 1 levels in all.

#include <cstdint>
#include <vector>

#include "deadline.hpp"
#include "fleet_milp.hpp"
#include "vertisim/sdk/fleet_planner.hpp"

namespace vertisim::plugins::planner {

// t modulo S, in [0, S) also for negative t.
int wrap(long long t, int steps);

// Session lengths d_xy in steps for every pair of levels x, y in [0, K]; -1 when x >= y or when
// y is unreachable from x (a γ on the way is not finite).
struct ChargeTable {
  int levels = 0;          // K + 1
  std::vector<int> steps;  // x * levels + y
  int at(int x, int y) const {
    return steps[static_cast<std::size_t>(x) * static_cast<std::size_t>(levels) +
                 static_cast<std::size_t>(y)];
  }
};

// d_xy = sdk::PlanningInputs::charge_steps(x, y) for every pair (the one definition the host
// shares).
ChargeTable make_charge_table(const sdk::PlanningInputs& in);

// keep[x * (K + 1) + y] = 1 when the session x -> y is generated: it exists (d_xy >= 0) and is
// not dominated. x -> y is dominated when some z in (x, y) splits it into x -> z -> y with the
// same total length: the chain occupies the charger in exactly the same steps, crosses the same
// cuts and ends in the same state, so removing x -> y loses no solution (by induction on y - x
// every removed session decomposes into kept ones).
std::vector<char> undominated_charges(const ChargeTable& table);

// Vertiport i may host charge sessions (no charger list, or chargers[i] != 0).
bool charging_allowed(const sdk::PlanningInputs& in, int i);
// Vertiport i has a parking limit (parking_pads[i] >= 0).
bool parking_limited(const sdk::PlanningInputs& in, int i);
// Vertiport i has a charger limit (chargers[i] >= 0).
bool charger_limited(const sdk::PlanningInputs& in, int i);

// ---------------------------------------------------------------------------------------------
// Column-major model in CLP's arrays.

// CLP's CoinBigIndex (an int in this COIN-OR build; cbc_driver.cpp checks that it matches).
using ColumnStart = int;

enum class ColKind : std::uint8_t { idle, flight, charge, fleet };

// What a column stands for.
struct ColInfo {
  ColKind kind;
  int a;  // vertiport i
  int b;  // idle: level k; flight: destination j; charge: from level x
  int c;  // flight: level k; charge: to level y
  int t;  // step: idle, carried from t - 1 into t; flight or charge: starts in t
};

// One coefficient of a column.
struct Entry {
  int row;
  double value;
};

struct ColumnModel {
  std::vector<ColumnStart> start{0};  // column c has entries [start[c], start[c + 1])
  std::vector<int> index;             // row of each entry
  std::vector<double> value;
  std::vector<double> collb, colub, obj;
  std::vector<int> integers;  // integer columns, ascending
  std::vector<ColInfo> info;  // per column
  std::vector<double> rowlb, rowub;

  // Adds a row lb <= a·x <= ub; returns its index.
  int add_row(double lb, double ub) {
    rowlb.push_back(lb);
    rowub.push_back(ub);
    return static_cast<int>(rowlb.size()) - 1;
  }

  // Adds a column with the n entries e (reordered in place). Entries are merged by row (a
  // wrap-around may hit a row twice) and zeros dropped. Returns its index.
  int add_col(double cost, double lb, double ub, bool integer, ColInfo ci, Entry* e, int n);

  int columns() const { return static_cast<int>(info.size()); }
  int rows() const { return static_cast<int>(rowlb.size()); }
};

// The MILP of docs/optimizer.md in `opt.formulation`. Rows: flow balance (i * L + k) * S + t
// first (V · L · S of them, = 0), then demand (>= f_ij^t), charger capacity, parking, and (the
// strengthened form) the fleet row. Objective: fleet + α · flights, the fleet either in the
// objective coefficients (plain) or as the fleet column (strengthened).
struct BuiltModel {
  ColumnModel m;
  int fleet_col = -1;         // the integer fleet column (strengthened form); -1 in the plain one
  std::vector<int> cap_rows;  // every charger-capacity row
  std::vector<int> pad_rows;  // every parking row
  std::int64_t charge_columns_removed = 0;  // dominated sessions not generated (S per pair)
  long long demanded_flights = 0;           // Σ f_ij^t
  bool out_of_time = false;  // the deadline passed while building: the model is incomplete
};

// Builds the model. The inputs must have passed check_inputs() (and should pass
// model_size_problem()). The deadline is read every few thousand columns and rows; once it has
// passed, building stops with out_of_time set.
BuiltModel build_model(const sdk::PlanningInputs& in, const MilpOptions& opt,
                       const Deadline& deadline = Deadline::never());

}  // namespace vertisim::plugins::planner
