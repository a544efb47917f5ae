#include "fleet_model.hpp"

#include <algorithm>
#include <limits>

namespace vertisim::plugins::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

// t modulo S in [0, S).
int wrap(long long t, int steps) {
  const long long r = t % steps;
  return static_cast<int>(r < 0 ? r + steps : r);
}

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

int ColumnModel::add_col(double cost, double lb, double ub, bool integer, ColInfo ci, Entry* e,
                         int n) {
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
  start.push_back(static_cast<ColumnStart>(index.size()));
  collb.push_back(lb);
  colub.push_back(ub);
  obj.push_back(cost);
  const int col = static_cast<int>(info.size());
  if (integer) integers.push_back(col);
  info.push_back(ci);
  return col;
}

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

}  // namespace vertisim::plugins::planner
