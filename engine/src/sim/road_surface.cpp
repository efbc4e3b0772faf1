#include "ridescope/engine/sim/road_surface.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>
#include <utility>

namespace ridescope::sim {

namespace {

constexpr double kPi = std::numbers::pi;

[[noreturn]] void fail(std::string key, std::string problem) {
  throw ScenarioError(ScenarioFault{std::move(key), std::move(problem)});
}
std::string obstacleKey(std::size_t k, const char* field) {
  return "obstacles[" + std::to_string(k) + "]." + field;
}

// A measured profile, detrended between its end points and repeated with its length.
class PeriodicProfile {
 public:
  PeriodicProfile(const MeasuredProfile& m, std::size_t segment) {
    const std::string key = "segments[" + std::to_string(segment) + "].road_profile";
    if (m.x_m.size() < 2 || m.x_m.size() != m.z_m.size()) {
      fail(key, "needs at least two (x, z) points");
    }
    for (std::size_t i = 0; i < m.x_m.size(); ++i) {
      if (!std::isfinite(m.x_m[i]) || !std::isfinite(m.z_m[i])) fail(key, "not a number");
      if (i > 0 && !(m.x_m[i] > m.x_m[i - 1])) fail(key, "x must increase strictly");
    }
    x0_ = m.x_m.front();
    period_ = m.x_m.back() - x0_;
    x_ = m.x_m;
    z_.resize(m.z_m.size());
    const double z0 = m.z_m.front();
    const double dz = m.z_m.back() - z0;
    for (std::size_t i = 0; i < z_.size(); ++i) {
      z_[i] = m.z_m[i] - (z0 + dz * (x_[i] - x0_) / period_);
    }
    const double mean = std::accumulate(z_.begin(), z_.end(), 0.0) / static_cast<double>(z_.size());
    for (double& z : z_) z -= mean;
  }
  double operator()(double local_m) const {
    double u = std::fmod(local_m, period_);
    if (u < 0.0) u += period_;
    const double x = x0_ + u;
    auto it = std::upper_bound(x_.begin(), x_.end(), x);
    std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - x_.begin()), 1,
                                            x_.size() - 1);
    const double t = (x - x_[k - 1]) / (x_[k] - x_[k - 1]);
    return z_[k - 1] + t * (z_[k] - z_[k - 1]);
  }

 private:
  double x0_ = 0.0, period_ = 1.0;
  std::vector<double> x_, z_;
};

double interpolate(const std::vector<double>& u, const std::vector<double>& z, double x) {
  if (x <= u.front()) return z.front();
  if (x >= u.back()) return z.back();
  auto it = std::upper_bound(u.begin(), u.end(), x);
  const auto k = static_cast<std::size_t>(it - u.begin());
  const double t = (x - u[k - 1]) / (u[k] - u[k - 1]);
  return z[k - 1] + t * (z[k] - z[k - 1]);
}

}  // namespace

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

RoadSurface RoadSurface::build(const Scenario& scenario, const Route& route,
                               const RoadSurfaceOptions& options) {
  RoadSurface r;
  r.length_m_ = route.length_m();
  r.dx_m_ = options.dx_m;
  const double dx = options.dx_m;
  const std::size_t n_seg = scenario.segments.size();
  // The scenario's band end, at the default's spacing Δn, unless it is the options' own.
  const road::GeneratorOptions generator = scenario.road_max_cpm == options.generator.n_max_cpm
                                               ? options.generator
                                               : road::optionsUpTo(scenario.road_max_cpm);

  for (std::size_t i = 0; i < n_seg; ++i) {
    r.segments_.push_back(SegmentInfo{route.segmentStart_m(i), route.segmentEnd_m(i), 0.0, 0.0,
                                      scenario.segments[i].road_class});
    r.segment_start_m_.push_back(route.segmentStart_m(i));
  }
  for (std::size_t i = 0; i + 1 < n_seg; ++i) {
    const double la = r.segments_[i].end_m - r.segments_[i].start_m;
    const double lb = r.segments_[i + 1].end_m - r.segments_[i + 1].start_m;
    const double w = std::min(options.crossfade_m, 0.25 * std::min(la, lb));
    r.segments_[i].w_out_m = w;
    r.segments_[i + 1].w_in_m = w;
  }

  // The profile grid, segment by segment, each windowed into its neighbours.
  const auto n = static_cast<std::size_t>(std::floor(r.length_m_ / dx)) + 2;
  r.z_.assign(n, 0.0);
  std::vector<double> buf;
  for (std::size_t i = 0; i < n_seg; ++i) {
    const SegmentInfo& g = r.segments_[i];
    const double lo = g.start_m - 0.5 * g.w_in_m;
    const double hi = g.end_m + 0.5 * g.w_out_m;
    const auto ka = static_cast<std::size_t>(std::max(0.0, std::ceil(lo / dx - 1e-9)));
    const auto kb = std::min(n - 1, static_cast<std::size_t>(std::floor(hi / dx + 1e-9)));
    // The last segment also covers the grid's extra point past the end.
    const std::size_t last = (i + 1 == n_seg) ? n - 1 : kb;
    if (last < ka) continue;
    buf.assign(last - ka + 1, 0.0);
    const SegmentSpec& spec = scenario.segments[i];
    if (spec.road_profile) {
      const PeriodicProfile prof(*spec.road_profile, i);
      for (std::size_t k = 0; k < buf.size(); ++k) {
        buf[k] = prof(static_cast<double>(ka + k) * dx - g.start_m);
      }
    } else {
      const std::uint64_t seed =
          splitmix64(scenario.seed + (static_cast<std::uint64_t>(i) + 1) * 0x9E3779B97F4A7C15ull);
      const road::ProfileGenerator gen(spec.road_class, seed, generator);
      gen.sample(static_cast<double>(ka) * dx, dx, buf);  // eq. 3.13
    }
    for (std::size_t k = 0; k < buf.size(); ++k) {
      const double s = static_cast<double>(ka + k) * dx;
      double w = 1.0;
      if (g.w_in_m > 0.0 && s < g.start_m + 0.5 * g.w_in_m) {
        const double u = std::clamp((s - lo) / g.w_in_m, 0.0, 1.0);
        w = std::sin(0.5 * kPi * u);
      } else if (g.w_out_m > 0.0 && s > g.end_m - 0.5 * g.w_out_m) {
        const double u = std::clamp((s - (g.end_m - 0.5 * g.w_out_m)) / g.w_out_m, 0.0, 1.0);
        w = std::cos(0.5 * kPi * u);
      }
      r.z_[ka + k] += w * buf[k];
    }
  }

  // Obstacles, sorted by their start.
  std::vector<std::size_t> order(scenario.obstacles.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return scenario.obstacles[a].at_m < scenario.obstacles[b].at_m;
  });
  double offset = 0.0;
  for (std::size_t k : order) {
    const ObstacleSpec& o = scenario.obstacles[k];
    const double h = o.height_m;
    const double len = o.length_m;
    if (!std::isfinite(h) || !std::isfinite(len)) fail(obstacleKey(k, "height_m"), "not a number");
    Shape sh;
    auto add = [&sh](double u, double z) {
      sh.u_m.push_back(u);
      sh.z_m.push_back(z);
    };
    bool persistent = false;
    switch (o.type) {
      case ObstacleType::Pothole: {
        if (!(h > 0.0)) fail(obstacleKey(k, "height_m"), "a pothole needs a depth > 0");
        if (!(len > 0.0)) fail(obstacleKey(k, "length_m"), "a pothole needs a length > 0");
        const double e = std::min(0.05, 0.25 * len);
        add(0.0, 0.0), add(e, -h), add(len - e, -h), add(len, 0.0);
        break;
      }
      case ObstacleType::Kerb: {
        if (!(h > 0.0)) fail(obstacleKey(k, "height_m"), "a kerb needs a height > 0");
        if (!(len >= 0.0)) fail(obstacleKey(k, "length_m"), "must be >= 0");
        constexpr double ramp = 0.015;
        add(0.0, 0.0), add(ramp, h);
        if (len > 0.0) {
          add(ramp + len, h), add(2.0 * ramp + len, 0.0);
        } else {
          persistent = true;
        }
        break;
      }
      case ObstacleType::SpeedTable: {
        if (!(h > 0.0)) fail(obstacleKey(k, "height_m"), "a speed table needs a height > 0");
        if (!(len >= 0.0)) fail(obstacleKey(k, "length_m"), "must be >= 0");
        const double ramp = 5.0 * h;  // 1:5
        add(0.0, 0.0), add(ramp, h), add(ramp + len, h), add(2.0 * ramp + len, 0.0);
        break;
      }
      case ObstacleType::RailCrossing: {
        if (!(h >= 0.0)) fail(obstacleKey(k, "height_m"), "a rail height must be >= 0");
        constexpr double head = 0.07, gauge = 1.435, gap = 0.065, gap_depth = 0.04;
        constexpr double bevel = 0.005, wall = 0.002;
        const double inner2 = head + gauge;  // inner face of the second rail
        add(0.0, 0.0), add(bevel, h), add(head, h);                 // rail 1 head
        add(head + wall, -gap_depth), add(head + gap - wall, -gap_depth), add(head + gap, 0.0);
        add(inner2 - gap, 0.0), add(inner2 - gap + wall, -gap_depth);  // flangeway 2
        add(inner2 - wall, -gap_depth), add(inner2, h);
        add(inner2 + head - bevel, h), add(inner2 + head, 0.0);     // rail 2 head
        break;
      }
    }
    ObstacleTruth t;
    t.index = k;
    t.type = o.type;
    t.start_s_m = o.at_m;
    t.end_s_m = o.at_m + sh.u_m.back();
    t.height_m = o.type == ObstacleType::Pothole ? -h : h;
    t.offset_after_m = persistent ? h : 0.0;
    if (!(o.at_m >= 0.0) || t.end_s_m > r.length_m_) {
      fail(obstacleKey(k, "at_m"), "the obstacle is not on the route");
    }
    if (!r.obstacles_.empty() && o.at_m < r.obstacles_.back().end_s_m) {
      fail(obstacleKey(k, "at_m"), "overlaps obstacles[" +
                                       std::to_string(r.obstacles_.back().index) + "]");
    }
    r.offset_before_m_.push_back(offset);
    offset += t.offset_after_m;
    r.obstacles_.push_back(t);
    r.shapes_.push_back(std::move(sh));
  }
  return r;
}

double RoadSurface::profile_m(double s_m) const {
  const double x = std::clamp(s_m, 0.0, length_m_) / dx_m_;
  const auto k = std::min(static_cast<std::size_t>(x), z_.size() - 2);
  const double t = x - static_cast<double>(k);
  return z_[k] + t * (z_[k + 1] - z_[k]);
}

double RoadSurface::obstacle_m(double s_m) const {
  auto it = std::upper_bound(obstacles_.begin(), obstacles_.end(), s_m,
                             [](double s, const ObstacleTruth& o) { return s < o.start_s_m; });
  if (it == obstacles_.begin()) return 0.0;
  const auto j = static_cast<std::size_t>(it - obstacles_.begin()) - 1;
  const Shape& sh = shapes_[j];
  const double u = s_m - obstacles_[j].start_s_m;
  return offset_before_m_[j] + interpolate(sh.u_m, sh.z_m, u);
}

std::optional<ObstacleTruth> RoadSurface::obstacleAt(double s_m) const {
  auto it = std::upper_bound(obstacles_.begin(), obstacles_.end(), s_m,
                             [](double s, const ObstacleTruth& o) { return s < o.start_s_m; });
  if (it == obstacles_.begin()) return std::nullopt;
  --it;
  if (s_m <= it->end_s_m) return *it;
  return std::nullopt;
}

ClassBlend RoadSurface::classBlend(double s_m) const {
  const double s = std::clamp(s_m, 0.0, length_m_);
  auto it = std::upper_bound(segment_start_m_.begin(), segment_start_m_.end(), s);
  const std::size_t i =
      it == segment_start_m_.begin() ? 0 : static_cast<std::size_t>(it - segment_start_m_.begin()) - 1;
  const SegmentInfo& g = segments_[i];
  ClassBlend b{g.road_class, g.road_class, 0.0};
  if (g.w_in_m > 0.0 && s < g.start_m + 0.5 * g.w_in_m) {
    b.from = segments_[i - 1].road_class;
    b.weight_to = std::clamp((s - (g.start_m - 0.5 * g.w_in_m)) / g.w_in_m, 0.0, 1.0);
  } else if (g.w_out_m > 0.0 && s > g.end_m - 0.5 * g.w_out_m) {
    b.to = segments_[i + 1].road_class;
    b.weight_to = std::clamp((s - (g.end_m - 0.5 * g.w_out_m)) / g.w_out_m, 0.0, 1.0);
  }
  return b;
}

road::RoadClass RoadSurface::roadClass(double s_m) const {
  const ClassBlend b = classBlend(s_m);
  return b.weight_to >= 0.5 ? b.to : b.from;
}

}  // namespace ridescope::sim
