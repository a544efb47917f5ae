#include "fleet_model.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "text.hpp"

namespace vertisim::plugins::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Thrown by ModelBuilder when the deadline has passed; caught in build_model().
struct BuildOutOfTime {};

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

namespace {

// build_model() in steps: the rows first, then the columns by kind. Rows and columns are added
// in the same order as the steps below, which fixes their indices.
class ModelBuilder {
 public:
  ModelBuilder(const sdk::PlanningInputs& in, const MilpOptions& opt, BuiltModel& out,
               const Deadline& deadline)
      : in_(in),
        opt_(opt),
        deadline_(deadline),
        out_(out),
        m_(out.m),
        S_(in.steps),
        V_(in.vertiports),
        K_(in.soc_levels),
        L_(in.soc_levels + 1),
        strong_(opt.formulation == Formulation::strengthened),
        table_(make_charge_table(in)),
        keep_(undominated_charges(table_)) {}

  void balance_rows() {
    for (int r = 0; r < V_ * L_ * S_; ++r) {
      m_.add_row(0.0, 0.0);
      tick();
    }
  }

  void demand_rows() {
    demand_row_.assign(in_.flight_demand.size(), -1);
    for (int i = 0; i < V_; ++i)
      for (int j = 0; j < V_; ++j)
        for (int t = 0; t < S_; ++t) {
          const std::size_t ix = in_.index(i, j, t);
          if (i != j && in_.flight_demand[ix] > 0) {
            demand_row_[ix] = m_.add_row(in_.flight_demand[ix], kInf);
            out_.demanded_flights += in_.flight_demand[ix];
          }
        }
  }

  void charger_rows() {
    cap_base_.assign(static_cast<std::size_t>(V_), -1);
    for (int i = 0; i < V_; ++i) {
      if (!charger_limited(in_, i)) continue;
      if (strong_ && !charging_allowed(in_, i)) continue;  // no session columns at i at all
      cap_base_[static_cast<std::size_t>(i)] = m_.rows();
      for (int t = 0; t < S_; ++t)
        out_.cap_rows.push_back(
            m_.add_row(-kInf, static_cast<double>(in_.chargers[static_cast<std::size_t>(i)])));
    }
  }

  // Parking at i in step t: idle through t, charging in t, boarding for a departure in t and
  // landing for an arrival at step t + 1 (conservative: a pad may serve both in one step).
  void parking_rows() {
    pad_base_.assign(static_cast<std::size_t>(V_), -1);
    for (int i = 0; i < V_; ++i) {
      if (!parking_limited(in_, i)) continue;
      pad_base_[static_cast<std::size_t>(i)] = m_.rows();
      for (int t = 0; t < S_; ++t)
        out_.pad_rows.push_back(
            m_.add_row(-kInf, static_cast<double>(in_.parking_pads[static_cast<std::size_t>(i)])));
    }
  }

  void fleet_row_and_column() {
    if (!strong_) return;
    fleet_row_ = m_.add_row(0.0, 0.0);
    Entry f{fleet_row_, 1.0};
    out_.fleet_col = m_.add_col(1.0, 0.0, kInf, true, {ColKind::fleet, 0, 0, 0, 0}, &f, 1);
  }

  void flight_columns() {
    for (int i = 0; i < V_; ++i)
      for (int j = 0; j < V_; ++j) {
        if (i == j) continue;
        for (int t = 0; t < S_; ++t) {
          const std::size_t ix = in_.index(i, j, t);
          const int tau = in_.flight_steps[ix];
          const int kappa = in_.flight_levels[ix];
          const int kmin = opt_.forbid_below_reserve ? std::max(1, kappa) : 1;
          const int arrive = wrap(static_cast<long long>(t) + tau, S_);
          for (int k = kmin; k <= K_; ++k) {
            e_.clear();
            e_.push_back({B(i, k, t), -1.0});
            e_.push_back({B(j, std::max(0, k - kappa), arrive), 1.0});
            if (demand_row_[ix] >= 0) e_.push_back({demand_row_[ix], 1.0});
            if (const int r = pad_row(i, t); r >= 0) e_.push_back({r, 1.0});
            if (const int r = pad_row(j, static_cast<long long>(arrive) - 1); r >= 0)
              e_.push_back({r, 1.0});
            const double fc = opt_.count_boundary_aircraft ? crossing(t, tau) : 0.0;
            add(fc, opt_.flight_weight, true, {ColKind::flight, i, j, k, t});
          }
        }
      }
  }

  void charge_columns() {
    for (int i = 0; i < V_; ++i) {
      if (strong_ && !charging_allowed(in_, i)) continue;
      for (int x = 0; x < L_; ++x)
        for (int y = x + 1; y < L_; ++y) {
          const int d = table_.at(x, y);
          if (d < 0) continue;
          const bool kept = keep_[static_cast<std::size_t>(x) * static_cast<std::size_t>(L_) +
                                  static_cast<std::size_t>(y)];
          if (strong_ && !kept) {
            out_.charge_columns_removed += S_;
            continue;
          }
          for (int t = 0; t < S_; ++t) add_session(i, x, y, t, d);
          tick(d);
        }
    }
  }

  // Idle: n(i, k, t) carried from step t-1 into step t. Integer in the plain form; continuous
  // in the strengthened one (exact: with integer flights and sessions every n(i,k,·) is an
  // integer offset of n(i,k,0), and rounding n(i,k,0) down to its integer lower bound keeps
  // every n >= 0 and does not increase the fleet).
  void idle_columns() {
    for (int i = 0; i < V_; ++i)
      for (int k = 0; k < L_; ++k)
        for (int t = 0; t < S_; ++t) {
          e_.clear();
          e_.push_back({B(i, k, t), 1.0});
          e_.push_back({B(i, k, wrap(static_cast<long long>(t) - 1, S_)), -1.0});
          if (const int r = pad_row(i, static_cast<long long>(t) - 1); r >= 0)
            e_.push_back({r, 1.0});
          const double fc =
              opt_.count_boundary_aircraft ? (t == 0 ? 1.0 : 0.0) : (t == wrap(1, S_) ? 1.0 : 0.0);
          add(fc, 0.0, !strong_, {ColKind::idle, i, k, 0, t});
        }
  }

 private:
  // Counts work done and reads the clock every 4096 units of it.
  void tick(long long units = 1) {
    work_ += units;
    if (work_ < next_check_) return;
    next_check_ = work_ + 4096;
    if (deadline_.passed()) throw BuildOutOfTime{};
  }

  // The balance row of node (i, k, t).
  int B(int i, int k, int t) const { return (i * L_ + k) * S_ + t; }

  int pad_row(int i, long long t) const {
    const int base = pad_base_[static_cast<std::size_t>(i)];
    return base < 0 ? -1 : base + wrap(t, S_);
  }

  // Fleet coefficient of an arc (the number of times it spans the cut counted as the fleet).
  double crossing(int t, int length) const {
    return static_cast<double>((static_cast<long long>(t) + length) / S_);
  }

  // Adds a column with the entries e_ and places its fleet coefficient: in the objective
  // (plain) or in the fleet row.
  void add(double fleet_coef, double cost, bool integer, ColInfo ci) {
    if (fleet_coef != 0.0) {
      if (strong_)
        e_.push_back({fleet_row_, -fleet_coef});
      else
        cost += fleet_coef;
    }
    m_.add_col(cost, 0.0, kInf, integer, ci, e_.data(), static_cast<int>(e_.size()));
    tick(static_cast<long long>(e_.size()));
  }

  // The session x -> y of d steps at vertiport i starting in step t.
  void add_session(int i, int x, int y, int t, int d) {
    e_.clear();
    e_.push_back({B(i, x, t), -1.0});
    e_.push_back({B(i, y, wrap(static_cast<long long>(t) + d, S_)), 1.0});
    if (cap_base_[static_cast<std::size_t>(i)] >= 0)
      for (int s = 0; s < d; ++s)
        e_.push_back(
            {cap_base_[static_cast<std::size_t>(i)] + wrap(static_cast<long long>(t) + s, S_),
             1.0});
    if (pad_base_[static_cast<std::size_t>(i)] >= 0)
      for (int s = 0; s < d; ++s) e_.push_back({pad_row(i, static_cast<long long>(t) + s), 1.0});
    const double fc = opt_.count_boundary_aircraft ? crossing(t, d) : (t == 0 ? 1.0 : 0.0);
    add(fc, 0.0, true, {ColKind::charge, i, x, y, t});
  }

  const sdk::PlanningInputs& in_;
  const MilpOptions& opt_;
  const Deadline& deadline_;
  long long work_ = 0;        // rows added plus column entries written
  long long next_check_ = 0;  // work_ at the next reading of the clock
  BuiltModel& out_;
  ColumnModel& m_;
  const int S_, V_, K_, L_;
  const bool strong_;
  const ChargeTable table_;
  const std::vector<char> keep_;
  std::vector<int> demand_row_;  // per (i, j, t): its demand row, -1 without demand
  std::vector<int> cap_base_;    // per vertiport: its first charger row (step 0), -1 if none
  std::vector<int> pad_base_;    // per vertiport: its first parking row (step 0), -1 if none
  int fleet_row_ = -1;
  std::vector<Entry> e_;  // the entries of the column being added
};

}  // namespace

BuiltModel build_model(const sdk::PlanningInputs& in, const MilpOptions& opt,
                       const Deadline& deadline) {
  BuiltModel out;
  if (deadline.passed()) {
    out.out_of_time = true;
    return out;
  }
  try {
    ModelBuilder b(in, opt, out, deadline);
    b.balance_rows();
    b.demand_rows();
    b.charger_rows();
    b.parking_rows();
    b.fleet_row_and_column();
    b.flight_columns();
    b.charge_columns();
    b.idle_columns();
  } catch (const BuildOutOfTime&) {
    out.out_of_time = true;
  }
  return out;
}

// Counts what ModelBuilder adds, step by step in the same order, without adding it.
ModelSize estimate_model_size(const sdk::PlanningInputs& in, const MilpOptions& opt) {
  ModelSize z;
  const std::int64_t S = in.steps, V = in.vertiports, K = in.soc_levels, L = K + 1;
  const bool strong = opt.formulation == Formulation::strengthened;
  std::vector<char> pad(static_cast<std::size_t>(V)), cap(static_cast<std::size_t>(V));
  z.rows = V * L * S;  // flow balance
  for (int i = 0; i < V; ++i) {
    pad[static_cast<std::size_t>(i)] = parking_limited(in, i) ? 1 : 0;
    cap[static_cast<std::size_t>(i)] =
        charger_limited(in, i) && !(strong && !charging_allowed(in, i)) ? 1 : 0;
    z.rows += S * (pad[static_cast<std::size_t>(i)] + cap[static_cast<std::size_t>(i)]);
  }
  if (strong) {
    z.rows += 1;  // the fleet row and column
    z.columns += 1;
    z.nonzeros += 1;
  }
  // The fleet row holds an entry of every arc that crosses the cut before step 0.
  const bool boundary = opt.count_boundary_aircraft;
  for (int i = 0; i < V; ++i)
    for (int j = 0; j < V; ++j) {
      if (i == j) continue;
      const std::int64_t per =
          2 + pad[static_cast<std::size_t>(i)] + pad[static_cast<std::size_t>(j)];
      for (int t = 0; t < S; ++t) {
        const std::size_t ix = in.index(i, j, t);
        const std::int64_t demand = in.flight_demand[ix] > 0 ? 1 : 0;
        z.rows += demand;
        const std::int64_t kappa = in.flight_levels[ix];
        const std::int64_t kmin = opt.forbid_below_reserve ? std::max<std::int64_t>(1, kappa) : 1;
        const std::int64_t n = std::max<std::int64_t>(0, K - kmin + 1);
        const std::int64_t fleet =
            strong && boundary && static_cast<std::int64_t>(t) + in.flight_steps[ix] >= S ? 1 : 0;
        z.columns += n;
        z.nonzeros += n * (per + demand + fleet);
      }
    }
  const ChargeTable table = make_charge_table(in);
  const std::vector<char> keep = strong ? undominated_charges(table) : std::vector<char>{};
  for (int i = 0; i < V; ++i) {
    if (strong && !charging_allowed(in, i)) continue;
    const std::int64_t per_step =
        pad[static_cast<std::size_t>(i)] + cap[static_cast<std::size_t>(i)];
    for (int x = 0; x < L; ++x)
      for (int y = x + 1; y < L; ++y) {
        const std::int64_t d = table.at(x, y);
        const std::size_t xy =
            static_cast<std::size_t>(x) * static_cast<std::size_t>(L) + static_cast<std::size_t>(y);
        if (d < 0 || (strong && !keep[xy])) continue;
        z.columns += S;
        z.nonzeros += S * (2 + d * per_step);
        if (strong) z.nonzeros += boundary ? std::min(d, S) : 1;  // sessions across the cut
      }
  }
  z.columns += V * L * S;  // idle
  for (int i = 0; i < V; ++i)
    z.nonzeros += L * S * (2 + pad[static_cast<std::size_t>(i)]) + (strong ? L : 0);
  return z;
}

std::string model_size_problem(const sdk::PlanningInputs& in, const MilpOptions& opt) {
  const std::string grid = std::to_string(in.vertiports) + " vertiports x " +
                           std::to_string(in.steps) + " steps of " + fmt("%g s", in.step_s) +
                           " x " + std::to_string(in.soc_levels + 1) + " levels";
  const std::string advice =
      "; use a longer planning.step, fewer planning.soc_levels or a shorter horizon "
      "(docs/optimizer.md, \"Model size limits\")";
  if (in.soc_levels > opt.max_soc_levels)
    return "soc_levels " + std::to_string(in.soc_levels) + " exceeds the planner's limit of " +
           std::to_string(opt.max_soc_levels) +
           " SoC levels; use fewer planning.soc_levels (docs/optimizer.md, \"Model size "
           "limits\")";
  const ModelSize z = estimate_model_size(in, opt);
  auto over = [&](const char* what, std::int64_t n, std::int64_t limit) {
    return "the model would have about " + std::to_string(n) + " " + what + " (" + grid +
           "), beyond the planner's limit of " + std::to_string(limit) + " " + what +
           "; refused before building it" + advice;
  };
  if (z.rows > opt.max_rows) return over("rows", z.rows, opt.max_rows);
  if (z.columns > opt.max_columns) return over("columns", z.columns, opt.max_columns);
  if (z.nonzeros > opt.max_nonzeros) return over("nonzeros", z.nonzeros, opt.max_nonzeros);
  return "";
}

}  // namespace vertisim::plugins::planner
