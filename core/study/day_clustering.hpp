#pragma once
// Day clustering for the wind study: every calendar day is one feature vector (one row), e.g. the
// hourly flight durations and energies of both directions. Days are grouped by k-means so that a
// few representative days (the medoids) stand for the whole period, and the elbow table tells how
// many groups are needed to explain most of the day-to-day variation.
//
// Promises:
// - Deterministic for a seed: the same input and options give bitwise the same result from the
//   same build. Random numbers come from std::mt19937_64 bits only (no standard distributions,
//   whose output is implementation-defined); restart r is seeded with the (r+1)-th output of
//   splitmix64 started at `seed`.
// - Canonical cluster order: clusters are numbered by their first member, so day 0 is in cluster
//   0, the first day not in cluster 0 is in cluster 1, and so on. The result therefore does not
//   depend on which restart won, only on the partition.
// - Every cluster of a result has at least one member, also when there are fewer distinct days
//   than clusters.
// - The assignment is that of plain Lloyd on exact (double) squared distances: once converged
//   (within max_iterations) every day is at its nearest centroid, ties to the lower index.
//   (Internally a single-precision pass with a rigorous error bound and Hamerly's bounds save time;
//   neither decides a near tie.)
// - No shared state: the functions may run concurrently.
// - Bad input throws std::invalid_argument naming the problem (empty matrix, non-finite value with
//   its row and column, clusters outside [1, days], restarts or iterations < 1).

#include <cstdint>
#include <vector>

#include <Eigen/Dense>

namespace vertisim::study {

// Column-wise centring and scaling over the days. `scale` is the population standard deviation;
// a constant column gets scale 1 (and its value as the mean), so it standardises to exactly 0
// instead of dividing by zero.
struct Standardisation {
  Eigen::RowVectorXd mean, scale;
};

// Statistics of x (n days × d features). Throws for an empty or non-finite x.
Standardisation standardisation_of(const Eigen::MatrixXd& x);
// (x - mean) / scale, column by column. Throws when the column count differs from s.
Eigen::MatrixXd standardise(const Eigen::MatrixXd& x, const Standardisation& s);
// z * scale + mean: the inverse of standardise, e.g. to read centroids in the original units.
Eigen::MatrixXd unstandardise(const Eigen::MatrixXd& z, const Standardisation& s);

struct KMeansOptions {
  int clusters = 8;
  int restarts = 10;         // seeded k-means++ runs; the one with the lowest within_ss is kept
  int max_iterations = 300;  // Lloyd iterations per restart
  std::uint64_t seed = 1;
};

struct Clustering {
  Eigen::MatrixXd centroids;    // k × d: mean of each cluster's members, in the points' space
  std::vector<int> assignment;  // n entries in [0, k): the cluster of each day
  std::vector<int> sizes;       // k: members per cluster, all >= 1
  std::vector<int> medoids;     // k: the member nearest (Euclidean) its centroid; ties -> lowest
  double within_ss = 0;         // sum of squared distances of the days to their centroid
  double total_ss = 0;          // sum of squared distances of the days to the overall mean
  int iterations = 0;           // Lloyd iterations (assignment passes) of the kept restart

  // Share of the total variation explained by the clustering: 1 - within/total (between/total);
  // 1 when total_ss == 0 (all days alike).
  double explained() const { return total_ss > 0 ? 1.0 - within_ss / total_ss : 1.0; }
};

// k-means of the rows of `points`: k-means++ seeding, then Lloyd iterations until no day changes
// cluster (ties go to the lower cluster index; an emptied cluster takes the day farthest from its
// centroid), over options.restarts restarts. Scale the columns first (standardise) if they are
// in different units: distances are plain Euclidean.
Clustering kmeans(const Eigen::MatrixXd& points, const KMeansOptions& options);

struct ElbowRow {
  int clusters;
  double explained;
  double within_ss;
};

// kmeans for k = 1..min(max_clusters, n) with the other options as given (options.clusters is
// ignored), one row per k in increasing k. explained is usually but not provably non-decreasing
// in k (k-means finds local optima).
std::vector<ElbowRow> elbow(const Eigen::MatrixXd& points, int max_clusters, KMeansOptions options);

// The smallest k whose explained variation reaches `threshold` (>=, e.g. 0.70); the largest k of
// the table when none does. Throws for an empty table.
int smallest_clusters_reaching(const std::vector<ElbowRow>& table, double threshold);

}  // namespace vertisim::study
