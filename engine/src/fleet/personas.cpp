#include "ridescope/engine/fleet/personas.h"

#include "ridescope/engine/random.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

namespace ridescope::fleet {
namespace {

// A uniform double in [0, 1) from the top 53 bits of one draw.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// k-means++: the first centre a uniform row, each next one a row drawn with probability
// proportional to its squared distance to the nearest centre so far.
Eigen::MatrixXd seedCentres(const Eigen::MatrixXd& x, int k, std::mt19937_64& rng) {
  const auto n = static_cast<std::uint64_t>(x.rows());
  Eigen::MatrixXd centres(k, x.cols());
  centres.row(0) = x.row(static_cast<Eigen::Index>(uniformBelow(rng, n)));
  Eigen::VectorXd nearest = (x.rowwise() - centres.row(0)).rowwise().squaredNorm();
  for (int c = 1; c < k; ++c) {
    const double total = nearest.sum();
    Eigen::Index chosen = 0;
    if (total > 0.0) {
      double target = uniform01(rng) * total;
      chosen = x.rows() - 1;
      for (Eigen::Index i = 0; i < x.rows(); ++i) {
        target -= nearest(i);
        if (target < 0.0) {
          chosen = i;
          break;
        }
      }
    } else {
      chosen = static_cast<Eigen::Index>(uniformBelow(rng, n));  // all rows coincide with centres
    }
    centres.row(c) = x.row(chosen);
    nearest = nearest.cwiseMin((x.rowwise() - centres.row(c)).rowwise().squaredNorm());
  }
  return centres;
}

// Lloyd's iterations from `centres` until no label changes. An emptied cluster takes the
// row farthest from its centre.
Clustering lloyd(const Eigen::MatrixXd& x, Eigen::MatrixXd centres, int max_iterations) {
  const int k = static_cast<int>(centres.rows());
  Clustering out;
  out.k = k;
  out.labels.assign(static_cast<std::size_t>(x.rows()), -1);
  Eigen::VectorXd distance(x.rows());
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    bool changed = false;
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      Eigen::Index best = 0;
      distance(i) = (centres.rowwise() - x.row(i)).rowwise().squaredNorm().minCoeff(&best);
      if (out.labels[static_cast<std::size_t>(i)] != static_cast<int>(best)) {
        out.labels[static_cast<std::size_t>(i)] = static_cast<int>(best);
        changed = true;
      }
    }
    if (!changed) break;
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(k, x.cols());
    std::vector<int> sizes(static_cast<std::size_t>(k), 0);
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      sums.row(out.labels[static_cast<std::size_t>(i)]) += x.row(i);
      ++sizes[static_cast<std::size_t>(out.labels[static_cast<std::size_t>(i)])];
    }
    for (int c = 0; c < k; ++c) {
      if (sizes[static_cast<std::size_t>(c)] > 0) {
        centres.row(c) = sums.row(c) / sizes[static_cast<std::size_t>(c)];
      } else {
        Eigen::Index far = 0;
        distance.maxCoeff(&far);
        centres.row(c) = x.row(far);
        distance(far) = 0.0;
      }
    }
  }
  out.inertia = 0.0;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    out.inertia += (x.row(i) - centres.row(out.labels[static_cast<std::size_t>(i)])).squaredNorm();
  }
  out.centres = std::move(centres);
  return out;
}

}  // namespace

Standardised standardise(const Eigen::MatrixXd& x) {
  Standardised s;
  const auto n = static_cast<double>(std::max<Eigen::Index>(x.rows(), 1));
  s.mean = x.colwise().mean();
  const Eigen::MatrixXd centred = x.rowwise() - s.mean;
  s.scale = (centred.colwise().squaredNorm() / n).cwiseSqrt();
  for (Eigen::Index j = 0; j < s.scale.size(); ++j) {
    if (!(s.scale(j) > 0.0)) s.scale(j) = 1.0;
  }
  s.z = centred.array().rowwise() / s.scale.array();
  return s;
}

Clustering kMeans(const Eigen::MatrixXd& x, int k, const KMeansOptions& options) {
  if (k < 1 || k > x.rows()) {
    throw std::invalid_argument("k-means: k = " + std::to_string(k) + " clusters of " + std::to_string(x.rows()) +
                                " vehicles");
  }
  std::mt19937_64 rng(options.seed);
  Clustering best;
  best.inertia = std::numeric_limits<double>::infinity();
  for (int r = 0; r < std::max(options.restarts, 1); ++r) {
    Clustering c = lloyd(x, seedCentres(x, k, rng), options.max_iterations);
    if (c.inertia < best.inertia) best = std::move(c);
  }
  return best;
}

std::vector<double> meanSilhouettes(const Eigen::MatrixXd& x, const std::vector<Labelling>& labellings) {
  const Eigen::Index n = x.rows();
  const std::size_t m = labellings.size();
  // Each labelling's cluster sizes, and where its clusters' sums start in one row of sums.
  std::vector<std::vector<int>> sizes(m);
  std::vector<std::size_t> first(m + 1, 0);
  for (std::size_t l = 0; l < m; ++l) {
    const int k = labellings[l].k;
    if (k < 2 || k >= n) throw std::invalid_argument("silhouette: needs 2 ≤ k < " + std::to_string(n));
    if (labellings[l].labels->size() != static_cast<std::size_t>(n)) {
      throw std::invalid_argument("silhouette: " + std::to_string(labellings[l].labels->size()) + " labels for " +
                                  std::to_string(n) + " rows");
    }
    sizes[l].assign(static_cast<std::size_t>(k), 0);
    for (int c : *labellings[l].labels) ++sizes[l][static_cast<std::size_t>(c)];
    first[l + 1] = first[l] + static_cast<std::size_t>(k);
  }
  // The rows contiguous, each distance computed once for every labelling.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = x;
  std::vector<const int*> label(m);
  for (std::size_t l = 0; l < m; ++l) label[l] = labellings[l].labels->data();
  // s(i) of every row and labelling, the rows shared out over the cores; summed in row
  // order after, so that the means do not depend on the number of cores.
  std::vector<double> s(static_cast<std::size_t>(n) * m, 0.0);
  auto rowsFrom = [&](Eigen::Index begin, Eigen::Index end) {
    std::vector<double> sum_to(first[m]);
    for (Eigen::Index i = begin; i < end; ++i) {
      std::fill(sum_to.begin(), sum_to.end(), 0.0);
      for (Eigen::Index j = 0; j < n; ++j) {
        if (j == i) continue;
        const double d = (rows.row(i) - rows.row(j)).norm();
        for (std::size_t l = 0; l < m; ++l) sum_to[first[l] + static_cast<std::size_t>(label[l][j])] += d;
      }
      for (std::size_t l = 0; l < m; ++l) {
        const auto own = static_cast<std::size_t>(label[l][i]);
        if (sizes[l][own] <= 1) continue;  // s(i) = 0
        const double* sums = sum_to.data() + first[l];
        const double a = sums[own] / (sizes[l][own] - 1);
        double b = std::numeric_limits<double>::infinity();
        for (std::size_t c = 0; c < sizes[l].size(); ++c) {
          if (c != own && sizes[l][c] > 0) b = std::min(b, sums[c] / sizes[l][c]);
        }
        s[static_cast<std::size_t>(i) * m + l] = (b - a) / std::max(a, b);
      }
    }
  };
  const Eigen::Index workers =
      std::min<Eigen::Index>(n, std::clamp<unsigned>(std::thread::hardware_concurrency(), 1U, 64U));
  std::vector<std::thread> pool;
  for (Eigen::Index w = 1; w < workers; ++w) pool.emplace_back(rowsFrom, n * w / workers, n * (w + 1) / workers);
  rowsFrom(0, n / workers);
  for (std::thread& t : pool) t.join();
  std::vector<double> total(m, 0.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (std::size_t l = 0; l < m; ++l) total[l] += s[static_cast<std::size_t>(i) * m + l];
  }
  for (double& t : total) t /= static_cast<double>(n);
  return total;
}

double meanSilhouette(const Eigen::MatrixXd& x, const std::vector<int>& labels, int k) {
  return meanSilhouettes(x, {Labelling{&labels, k}}).front();
}

Personas findPersonas(const Eigen::MatrixXd& x, std::optional<int> k, const KMeansOptions& options, int k_min,
                      int k_max) {
  const Standardised s = standardise(x);
  Personas p;
  if (k) {
    p.clustering = kMeans(s.z, *k, options);
    p.silhouette = *k >= 2 && *k < x.rows() ? meanSilhouette(s.z, p.clustering.labels, *k)
                                            : std::numeric_limits<double>::quiet_NaN();
  } else {
    const int last = std::min<int>(k_max, static_cast<int>(x.rows()) - 1);
    if (last < k_min) {
      throw std::invalid_argument("personas: " + std::to_string(x.rows()) + " vehicles are too few for " +
                                  std::to_string(k_min) + " clusters");
    }
    std::vector<Clustering> candidates;
    std::vector<Labelling> labellings;
    {
      // Each candidate k on a thread of its own (each seeds its own generator).
      std::vector<std::future<Clustering>> runs;
      for (int candidate = k_min; candidate <= last; ++candidate) {
        runs.push_back(std::async(std::launch::async, [&s, &options, candidate] { return kMeans(s.z, candidate, options); }));
      }
      for (std::future<Clustering>& run : runs) candidates.push_back(run.get());
    }
    for (const Clustering& c : candidates) labellings.push_back({&c.labels, c.k});
    p.silhouette_by_k = meanSilhouettes(s.z, labellings);
    p.silhouette = -std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      if (p.silhouette_by_k[c] > p.silhouette) {
        p.silhouette = p.silhouette_by_k[c];
        p.clustering = std::move(candidates[c]);
      }
    }
  }
  p.feature_means = Eigen::MatrixXd::Zero(p.clustering.k, x.cols());
  std::vector<int> sizes(static_cast<std::size_t>(p.clustering.k), 0);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const int c = p.clustering.labels[static_cast<std::size_t>(i)];
    p.feature_means.row(c) += x.row(i);
    ++sizes[static_cast<std::size_t>(c)];
  }
  for (int c = 0; c < p.clustering.k; ++c) {
    if (sizes[static_cast<std::size_t>(c)] > 0) p.feature_means.row(c) /= sizes[static_cast<std::size_t>(c)];
  }
  return p;
}

}  // namespace ridescope::fleet
