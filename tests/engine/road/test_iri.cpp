// IRI (eq. 3.11, ASTM E1926): Sayers matrices against the published ones, closed-form
// sinusoid response, the IRI-from-PSD relation, and an independent RK4 integration.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "reference_json.h"
#include "ridescope/engine/road/iri.h"
#include "ridescope/engine/road/profile_generator.h"

namespace ridescope::road {
namespace {

using test::jsonNumber;
using test::jsonNumbers;
using test::readFile;
using test::sharedPath;

const std::string& referenceJson() {
  static const std::string json = readFile(sharedPath("reference/iri/iri_reference.json"));
  return json;
}

GoldenCar referenceCar() {
  const std::string& j = referenceJson();
  GoldenCar car;
  car.k1 = jsonNumber(j, "k1_tire_per_ms_1_per_s2");
  car.k2 = jsonNumber(j, "k2_suspension_per_ms_1_per_s2");
  car.c = jsonNumber(j, "c_damping_per_ms_1_per_s");
  car.mu = jsonNumber(j, "mu_unsprung_over_sprung");
  car.speed_m_per_s = jsonNumber(j, "speed_m_s");
  return car;
}

TEST(Iri, GoldenCarDefaultsAreTheReference) {
  const GoldenCar ref = referenceCar();
  const GoldenCar def;
  EXPECT_DOUBLE_EQ(def.k1, ref.k1);
  EXPECT_DOUBLE_EQ(def.k2, ref.k2);
  EXPECT_DOUBLE_EQ(def.c, ref.c);
  EXPECT_DOUBLE_EQ(def.mu, ref.mu);
  EXPECT_NEAR(def.speed_m_per_s, ref.speed_m_per_s, 1e-12);
  EXPECT_NEAR(jsonNumber(referenceJson(), "speed_km_h") / 3.6, def.speed_m_per_s, 1e-12);
}

TEST(Iri, SayersMatricesForQuarterMetreMatchReference) {
  const auto s = jsonNumbers(referenceJson(), "S", 16, "sayers_discrete_matrices_dx_0.25m");
  const auto p = jsonNumbers(referenceJson(), "p", 4, "sayers_discrete_matrices_dx_0.25m");
  const IriMatrices m = iriMatrices(0.25, referenceCar());
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      const double ref = s[static_cast<std::size_t>(4 * r + c)];
      EXPECT_NEAR(m.S(r, c), ref, 1e-6 * std::abs(ref)) << r << "," << c;
    }
  }
  // p relative to its largest element: p[0] = 0.005476107 is a small difference of large
  // terms and is quoted to about 5 significant digits (the exact value is 0.00547621,
  // confirmed below by a second route); the others agree element by element to 1e-6.
  const double pMax = 35.79262;
  for (std::size_t r = 0; r < 4; ++r) {
    EXPECT_NEAR(m.p(static_cast<int>(r)), p[r], 1e-6 * pMax) << r;
    if (r > 0) {
      EXPECT_NEAR(m.p(static_cast<int>(r)), p[r], 1e-6 * std::abs(p[r])) << r;
    }
  }
}

TEST(Iri, InputVectorEqualsVanLoanBlock) {
  // Van Loan: expm([[A, b], [0, 0]] dt) holds integral_0^dt expm(A s) ds b in its corner,
  // which is p without inverting A.
  const GoldenCar car = referenceCar();
  const double dt = 0.25 / car.speed_m_per_s;
  Eigen::Matrix<double, 5, 5> aug = Eigen::Matrix<double, 5, 5>::Zero();
  aug.topLeftCorner<4, 4>() = goldenCarA(car) * dt;
  aug.topRightCorner<4, 1>() = goldenCarB(car) * dt;
  // scaling and squaring with a Taylor series, independent of Eigen's MatrixFunctions
  const int squarings = 12;
  const Eigen::Matrix<double, 5, 5> x = aug / std::pow(2.0, squarings);
  Eigen::Matrix<double, 5, 5> term = Eigen::Matrix<double, 5, 5>::Identity();
  Eigen::Matrix<double, 5, 5> e = term;
  for (int n = 1; n < 20; ++n) {
    term = term * x / n;
    e += term;
  }
  for (int i = 0; i < squarings; ++i) e = e * e;
  const IriMatrices m = iriMatrices(0.25, car);
  for (int r = 0; r < 4; ++r) {
    EXPECT_NEAR(m.p(r), e(r, 4), 1e-10 * std::abs(e(r, 4))) << r;
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(m.S(r, c), e(r, c), 1e-10) << r << "," << c;
  }
}

// Relative displacement y = z_s - z_u per unit road displacement at angular frequency w,
// from (j w I - A) x = b z_r with the reference model's A and b.
std::complex<double> relativeResponse(double omega, const GoldenCar& car) {
  const Eigen::Matrix4cd a = goldenCarA(car).cast<std::complex<double>>();
  const Eigen::Vector4cd b = goldenCarB(car).cast<std::complex<double>>();
  const Eigen::Matrix4cd m =
      std::complex<double>(0.0, omega) * Eigen::Matrix4cd::Identity() - a;
  const Eigen::Vector4cd x = m.fullPivLu().solve(b);
  return x(0) - x(2);
}

TEST(Iri, SinusoidMatchesSteadyStateClosedForm) {
  // z = a sin(2 pi x / lambda): steady state y = |H_rel| a_eff sin(...), so
  // IRI = 1000 * mean|dy/dt| / v = 1000 (2/pi) |H_rel(w)| a_eff w / v, w = 2 pi v / lambda.
  // a_eff includes the 250 mm moving average: over k samples of spacing dx it scales a
  // sampled sinusoid by sin(pi k dx / lambda) / (k sin(pi dx / lambda)).
  const GoldenCar car = referenceCar();
  const double dx = 0.05, a = 0.005, length = 2000.0;
  const std::size_t k = movingAverageSamples(dx);
  ASSERT_EQ(k, 5u);
  for (double lambda : {1.0, 1.7, 2.5, 5.0, 10.0, 30.0}) {
    std::vector<double> z(static_cast<std::size_t>(length / dx) + 1);
    for (std::size_t i = 0; i < z.size(); ++i) {
      z[i] = a * std::sin(2.0 * std::numbers::pi * static_cast<double>(i) * dx / lambda);
    }
    const double kk = static_cast<double>(k);
    const double aEff = a * std::sin(std::numbers::pi * kk * dx / lambda) /
                        (kk * std::sin(std::numbers::pi * dx / lambda));
    const double omega = 2.0 * std::numbers::pi * car.speed_m_per_s / lambda;
    const double expected = 1000.0 * (2.0 / std::numbers::pi) *
                            std::abs(relativeResponse(omega, car)) * aEff * omega /
                            car.speed_m_per_s;
    EXPECT_NEAR(iri_m_per_km(z, dx) / expected, 1.0, 0.02) << "lambda " << lambda;
  }
}

// IRI ~ 2.21 sqrt(Phi_h0 1e6) m/km for w = 2 (Kropac & Mucka, as in the reference file),
// Phi_h0 = G_d(n0) 2 pi n0^2 (the reference file's conversion to Omega0 = 1 rad/m).
// The relation is an empirical regression over a random process; a 2 km profile's IRI
// scatters by a few per cent and the generator's band stops at 2.83 cycles/m, so a 10 %
// band is the check (measured ratios 0.97 - 1.00). Table 3.1's IRI (lower class
// boundary) times sqrt 2 is the same figure, within 5 % of the formula: also checked.
class IriOfClass : public ::testing::TestWithParam<RoadClass> {};

TEST_P(IriOfClass, AgreesWithIriFromPsd) {
  const RoadClass c = GetParam();
  const double n0 = 0.1;
  const double phi = gdN0Mean_m3(c) * 2.0 * std::numbers::pi * n0 * n0;
  const double formula = 2.21 * std::sqrt(phi * 1e6);
  EXPECT_NEAR(iriAtClassMean_m_per_km(c) / formula, 1.0, 0.05);
  for (std::uint64_t s = 0; s < 3; ++s) {
    const auto z = generateProfile(c, 2000.0, 0.05, 500 + s + 10 * index(c));
    const double iri = iri_m_per_km(z, 0.05);
    EXPECT_NEAR(iri / formula, 1.0, 0.10) << "seed " << s;
    RecordProperty("iri_over_formula_seed_" + std::to_string(s), std::to_string(iri / formula));
  }
}

INSTANTIATE_TEST_SUITE_P(PavedAndUnpaved, IriOfClass,
                         ::testing::Values(RoadClass::A, RoadClass::B, RoadClass::C,
                                           RoadClass::D, RoadClass::E),
                         [](const auto& info) { return std::string(1, letter(info.param)); });

// The same IRI by integrating the quarter car in the time domain with RK4 over the
// piecewise-linear moving-averaged profile, |dy/dt| / v read at the same sample points.
double iriByRk4(const std::vector<double>& z, double dx, const GoldenCar& car,
                int substeps) {
  const std::size_t k = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(0.25 / dx)));
  std::vector<double> avg(z.size() - k + 1);
  for (std::size_t i = 0; i < avg.size(); ++i) {
    double s = 0;
    for (std::size_t j = 0; j < k; ++j) s += z[i + j];
    avg[i] = s / static_cast<double>(k);
  }
  const double v = car.speed_m_per_s;
  const double dt = dx / v;
  const auto deriv = [&](const Eigen::Vector4d& x, double zr) {
    Eigen::Vector4d d;
    d(0) = x(1);
    d(1) = -car.k2 * (x(0) - x(2)) - car.c * (x(1) - x(3));
    d(2) = x(3);
    d(3) = (car.k2 * (x(0) - x(2)) + car.c * (x(1) - x(3)) + car.k1 * (zr - x(2))) / car.mu;
    return d;
  };
  const std::size_t i11 = static_cast<std::size_t>(std::lround(11.0 / dx));
  const double s0 = (z[i11] - z[0]) / (static_cast<double>(i11) * dx);
  // at rest relative to a ramp of slope s0 through avg[0]
  Eigen::Vector4d x(avg[0], v * s0, avg[0], v * s0);
  double sum = 0.0;
  const double h = dt / substeps;
  for (std::size_t i = 0; i + 1 < avg.size(); ++i) {
    const auto road = [&](double tau) { return avg[i] + (avg[i + 1] - avg[i]) * tau / dt; };
    for (int m = 0; m < substeps; ++m) {
      const double t = m * h;
      const Eigen::Vector4d k1 = deriv(x, road(t));
      const Eigen::Vector4d k2 = deriv(x + 0.5 * h * k1, road(t + 0.5 * h));
      const Eigen::Vector4d k3 = deriv(x + 0.5 * h * k2, road(t + 0.5 * h));
      const Eigen::Vector4d k4 = deriv(x + h * k3, road(t + h));
      x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    sum += std::abs(x(1) - x(3)) / v;
  }
  return 1000.0 * sum / static_cast<double>(avg.size() - 1);
}

TEST(Iri, SampleProfileSayersEqualsRk4) {
  std::ifstream in(sharedPath("reference/iri/sroubek_sorel_profile_1.txt"));
  ASSERT_TRUE(in.good());
  std::vector<double> xs, z;
  double x = 0, e = 0;
  while (in >> x >> e) {
    xs.push_back(x);
    z.push_back(e);
  }
  ASSERT_EQ(z.size(), static_cast<std::size_t>(jsonNumber(referenceJson(), "n_points")));
  const double dx = jsonNumber(referenceJson(), "dx_m", "profile_1");
  EXPECT_NEAR(xs[1] - xs[0], dx, 1e-9);
  const double sayers = iri_m_per_km(z, dx);
  EXPECT_TRUE(std::isfinite(sayers));
  EXPECT_GT(sayers, 0.0);
  const double rk4 = iriByRk4(z, dx, referenceCar(), 20);
  EXPECT_NEAR(sayers / rk4, 1.0, 1e-6) << "Sayers " << sayers << " RK4 " << rk4;
  RecordProperty("iri_profile_1_m_per_km", std::to_string(sayers));
}

TEST(Iri, FineSampledProfileSayersEqualsRk4) {
  // dx = 0.05 m: the 250 mm moving average spans 5 samples
  const auto z = generateProfile(RoadClass::C, 300.0, 0.05, 8);
  const double sayers = iri_m_per_km(z, 0.05);
  const double rk4 = iriByRk4(z, 0.05, referenceCar(), 10);
  EXPECT_NEAR(sayers / rk4, 1.0, 1e-6);
}

TEST(Iri, FlatAndRampRoadsHaveZeroIri) {
  std::vector<double> flat(1000, 0.3), ramp(1000);
  for (std::size_t i = 0; i < ramp.size(); ++i) ramp[i] = 0.02 * 0.25 * static_cast<double>(i);
  EXPECT_NEAR(iri_m_per_km(flat, 0.25), 0.0, 1e-12);
  EXPECT_NEAR(iri_m_per_km(ramp, 0.25), 0.0, 1e-9);
  EXPECT_TRUE(std::isnan(iri_m_per_km(std::vector<double>{1.0}, 0.25)));
}

}  // namespace
}  // namespace ridescope::road
