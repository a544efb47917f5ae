#include "study/day_clustering.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace vertisim::study {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

[[noreturn]] void reject(const std::string& what, const std::string& message) {
  throw std::invalid_argument(what + ": " + message);
}

void check_points(const MatrixXd& x, const std::string& what) {
  if (x.rows() == 0 || x.cols() == 0) {
    std::ostringstream m;
    m << "empty matrix (" << x.rows() << " days x " << x.cols() << " features)";
    reject(what, m.str());
  }
  if (x.allFinite()) return;
  // Column-major scan, but report the first bad value in reading order (row, then column).
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    for (Eigen::Index j = 0; j < x.cols(); ++j) {
      if (!std::isfinite(x(i, j))) {
        std::ostringstream m;
        m << "non-finite value " << x(i, j) << " at row " << i << ", column " << j;
        reject(what, m.str());
      }
    }
  }
}

// ---- random numbers --------------------------------------------------------------------------
// Only the engine's bits are used: std::mt19937_64's sequence is fixed by the standard, the
// standard distributions are not.

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t restart_seed(std::uint64_t seed, int restart) {
  std::uint64_t state = seed;
  std::uint64_t out = 0;
  for (int r = 0; r <= restart; ++r) out = splitmix64(state);
  return out;
}

// Uniform in [0, 1) from the top 53 bits.
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Uniform in [0, m); the clamp guards against u * m rounding up to m.
Eigen::Index uniform_index(std::mt19937_64& rng, Eigen::Index m) {
  const auto i = static_cast<Eigen::Index>(uniform01(rng) * static_cast<double>(m));
  return std::min(i, m - 1);
}

// ---- k-means ----------------------------------------------------------------------------------
// Internally the days are the columns of a d × n matrix, so each day is contiguous, and they are
// centred on their overall mean (k-means is translation invariant; centring keeps the expanded
// distances below accurate for data far from the origin, e.g. durations in seconds).

using Days = MatrixXd;  // d × n

struct Run {
  MatrixXd centres;  // d × k
  std::vector<int> assignment;
  double within_ss = 0;
  int iterations = 0;
};

// The day drawn with probability proportional to `weight` (all >= 0, sum `total` > 0), by
// inverting the cumulative sum at u * total. Days of weight 0 are never drawn.
Eigen::Index weighted_draw(const VectorXd& weight, double total, std::mt19937_64& rng) {
  const double target = uniform01(rng) * total;
  double cumulative = 0;
  Eigen::Index last_positive = 0;
  for (Eigen::Index i = 0; i < weight.size(); ++i) {
    if (weight(i) <= 0) continue;
    last_positive = i;
    cumulative += weight(i);
    if (cumulative > target) return i;
  }
  return last_positive;  // target at the rounding edge of the total
}

// A day drawn uniformly among those not yet chosen (there is at least one: k <= n).
Eigen::Index unchosen_draw(const std::vector<char>& chosen, Eigen::Index unchosen,
                           std::mt19937_64& rng) {
  Eigen::Index skip = uniform_index(rng, unchosen);
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    if (!chosen[i] && skip-- == 0) return static_cast<Eigen::Index>(i);
  }
  throw std::logic_error("kmeans: no day left to seed a cluster");  // unreachable for k <= n
}

// k-means++: the first centre uniform over the days, each next one with probability proportional
// to the squared distance to the nearest centre chosen so far. Days already chosen (or equal to a
// chosen one) have distance 0 and cannot be drawn again, unless all have: then the draw is uniform
// over the days not yet chosen, which only happens with fewer distinct days than clusters.
MatrixXd seed_centres(const Days& days, int k, std::mt19937_64& rng) {
  const Eigen::Index n = days.cols();
  MatrixXd centres(days.rows(), k);
  std::vector<char> chosen(static_cast<std::size_t>(n), 0);
  VectorXd nearest = VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  Eigen::Index pick = uniform_index(rng, n);
  for (int c = 0;; ++c) {
    chosen[static_cast<std::size_t>(pick)] = 1;
    centres.col(c) = days.col(pick);
    if (c + 1 == k) break;
    for (Eigen::Index i = 0; i < n; ++i) {
      nearest(i) = std::min(nearest(i), (days.col(i) - days.col(pick)).squaredNorm());
    }
    const double total = nearest.sum();
    pick = total > 0 ? weighted_draw(nearest, total, rng) : unchosen_draw(chosen, n - (c + 1), rng);
  }
  return centres;
}

// Means of the members, summed in day order (so the same partition always gives the same bits).
MatrixXd means_of(const Days& days, const std::vector<int>& assignment, int k,
                  std::vector<int>& sizes) {
  MatrixXd sums = MatrixXd::Zero(days.rows(), k);
  sizes.assign(static_cast<std::size_t>(k), 0);
  for (Eigen::Index i = 0; i < days.cols(); ++i) {
    const int c = assignment[static_cast<std::size_t>(i)];
    sums.col(c) += days.col(i);
    ++sizes[static_cast<std::size_t>(c)];
  }
  for (int c = 0; c < k; ++c) {
    if (sizes[static_cast<std::size_t>(c)] > 0) sums.col(c) /= sizes[static_cast<std::size_t>(c)];
  }
  return sums;
}

double within_ss_of(const Days& days, const std::vector<int>& assignment, const MatrixXd& centres) {
  double ss = 0;
  for (Eigen::Index i = 0; i < days.cols(); ++i) {
    ss += (days.col(i) - centres.col(assignment[static_cast<std::size_t>(i)])).squaredNorm();
  }
  return ss;
}

// The days as given and centred, prepared once for all restarts (and all k of an elbow).
struct Prepared {
  Days given;
  Days centred;
  VectorXd norms;             // ||x||² of the centred days
  bool use_float;             // no float overflow possible (centres' norms are at most the days')
  Eigen::MatrixXf centred_f;  // for the approximate distances, when use_float

  explicit Prepared(const MatrixXd& points)
      : given(points.transpose()),
        centred(centre(given)),
        norms(centred.colwise().squaredNorm().transpose()),
        use_float(norms.maxCoeff() < 1e36),
        centred_f(use_float ? Eigen::MatrixXf(centred.cast<float>()) : Eigen::MatrixXf()) {}

 private:
  static Days centre(const Days& days) {
    VectorXd mean = VectorXd::Zero(days.rows());
    for (Eigen::Index i = 0; i < days.cols(); ++i) mean += days.col(i);
    mean /= static_cast<double>(days.cols());
    return days.colwise() - mean;
  }
};

// Lloyd's iterations from the seeded centres: assign every day to its nearest centre (ties to the
// lower index), move the centres to their members' means, until no day changes cluster or
// max_iterations. The assignments are those of plain Lloyd with exact distances; the rest only
// saves time, and nearly all of it goes into measuring distances:
// - Hamerly's bounds (G. Hamerly, "Making k-means even faster", SDM 2010): per day an upper bound
//   on the distance to its centre and a lower bound on the distance to every other one, loosened
//   by how far the centres move. A day whose bounds prove its centre still strictly nearest is
//   not measured (a third of the days on 96-D noise, most of them on days with structure).
// - The days that are measured are measured in single precision, ||x||² - 2 x·c + ||c||² as one
//   matrix product (twice the SIMD width of double), with a rigorous error bound; a day whose two
//   nearest centres are within that bound of each other is measured again exactly in double,
//   ||x - c||², so the float pass never decides a (near) tie. lazyProduct (coefficient-wise dot
//   products) keeps the summation order fixed by the build, where a GEMM's blocking depends on
//   the cache sizes of the machine it runs on.
// - The members' sums are kept up to date by adding and subtracting the days that move, which
//   leaves rounding in them. On convergence they are summed afresh in day order, and the
//   iterations go on unless that changes no bit of any centre: the result is a fixed point for
//   the means as means_of computes them (typically at the cost of one more, cheap, pass).
class Lloyd {
 public:
  Lloyd(const Prepared& p, MatrixXd centres)
      : p_(p),
        k_(centres.cols()),
        centres_(std::move(centres)),
        sums_(MatrixXd::Zero(centres_.rows(), k_)),
        upper_(p.centred.cols()),
        lower_(p.centred.cols()),
        sizes_(static_cast<std::size_t>(k_), 0),
        // Error of one float ||c||² - 2 x·c relative to ||x||² + ||c||²: the dot product and the
        // norm within d·eps each, the rounding of x and c to float, the additions; about
        // fourfold. Plus an absolute part for values that underflow in float.
        tolerance_(2.0 * (2.0 * static_cast<double>(p.centred.rows()) + 8.0) *
                   std::numeric_limits<float>::epsilon()),
        underflow_(8.0 * (static_cast<double>(p.centred.rows()) + 2.0) *
                   std::numeric_limits<float>::denorm_min()) {
    // Unassigned (-1) days join their first cluster in day order: the sums start exact.
    run_.assignment.assign(static_cast<std::size_t>(p.centred.cols()), -1);
    std::vector<Eigen::Index> all(static_cast<std::size_t>(p.centred.cols()));
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<Eigen::Index>(i);
    measure(all);
    measured_ = centres_;
  }

  Run run(int max_iterations) {
    std::vector<Eigen::Index> pending;
    for (;;) {
      const bool settled = update();
      if (settled || run_.iterations == max_iterations) break;
      loosen_bounds(pending);
      measured_ = centres_;
      ++run_.iterations;
      if (measure(pending)) continue;
      resum();
      if (centres_ == measured_) break;
    }
    run_.within_ss = within_ss_of(p_.centred, run_.assignment, centres_);
    run_.centres = std::move(centres_);
    return std::move(run_);
  }

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  static constexpr Eigen::Index kBlock = 128;  // days per float product: a block fits in L1

  // Moves the bounds by the centres' drift since they were measured (a day's own centre moved by
  // drift(a), any other by at most the largest other drift) and lists the days they no longer
  // settle.
  void loosen_bounds(std::vector<Eigen::Index>& pending) {
    const VectorXd drift = (centres_ - measured_).colwise().norm().transpose();
    Eigen::Index most = 0;
    drift.maxCoeff(&most);
    double second = 0;
    for (Eigen::Index c = 0; c < k_; ++c) {
      if (c != most) second = std::max(second, drift(c));
    }
    VectorXd half_gap(k_);  // half the distance from each centre to the nearest other one
    for (Eigen::Index c = 0; c < k_; ++c) {
      double nearest = kInfinity;
      for (Eigen::Index o = 0; o < k_; ++o) {
        if (o != c) nearest = std::min(nearest, (centres_.col(c) - centres_.col(o)).norm());
      }
      half_gap(c) = nearest / 2;
    }
    pending.clear();
    for (Eigen::Index i = 0; i < p_.centred.cols(); ++i) {
      const int a = run_.assignment[static_cast<std::size_t>(i)];
      upper_(i) += drift(a);
      lower_(i) -= a == most ? second : drift(most);
      // The margin is far above the bounds' rounding and far below any drift that matters.
      if (upper_(i) * (1 + 1e-9) >= std::max(half_gap(a), lower_(i))) pending.push_back(i);
    }
  }

  // Nearest centre and bounds of the given days (ascending); returns whether any day moved.
  bool measure(const std::vector<Eigen::Index>& days) {
    if (!p_.use_float) {
      bool moved = false;
      for (Eigen::Index i : days) moved |= move_to(i, measure_exactly(i));
      return moved;
    }
    const Eigen::Index d = p_.centred.rows();
    const Eigen::MatrixXf centres_f = centres_.cast<float>();
    const Eigen::VectorXf centre_norms_f = centres_f.colwise().squaredNorm().transpose();
    const double largest_centre_norm = centres_.colwise().squaredNorm().maxCoeff();
    Eigen::MatrixXf gathered(d, kBlock);
    Eigen::MatrixXf dots(k_, kBlock);
    bool moved = false;
    for (std::size_t start = 0; start < days.size(); start += kBlock) {
      const std::size_t b = std::min<std::size_t>(kBlock, days.size() - start);
      const auto bi = static_cast<Eigen::Index>(b);
      if (days[start + b - 1] - days[start] == bi - 1) {  // consecutive days: no copy
        dots.leftCols(bi).noalias() =
            centres_f.transpose().lazyProduct(p_.centred_f.middleCols(days[start], bi));
      } else {
        for (std::size_t j = 0; j < b; ++j) {
          gathered.col(static_cast<Eigen::Index>(j)) = p_.centred_f.col(days[start + j]);
        }
        dots.leftCols(bi).noalias() = centres_f.transpose().lazyProduct(gathered.leftCols(bi));
      }
      for (std::size_t j = 0; j < b; ++j) {
        const Eigen::Index i = days[start + j];
        const auto col = static_cast<Eigen::Index>(j);
        int best = 0;
        float best_d = centre_norms_f(0) - 2 * dots(0, col);  // ||x - c||² - ||x||²
        float second_d = std::numeric_limits<float>::infinity();
        for (Eigen::Index c = 1; c < k_; ++c) {
          const float dc = centre_norms_f(c) - 2 * dots(c, col);
          if (dc < best_d) {
            second_d = best_d;
            best_d = dc;
            best = static_cast<int>(c);
          } else {
            second_d = std::min(second_d, dc);
          }
        }
        const double error = tolerance_ * (p_.norms(i) + largest_centre_norm) + underflow_;
        if (double{second_d} - double{best_d} > 2 * error) {
          upper_(i) = std::sqrt(std::max(0.0, p_.norms(i) + best_d + error));
          lower_(i) = std::sqrt(std::max(0.0, p_.norms(i) + second_d - error));
        } else {
          best = measure_exactly(i);
        }
        moved |= move_to(i, best);
      }
    }
    return moved;
  }

  int measure_exactly(Eigen::Index i) {
    const VectorXd d = (centres_.colwise() - p_.centred.col(i)).colwise().squaredNorm().transpose();
    int best = 0;
    double second_d = kInfinity;
    for (Eigen::Index c = 1; c < k_; ++c) {
      if (d(c) < d(best)) {
        second_d = d(best);
        best = static_cast<int>(c);
      } else {
        second_d = std::min(second_d, d(c));
      }
    }
    upper_(i) = std::sqrt(d(best));
    lower_(i) = std::sqrt(second_d);
    return best;
  }

  bool move_to(Eigen::Index i, int cluster) {
    int& a = run_.assignment[static_cast<std::size_t>(i)];
    if (a == cluster) return false;
    if (a >= 0) {
      --sizes_[static_cast<std::size_t>(a)];
      sums_.col(a) -= p_.centred.col(i);
    }
    ++sizes_[static_cast<std::size_t>(cluster)];
    sums_.col(cluster) += p_.centred.col(i);
    a = cluster;
    return true;
  }

  void resum() {
    sums_.setZero();
    for (Eigen::Index i = 0; i < p_.centred.cols(); ++i) {
      sums_.col(run_.assignment[static_cast<std::size_t>(i)]) += p_.centred.col(i);
    }
    means();
  }

  void means() {
    for (Eigen::Index c = 0; c < k_; ++c) {
      const int size = sizes_[static_cast<std::size_t>(c)];
      if (size > 0) centres_.col(c) = sums_.col(c) / size;
    }
  }

  // The update step: centres become the means of their members. An empty cluster takes the day
  // farthest from its own centroid (among clusters that can spare a day; ties -> lowest day), the
  // usual repair, and deterministic. Returns true when such a day already sat on its centroid:
  // then every day does, within_ss is 0 and no iteration can improve anything (the case of fewer
  // distinct days than clusters, where the tie rule would only empty the cluster again).
  bool update() {
    means();
    if (std::find(sizes_.begin(), sizes_.end(), 0) == sizes_.end()) return false;

    bool settled = false;
    const Eigen::Index n = p_.centred.cols();
    VectorXd distance(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const int a = run_.assignment[static_cast<std::size_t>(i)];
      distance(i) = (p_.centred.col(i) - centres_.col(a)).squaredNorm();
    }
    for (int empty = 0; empty < k_; ++empty) {
      if (sizes_[static_cast<std::size_t>(empty)] > 0) continue;
      Eigen::Index farthest = -1;  // exists: k <= n, so with an empty cluster another has >= 2
      for (Eigen::Index i = 0; i < n; ++i) {
        const int a = run_.assignment[static_cast<std::size_t>(i)];
        if (sizes_[static_cast<std::size_t>(a)] < 2) continue;
        if (farthest < 0 || distance(i) > distance(farthest)) farthest = i;
      }
      if (farthest < 0) throw std::logic_error("kmeans: no day to fill an empty cluster");
      if (distance(farthest) <= 0) settled = true;
      move_to(farthest, empty);
      distance(farthest) = 0;
      upper_(farthest) = kInfinity;  // bounds were for its old cluster: measure it next time
      lower_(farthest) = 0;
    }
    means();
    return settled;
  }

  const Prepared& p_;
  Eigen::Index k_;
  MatrixXd centres_;
  MatrixXd measured_;  // the centres the bounds were last measured against
  MatrixXd sums_;      // per cluster, the sum of its members
  VectorXd upper_, lower_;
  std::vector<int> sizes_;
  double tolerance_, underflow_;
  Run run_;
};

void check_options(const KMeansOptions& o, Eigen::Index n) {
  std::ostringstream m;
  if (o.clusters < 1) {
    m << o.clusters << " clusters requested; need at least 1";
  } else if (o.clusters > n) {
    m << o.clusters << " clusters requested but only " << n << " days (points)";
  } else if (o.restarts < 1) {
    m << "restarts = " << o.restarts << "; need at least 1";
  } else if (o.max_iterations < 1) {
    m << "max_iterations = " << o.max_iterations << "; need at least 1";
  } else {
    return;
  }
  reject("kmeans", m.str());
}

// k-means of prepared days with options already checked.
Clustering kmeans_of(const Prepared& p, const KMeansOptions& o) {
  const int k = o.clusters;
  const auto n = static_cast<std::size_t>(p.given.cols());

  Run best;
  for (int r = 0; r < o.restarts; ++r) {
    std::mt19937_64 rng(restart_seed(o.seed, r));
    Run run = Lloyd(p, seed_centres(p.centred, k, rng)).run(o.max_iterations);
    if (r == 0 || run.within_ss < best.within_ss) best = std::move(run);
  }

  // Canonical labels: in order of first member.
  std::vector<int> label(static_cast<std::size_t>(k), -1);
  int next_label = 0;
  Clustering out;
  out.assignment.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    int& l = label[static_cast<std::size_t>(best.assignment[i])];
    if (l < 0) l = next_label++;
    out.assignment[i] = l;
  }

  // From the days as given, not the centred copy: the centroids are the members' means in the
  // caller's space.
  const Days& days = p.given;
  const MatrixXd centres = means_of(days, out.assignment, k, out.sizes);
  out.centroids = centres.transpose();
  out.within_ss = within_ss_of(days, out.assignment, centres);
  // Same summation as within_ss with a single cluster, so k = 1 explains exactly 0.
  const std::vector<int> one_cluster(n, 0);
  std::vector<int> all;
  out.total_ss = within_ss_of(days, one_cluster, means_of(days, one_cluster, 1, all));
  out.iterations = best.iterations;

  out.medoids.assign(static_cast<std::size_t>(k), -1);
  std::vector<double> medoid_distance(static_cast<std::size_t>(k),
                                      std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    const int c = out.assignment[i];
    const double d = (days.col(static_cast<Eigen::Index>(i)) - centres.col(c)).squaredNorm();
    if (d < medoid_distance[static_cast<std::size_t>(c)]) {
      medoid_distance[static_cast<std::size_t>(c)] = d;
      out.medoids[static_cast<std::size_t>(c)] = static_cast<int>(i);
    }
  }
  return out;
}

}  // namespace

Standardisation standardisation_of(const MatrixXd& x) {
  check_points(x, "standardisation_of");
  const auto n = static_cast<double>(x.rows());
  Standardisation s;
  s.mean = x.colwise().sum() / n;
  s.scale.resize(x.cols());
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    if (x.col(j).minCoeff() == x.col(j).maxCoeff()) {
      // Constant: the sum / n of the mean may differ from the value in the last bit, which would
      // leave rounding noise instead of exact zeros.
      s.mean(j) = x(0, j);
      s.scale(j) = 1;
    } else {
      const double sd = std::sqrt((x.col(j).array() - s.mean(j)).square().sum() / n);
      s.scale(j) = sd > 0 ? sd : 1;
    }
  }
  return s;
}

MatrixXd standardise(const MatrixXd& x, const Standardisation& s) {
  if (s.mean.size() != x.cols() || s.scale.size() != x.cols()) {
    std::ostringstream m;
    m << x.cols() << " columns but the standardisation has " << s.mean.size() << " means and "
      << s.scale.size() << " scales";
    reject("standardise", m.str());
  }
  return ((x.rowwise() - s.mean).array().rowwise() / s.scale.array()).matrix();
}

MatrixXd unstandardise(const MatrixXd& z, const Standardisation& s) {
  if (s.mean.size() != z.cols() || s.scale.size() != z.cols()) {
    std::ostringstream m;
    m << z.cols() << " columns but the standardisation has " << s.mean.size() << " means and "
      << s.scale.size() << " scales";
    reject("unstandardise", m.str());
  }
  return ((z.array().rowwise() * s.scale.array()).matrix().rowwise() + s.mean);
}

Clustering kmeans(const MatrixXd& points, const KMeansOptions& options) {
  check_points(points, "kmeans");
  check_options(options, points.rows());
  const Prepared prepared(points);
  return kmeans_of(prepared, options);
}

std::vector<ElbowRow> elbow(const MatrixXd& points, int max_clusters, KMeansOptions options) {
  check_points(points, "elbow");
  if (max_clusters < 1) {
    reject("elbow", "max_clusters = " + std::to_string(max_clusters) + "; need at least 1");
  }
  const Prepared prepared(points);
  const int last = static_cast<int>(std::min<Eigen::Index>(max_clusters, points.rows()));
  std::vector<ElbowRow> table;
  table.reserve(static_cast<std::size_t>(last));
  for (int k = 1; k <= last; ++k) {
    options.clusters = k;
    check_options(options, points.rows());
    const Clustering c = kmeans_of(prepared, options);
    table.push_back({k, c.explained(), c.within_ss});
  }
  return table;
}

int smallest_clusters_reaching(const std::vector<ElbowRow>& table, double threshold) {
  if (table.empty()) reject("smallest_clusters_reaching", "empty elbow table");
  int reaching = std::numeric_limits<int>::max();
  int largest = table.front().clusters;
  for (const ElbowRow& row : table) {
    largest = std::max(largest, row.clusters);
    if (row.explained >= threshold) reaching = std::min(reaching, row.clusters);
  }
  return reaching == std::numeric_limits<int>::max() ? largest : reaching;
}

}  // namespace vertisim::study
