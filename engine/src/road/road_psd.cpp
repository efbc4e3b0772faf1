#include "ridescope/engine/road/road_psd.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace ridescope::road {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};
template <typename T>
using FftwBuffer = std::unique_ptr<T[], FftwFree>;

// Real-to-complex plans by length, created once under the planner lock and shared; all
// buffers come from fftw_malloc so the new-array execute interface keeps its alignment.
class PlanCache {
 public:
  // Touching the lock first makes it outlive the cache (statics die in reverse order).
  PlanCache() { static_cast<void>(fftwPlannerMutex()); }
  ~PlanCache() {
    std::lock_guard lock(fftwPlannerMutex());
    for (auto& [n, plan] : plans_) fftw_destroy_plan(plan);
  }
  fftw_plan get(int n) {
    std::lock_guard lock(fftwPlannerMutex());
    auto it = plans_.find(n);
    if (it != plans_.end()) return it->second;
    FftwBuffer<double> in(static_cast<double*>(fftw_malloc(sizeof(double) * n)));
    FftwBuffer<fftw_complex> out(
        static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * (n / 2 + 1))));
    fftw_plan plan = fftw_plan_dft_r2c_1d(n, in.get(), out.get(), FFTW_ESTIMATE);
    if (plan == nullptr) throw std::runtime_error("FFTW could not plan a real FFT");
    plans_.emplace(n, plan);
    return plan;
  }

 private:
  std::map<int, fftw_plan> plans_;
};

PlanCache& planCache() {
  static PlanCache cache;
  return cache;
}

// Tukey (tapered cosine) window of length m and taper ratio r (0: rectangular, 1: Hann).
std::vector<double> tukey(std::size_t m, double r) {
  std::vector<double> w(m, 1.0);
  if (r <= 0.0 || m < 2) return w;
  const double width = std::min(r, 1.0) * static_cast<double>(m - 1) / 2.0;
  for (std::size_t k = 0; k < m; ++k) {
    const double t = std::min(static_cast<double>(k), static_cast<double>(m - 1 - k));
    if (t < width) w[k] = 0.5 * (1.0 - std::cos(std::numbers::pi * t / width));
  }
  return w;
}

// Subtracts the least-squares line a + b k from z in place.
void detrendLine(std::span<double> z) {
  const std::size_t m = z.size();
  if (m < 2) {
    if (m == 1) z[0] = 0.0;
    return;
  }
  const double kMean = static_cast<double>(m - 1) / 2.0;
  double zMean = 0.0;
  for (double v : z) zMean += v;
  zMean /= static_cast<double>(m);
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    const double dk = static_cast<double>(k) - kMean;
    sxy += dk * (z[k] - zMean);
    sxx += dk * dk;
  }
  const double slope = sxy / sxx;
  for (std::size_t k = 0; k < m; ++k) {
    z[k] -= zMean + slope * (static_cast<double>(k) - kMean);
  }
}

}  // namespace

std::mutex& fftwPlannerMutex() {
  static std::mutex m;
  return m;
}

Periodogram::Periodogram(std::size_t length, double tukey_r, bool detrend, std::size_t fft_size)
    : length_(length), fft_size_(std::max(fft_size, length)), detrend_(detrend), window_(tukey(length, tukey_r)) {
  if (length < 2) throw std::invalid_argument("Periodogram: need at least 2 samples");
  if (fft_size_ > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw std::invalid_argument("Periodogram: record too long for one FFT");
  }
  double u = 0.0;
  for (double v : window_) u += v * v;
  u /= static_cast<double>(length);
  scale_ = 1.0 / (static_cast<double>(length) * u);
  plan_ = planCache().get(static_cast<int>(fft_size_));
  in_ = static_cast<double*>(fftw_malloc(sizeof(double) * fft_size_));
  out_ = fftw_malloc(sizeof(fftw_complex) * bins());
  if (!in_ || !out_) {
    fftw_free(in_);
    fftw_free(out_);
    throw std::bad_alloc();
  }
}

Periodogram::~Periodogram() {
  fftw_free(in_);
  fftw_free(out_);
}

void Periodogram::compute(std::span<const double> record, double dx, std::span<double> out) {
  if (record.size() != length_ || out.size() != bins()) {
    throw std::invalid_argument("Periodogram: record or output of the wrong length");
  }
  std::span<double> x(in_, fft_size_);
  std::copy(record.begin(), record.end(), x.begin());
  if (detrend_) detrendLine(x.first(length_));
  for (std::size_t k = 0; k < length_; ++k) x[k] *= window_[k];
  std::fill(x.begin() + static_cast<std::ptrdiff_t>(length_), x.end(), 0.0);
  auto* spectrum = static_cast<fftw_complex*>(out_);
  fftw_execute_dft_r2c(static_cast<fftw_plan>(plan_), in_, spectrum);
  const std::size_t n = bins();
  for (std::size_t k = 0; k < n; ++k) {
    const double re = spectrum[k][0], im = spectrum[k][1];
    const bool single = k == 0 || (fft_size_ % 2 == 0 && k == n - 1);
    out[k] = (single ? 1.0 : 2.0) * (re * re + im * im) * scale_ * dx;
  }
}

Psd displacementPsd(std::span<const double> z, double dx_m, const PsdOptions& options) {
  if (!(dx_m > 0.0)) throw std::invalid_argument("displacementPsd: dx must be > 0");
  if (z.size() < 2) throw std::invalid_argument("displacementPsd: need at least 2 samples");
  const std::size_t seg =
      options.segment == 0 ? z.size() : std::min(options.segment, z.size());
  const std::size_t hop = options.segment == 0 ? seg : std::max<std::size_t>(1, seg / 2);
  Periodogram periodogram(seg, options.tukey_r, options.detrend, options.fft_size);
  const std::size_t bins = periodogram.bins();

  Psd psd;
  psd.dn_cpm = 1.0 / (static_cast<double>(periodogram.fft_size()) * dx_m);
  psd.n_resolved_cpm = 1.0 / (static_cast<double>(seg) * dx_m);
  psd.n_cpm.resize(bins);
  psd.gd_m3.assign(bins, 0.0);
  for (std::size_t k = 0; k < bins; ++k) psd.n_cpm[k] = static_cast<double>(k) * psd.dn_cpm;
  std::vector<double> one(bins);
  for (std::size_t start = 0; start + seg <= z.size(); start += hop) {
    periodogram.compute(z.subspan(start, seg), dx_m, one);
    for (std::size_t k = 0; k < bins; ++k) psd.gd_m3[k] += one[k];
    ++psd.segments;
  }
  for (double& g : psd.gd_m3) g /= static_cast<double>(psd.segments);
  return psd;
}

const std::array<OctaveBand, kOctaveCount>& octaveBands() {
  static const std::array<OctaveBand, kOctaveCount> bands = [] {
    std::array<OctaveBand, kOctaveCount> b{};
    for (std::size_t i = 0; i < kOctaveCount; ++i) {
      const int e = static_cast<int>(i) - 7;  // Table 3.3: EXP = -7 .. 2
      const double nc = std::ldexp(1.0, e);
      b[i] = {e, nc, nc / std::numbers::sqrt2, nc * std::numbers::sqrt2};
    }
    return b;
  }();
  return bands;
}

double classOctavePsd_m3(RoadClass c, std::size_t band) {
  return classPsd_m3(c, octaveBands().at(band).n_c_cpm);
}

OctavePsd smoothOctaves(const Psd& psd, const OctaveOptions& options) {
  // k = 0 is the mean, never used; zero-padded bins below the resolved frequency neither.
  std::size_t first = 1;
  while (first < psd.n_cpm.size() && psd.n_cpm[first] < psd.n_resolved_cpm * (1.0 - 1e-12)) ++first;
  first = std::min(first, psd.n_cpm.size());
  return smoothOctavePoints(std::span(psd.n_cpm).subspan(first), std::span(psd.gd_m3).subspan(first), options);
}

OctavePsd smoothOctavePoints(std::span<const double> n_cpm, std::span<const double> gd_m3,
                             const OctaveOptions& options) {
  OctavePsd result;
  const auto& bands = octaveBands();
  const std::size_t points = std::min(n_cpm.size(), gd_m3.size());
  double fitSum = 0.0;
  for (std::size_t b = 0; b < kOctaveCount; ++b) {
    const OctaveBand& band = bands[b];
    result.n_c_cpm[b] = band.n_c_cpm;
    double wsum = 0.0, gsum = 0.0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < points; ++k) {
      const double n = n_cpm[k];
      if (!(n >= band.n_lo_cpm && n < band.n_hi_cpm) || !std::isfinite(gd_m3[k])) continue;
      // normalised Gaussian weight around n_c (section 3.5.5)
      const double t = std::log2(n / band.n_c_cpm) / options.sigma_octaves;
      const double wk = std::exp(-0.5 * t * t);
      wsum += wk;
      gsum += wk * gd_m3[k] * (options.slope_compensation ? std::pow(n / band.n_c_cpm, kWaviness) : 1.0);
      ++count;
    }
    result.gd_m3[b] = wsum > 0.0 ? gsum / wsum : kNaN;
    result.used[b] = wsum > 0.0 && result.gd_m3[b] > 0.0 && count >= options.min_points_per_band &&
                     band.n_c_cpm >= options.n_min_cpm && band.n_c_cpm <= options.n_max_cpm;
    if (!result.used[b]) continue;
    ++result.bands_used;
    // eq. 3.12 with w = 2: log G_d(n0) = log G_d(n) + w log(n / n0)
    fitSum += std::log(result.gd_m3[b]) + kWaviness * std::log(band.n_c_cpm / kN0_cpm);
    for (RoadClass c : kAllRoadClasses) {  // eq. 3.33
      result.distance[index(c)] +=
          std::abs(std::log10(result.gd_m3[b]) - std::log10(classOctavePsd_m3(c, b)));
    }
  }
  if (result.bands_used == 0) {
    result.gd_n0_m3 = kNaN;
    result.distance.fill(kNaN);
    return result;
  }
  result.gd_n0_m3 = std::exp(fitSum / static_cast<double>(result.bands_used));
  result.class_by_gd_n0 = classify(result.gd_n0_m3);
  std::size_t best = 0;
  for (std::size_t c = 1; c < kRoadClassCount; ++c) {
    if (result.distance[c] < result.distance[best]) best = c;
  }
  result.class_by_octaves = static_cast<RoadClass>(best);
  return result;
}

OctavePsd estimatePsd(std::span<const double> z, double dx_m, const PsdOptions& psd,
                      const OctaveOptions& octaves) {
  return smoothOctaves(displacementPsd(z, dx_m, psd), octaves);
}

}  // namespace ridescope::road
