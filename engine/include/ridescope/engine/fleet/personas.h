#pragma once
// Personas (thesis section 5.6, Figure 5.6): vehicles clustered on their standardised usage
// features, each cluster described by its feature means. k-means with k-means++ seeding
// (Arthur and Vassilvitskii 2007) and Lloyd's iterations; k chosen, or from a range by the
// best mean silhouette (Rousseeuw 1987).

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

namespace ridescope::fleet {

// z-scores per column (feature): (x − mean) / standard deviation, the population's (divided
// by n, as scikit-learn's StandardScaler). A constant column keeps scale 1 (its z-scores are 0).
struct Standardised {
  Eigen::MatrixXd z;      // rows: vehicles, columns: features
  Eigen::RowVectorXd mean;
  Eigen::RowVectorXd scale;
};
Standardised standardise(const Eigen::MatrixXd& x);

struct Clustering {
  int k = 0;
  std::vector<int> labels;  // per row, 0 … k − 1
  Eigen::MatrixXd centres;  // k rows
  double inertia = 0.0;     // sum of squared distances to the own centre
};

struct KMeansOptions {
  std::uint64_t seed = 1;
  int restarts = 10;        // the best of this many seedings (least inertia)
  int max_iterations = 300;
};

// k-means of the rows of `x` into k clusters (1 ≤ k ≤ rows). Deterministic for a seed.
Clustering kMeans(const Eigen::MatrixXd& x, int k, const KMeansOptions& options);

// The mean over all rows of s(i) = (b − a) / max(a, b), a the mean distance to the rest of
// the own cluster, b the least mean distance to another cluster; s(i) = 0 in a cluster of
// one. Needs 2 ≤ k < rows. O(rows² · columns).
double meanSilhouette(const Eigen::MatrixXd& x, const std::vector<int>& labels, int k);

// The same of several labellings of the same rows at once, each pair's distance computed
// once for all of them (the silhouette's choice of k compares k_min … k_max so).
struct Labelling {
  const std::vector<int>* labels = nullptr;
  int k = 0;
};
std::vector<double> meanSilhouettes(const Eigen::MatrixXd& x, const std::vector<Labelling>& labellings);

struct Personas {
  Clustering clustering;
  double silhouette = 0.0;
  std::vector<double> silhouette_by_k;  // for k_min … k_max when k was chosen so, else empty
  Eigen::MatrixXd feature_means;        // per cluster, the means of the features in their units
};

// The personas of the vehicles `x` (rows; features in their units): standardised, clustered
// with `k`, or with the k of k_min … k_max (capped at rows − 1) of the best mean silhouette.
Personas findPersonas(const Eigen::MatrixXd& x, std::optional<int> k, const KMeansOptions& options, int k_min = 2,
                      int k_max = 8);

}  // namespace ridescope::fleet
