// Day clustering: recovery of known clusters, determinism and canonical order, the explained
// variation against a hand computation, convergence to a true Lloyd fixed point at any scale,
// standardisation, medoids, the elbow table and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "study/day_clustering.hpp"

namespace vertisim::study {
namespace {

using Eigen::MatrixXd;

// Test data from the engine's bits only, so it is the same on every standard library.
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double normal(std::mt19937_64& rng) {  // Box-Muller
  const double u = 1.0 - uniform01(rng);
  const double v = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
}

struct Blobs {
  MatrixXd points;
  std::vector<int> truth;  // blob of each point, in canonical order (by first member)
};

// `per_blob` points around each of `centres` (rows) with unit sd, in a shuffled order so that the
// canonical labels differ from the generating ones.
Blobs blobs(const MatrixXd& centres, int per_blob, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto k = static_cast<int>(centres.rows());
  const int n = k * per_blob;
  std::vector<int> blob(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) blob[static_cast<std::size_t>(i)] = i % k;
  for (int i = n - 1; i > 0; --i) {  // Fisher-Yates
    const auto j = static_cast<int>(uniform01(rng) * (i + 1));
    std::swap(blob[static_cast<std::size_t>(i)], blob[static_cast<std::size_t>(j)]);
  }
  Blobs b;
  b.points.resize(n, centres.cols());
  for (int i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < centres.cols(); ++j) {
      b.points(i, j) = centres(blob[static_cast<std::size_t>(i)], j) + normal(rng);
    }
  }
  std::vector<int> label(static_cast<std::size_t>(k), -1);
  int next = 0;
  for (int g : blob) {
    int& l = label[static_cast<std::size_t>(g)];
    if (l < 0) l = next++;
    b.truth.push_back(l);
  }
  return b;
}

Blobs three_blobs_2d() {
  MatrixXd centres(3, 2);
  centres << 0, 0, 20, 0, 10, 20;
  return blobs(centres, 40, 7);
}

Blobs three_blobs_96d() {
  std::mt19937_64 rng(11);
  MatrixXd centres(3, 96);
  for (Eigen::Index i = 0; i < centres.size(); ++i) centres(i) = 4 * normal(rng);
  return blobs(centres, 60, 13);
}

MatrixXd random_points(int n, int d, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  MatrixXd x(n, d);
  for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = normal(rng);
  return x;
}

KMeansOptions with_clusters(int k, std::uint64_t seed = 1) {
  KMeansOptions o;
  o.clusters = k;
  o.seed = seed;
  return o;
}

std::string message_of(const MatrixXd& x, const KMeansOptions& o) {
  try {
    kmeans(x, o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(DayClustering, RecoversThreeBlobsIn2D) {
  const Blobs b = three_blobs_2d();
  const Clustering c = kmeans(b.points, with_clusters(3));
  EXPECT_EQ(c.assignment, b.truth);
  EXPECT_EQ(c.sizes, (std::vector<int>{40, 40, 40}));
  EXPECT_GT(c.explained(), 0.95);
}

TEST(DayClustering, RecoversThreeBlobsIn96D) {
  const Blobs b = three_blobs_96d();
  const Clustering c = kmeans(b.points, with_clusters(3));
  EXPECT_EQ(c.assignment, b.truth);
  EXPECT_EQ(c.centroids.rows(), 3);
  EXPECT_EQ(c.centroids.cols(), 96);
}

TEST(DayClustering, CanonicalOrderNumbersClustersByFirstMember) {
  const Clustering c = kmeans(random_points(200, 5, 3), with_clusters(6));
  ASSERT_EQ(c.assignment.size(), 200u);
  EXPECT_EQ(c.assignment[0], 0);
  int seen = 0;  // labels appear in the order 0, 1, 2, ... of first appearance
  for (int a : c.assignment) {
    ASSERT_GE(a, 0);
    ASSERT_LE(a, seen);
    if (a == seen) ++seen;
  }
  EXPECT_EQ(seen, 6);
  EXPECT_EQ(std::accumulate(c.sizes.begin(), c.sizes.end(), 0), 200);
}

TEST(DayClustering, SameSeedGivesBitwiseTheSameResult) {
  const MatrixXd x = random_points(300, 8, 5);
  const Clustering a = kmeans(x, with_clusters(5, 42));
  const Clustering b = kmeans(x, with_clusters(5, 42));
  EXPECT_EQ(a.assignment, b.assignment);
  EXPECT_TRUE((a.centroids.array() == b.centroids.array()).all());
  EXPECT_EQ(a.within_ss, b.within_ss);
  EXPECT_EQ(a.medoids, b.medoids);
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST(DayClustering, SeedsMatterOnNoiseButNotOnSeparatedData) {
  // On unstructured data a single restart lands in seed-dependent local optima ...
  const MatrixXd noise = random_points(300, 8, 5);
  KMeansOptions one = with_clusters(5, 1);
  one.restarts = 1;
  bool some_differ = false;
  const Clustering first = kmeans(noise, one);
  for (std::uint64_t s = 2; s <= 6 && !some_differ; ++s) {
    one.seed = s;
    some_differ = kmeans(noise, one).assignment != first.assignment;
  }
  EXPECT_TRUE(some_differ) << "the seed has no effect";
  // ... while well-separated clusters come out the same for any seed, in the same labels.
  const Blobs b = three_blobs_96d();
  const Clustering c1 = kmeans(b.points, with_clusters(3, 1));
  const Clustering c2 = kmeans(b.points, with_clusters(3, 987654321));
  EXPECT_EQ(c1.assignment, c2.assignment);
  EXPECT_EQ(c1.medoids, c2.medoids);
}

TEST(DayClustering, ExplainedVariationMatchesHandComputation) {
  // {0, 1, 2} and {10, 11, 12}: means 1 and 11, within = 2 + 2 = 4; overall mean 6, total =
  // 36 + 25 + 16 + 16 + 25 + 36 = 154. Given out of order: day 0 is 11 (so cluster 0 is the high
  // one).
  MatrixXd x(6, 1);
  x << 11, 0, 12, 1, 10, 2;
  const Clustering c = kmeans(x, with_clusters(2));
  EXPECT_EQ(c.assignment, (std::vector<int>{0, 1, 0, 1, 0, 1}));
  EXPECT_DOUBLE_EQ(c.centroids(0, 0), 11.0);
  EXPECT_DOUBLE_EQ(c.centroids(1, 0), 1.0);
  EXPECT_EQ(c.sizes, (std::vector<int>{3, 3}));
  EXPECT_EQ(c.medoids, (std::vector<int>{0, 3}));
  EXPECT_DOUBLE_EQ(c.within_ss, 4.0);
  EXPECT_DOUBLE_EQ(c.total_ss, 154.0);
  EXPECT_DOUBLE_EQ(c.explained(), 150.0 / 154.0);
}

TEST(DayClustering, OneClusterExplainsNothingAndOnePerDayExplainsAll) {
  const MatrixXd x = random_points(30, 4, 9);
  const Clustering one = kmeans(x, with_clusters(1));
  EXPECT_EQ(one.explained(), 0.0);
  EXPECT_TRUE(one.centroids.isApprox(x.colwise().mean(), 1e-12));
  const Clustering all = kmeans(x, with_clusters(30));
  EXPECT_EQ(all.within_ss, 0.0);
  EXPECT_EQ(all.explained(), 1.0);
  EXPECT_EQ(all.sizes, std::vector<int>(30, 1));
}

TEST(DayClustering, FewerDistinctDaysThanClustersStillFillsEveryCluster) {
  MatrixXd x(7, 2);
  x << 1, 1, 5, 5, 1, 1, 1, 1, 5, 5, 1, 1, 5, 5;  // two distinct days
  const Clustering c = kmeans(x, with_clusters(4));
  ASSERT_EQ(c.sizes.size(), 4u);
  for (int s : c.sizes) EXPECT_GE(s, 1);
  EXPECT_EQ(c.within_ss, 0.0);
  EXPECT_EQ(c.explained(), 1.0);

  const MatrixXd same = MatrixXd::Constant(5, 3, 2.5);  // all days alike: total_ss == 0
  const Clustering s = kmeans(same, with_clusters(3));
  for (int size : s.sizes) EXPECT_GE(size, 1);
  EXPECT_EQ(s.total_ss, 0.0);
  EXPECT_EQ(s.explained(), 1.0);
}

TEST(DayClustering, CentroidsAreMemberMeansAndMedoidsTheNearestMembers) {
  const MatrixXd x = random_points(250, 6, 21);
  const Clustering c = kmeans(x, with_clusters(7));
  const auto k = static_cast<int>(c.centroids.rows());
  ASSERT_EQ(k, 7);
  double within = 0;
  for (int j = 0; j < k; ++j) {
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(x.cols());
    int members = 0;
    int nearest = -1;
    double nearest_d = std::numeric_limits<double>::infinity();
    for (int i = 0; i < x.rows(); ++i) {
      if (c.assignment[static_cast<std::size_t>(i)] != j) continue;
      sum += x.row(i);
      ++members;
      const double d = (x.row(i) - c.centroids.row(j)).squaredNorm();
      within += d;
      if (d < nearest_d) {
        nearest_d = d;
        nearest = i;
      }
    }
    EXPECT_EQ(members, c.sizes[static_cast<std::size_t>(j)]);
    EXPECT_TRUE(c.centroids.row(j).isApprox(sum / members, 1e-12)) << "cluster " << j;
    EXPECT_EQ(c.medoids[static_cast<std::size_t>(j)], nearest) << "cluster " << j;
  }
  EXPECT_NEAR(c.within_ss, within, 1e-9 * within);
  // Lloyd converged: every day is at its nearest centroid.
  for (int i = 0; i < x.rows(); ++i) {
    Eigen::Index best = 0;
    (c.centroids.rowwise() - x.row(i)).rowwise().squaredNorm().minCoeff(&best);
    EXPECT_EQ(c.assignment[static_cast<std::size_t>(i)], best) << "day " << i;
  }
}

// Every day is at a nearest centroid (up to rounding): what Lloyd converges to. Skipping a day
// wrongly (bounds) or misjudging a near tie (float pass) would leave one elsewhere.
void expect_lloyd_fixed_point(const MatrixXd& x, const Clustering& c) {
  for (int i = 0; i < x.rows(); ++i) {
    const Eigen::VectorXd d = (c.centroids.rowwise() - x.row(i)).rowwise().squaredNorm();
    const double own = d(c.assignment[static_cast<std::size_t>(i)]);
    EXPECT_LE(own, d.minCoeff() * (1 + 1e-12)) << "day " << i;
  }
}

TEST(DayClustering, ResultIsALloydFixedPoint) {
  const MatrixXd noise = random_points(600, 96, 41);  // bounds prune little, many near ties
  for (int k : {2, 5, 12}) {
    const Clustering c = kmeans(noise, with_clusters(k));
    expect_lloyd_fixed_point(noise, c);
    EXPECT_LT(c.iterations, 300) << "k " << k;
  }
  const Blobs b = three_blobs_2d();
  expect_lloyd_fixed_point(b.points, kmeans(b.points, with_clusters(7)));
}

TEST(DayClustering, SamePartitionAtAnyScaleAndOffset) {
  // Huge values cannot be measured in float and tiny ones underflow there; both must fall back
  // to exact distances and find what the unit-scale data give.
  const MatrixXd x = random_points(300, 12, 43);
  const Clustering unit = kmeans(x, with_clusters(6));
  for (double scale : {1e25, 1e-30}) {
    const Clustering scaled = kmeans(x * scale, with_clusters(6));
    EXPECT_EQ(scaled.assignment, unit.assignment) << "scale " << scale;
  }
  // Far from the origin (durations in seconds, say): centring keeps the distances accurate.
  const MatrixXd far = (x.array() + 1e6).matrix();
  EXPECT_EQ(kmeans(far, with_clusters(6)).assignment, unit.assignment);
}

TEST(DayClustering, MaxIterationsBoundsTheLloydIterations) {
  const MatrixXd x = random_points(400, 10, 17);
  KMeansOptions o = with_clusters(8);
  o.max_iterations = 1;
  o.restarts = 3;
  const Clustering c = kmeans(x, o);
  EXPECT_EQ(c.iterations, 1);
  EXPECT_TRUE(kmeans(x, with_clusters(8)).iterations > 1);
}

TEST(DayClustering, StandardiseRoundTripAndConstantColumn) {
  MatrixXd x = random_points(50, 4, 31);
  x.col(1) = 3 * x.col(1).array() + 100;
  x.col(2).setConstant(0.1);  // 0.1 * 50 / 50 is not 0.1 in floating point
  const Standardisation s = standardisation_of(x);
  EXPECT_EQ(s.scale(2), 1.0);
  EXPECT_EQ(s.mean(2), 0.1);
  const MatrixXd z = standardise(x, s);
  EXPECT_TRUE((z.col(2).array() == 0.0).all());
  for (int j : {0, 1, 3}) {
    EXPECT_NEAR(z.col(j).mean(), 0.0, 1e-12) << "column " << j;
    EXPECT_NEAR(std::sqrt(z.col(j).squaredNorm() / static_cast<double>(z.rows())), 1.0, 1e-12)
        << "column " << j;
  }
  EXPECT_TRUE(unstandardise(z, s).isApprox(x, 1e-13));
  EXPECT_THROW(standardise(x.leftCols(3), s), std::invalid_argument);
}

TEST(DayClustering, ElbowRisesAndThresholdPicksTheTrueNumberOfClusters) {
  const Blobs b = three_blobs_2d();
  const std::vector<ElbowRow> table = elbow(b.points, 6, KMeansOptions{});
  ASSERT_EQ(table.size(), 6u);
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(table[i].clusters, static_cast<int>(i) + 1);
    if (i > 0) {
      EXPECT_GE(table[i].explained, table[i - 1].explained - 1e-9) << "k " << i + 1;
    }
  }
  EXPECT_EQ(table[0].explained, 0.0);
  EXPECT_LT(table[1].explained, 0.9);
  EXPECT_GT(table[2].explained, 0.9);
  EXPECT_EQ(smallest_clusters_reaching(table, 0.9), 3);
  EXPECT_EQ(smallest_clusters_reaching(table, 0.0), 1);
  EXPECT_EQ(smallest_clusters_reaching(table, 1.5), 6);  // none reaches: the largest k
  EXPECT_EQ(table[2].within_ss, kmeans(b.points, with_clusters(3)).within_ss);
}

TEST(DayClustering, ElbowStopsAtTheNumberOfDays) {
  const std::vector<ElbowRow> table = elbow(random_points(4, 2, 1), 10, KMeansOptions{});
  ASSERT_EQ(table.size(), 4u);
  EXPECT_EQ(table.back().clusters, 4);
  EXPECT_EQ(table.back().explained, 1.0);
  EXPECT_THROW(smallest_clusters_reaching({}, 0.5), std::invalid_argument);
  EXPECT_THROW(elbow(random_points(4, 2, 1), 0, KMeansOptions{}), std::invalid_argument);
}

TEST(DayClustering, RejectsBadInput) {
  const MatrixXd x = random_points(5, 3, 2);
  EXPECT_NE(message_of(x, with_clusters(6)).find("6 clusters requested but only 5 days"),
            std::string::npos)
      << message_of(x, with_clusters(6));
  EXPECT_THROW(kmeans(x, with_clusters(0)), std::invalid_argument);
  KMeansOptions no_restarts = with_clusters(2);
  no_restarts.restarts = 0;
  EXPECT_THROW(kmeans(x, no_restarts), std::invalid_argument);
  EXPECT_THROW(kmeans(MatrixXd(0, 3), with_clusters(1)), std::invalid_argument);
  EXPECT_THROW(kmeans(MatrixXd(3, 0), with_clusters(1)), std::invalid_argument);

  MatrixXd bad = x;
  bad(2, 1) = std::numeric_limits<double>::quiet_NaN();
  const std::string m = message_of(bad, with_clusters(2));
  EXPECT_NE(m.find("row 2, column 1"), std::string::npos) << m;
  bad(2, 1) = 0;
  bad(4, 0) = std::numeric_limits<double>::infinity();
  EXPECT_NE(message_of(bad, with_clusters(2)).find("row 4, column 0"), std::string::npos);
  EXPECT_THROW(standardisation_of(bad), std::invalid_argument);
  EXPECT_THROW(elbow(bad, 3, KMeansOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace vertisim::study
