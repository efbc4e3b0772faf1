#pragma once
// Rides for the widget tests, built from closed-form signals so every expected value is
// known without running the code under test.

#include "ridescope/engine/ride.h"

#include <QLocale>
#include <QString>

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace ridescope::test {

// Samples t_k = k * dt, k = 0 … n-1.
inline TimeBase timeBase(std::size_t n, double dt) {
  auto t = std::make_shared<SampleVector>(n);
  for (std::size_t k = 0; k < n; ++k) (*t)[k] = static_cast<double>(k) * dt;
  return t;
}

inline Channel channel(const std::string& name, const std::string& unit, const TimeBase& t,
                       const std::function<double(double)>& f, ChannelGroup group = ChannelGroup::Extra,
                       Interpolation interpolation = Interpolation::Linear) {
  SampleVector values(t->size());
  for (std::size_t k = 0; k < values.size(); ++k) values[k] = f((*t)[k]);
  return Channel(name, unit, t, std::move(values), group, interpolation);
}

// 0 … 20 s at 100 Hz: v = 10 m/s, ramp = 2 t [m], ramp3 = 3 t [m], ax = sin(t) [m/s²],
// true_slope = 0.01 rad (ground truth), gear = 1 + floor(t / 5) (steps).
inline std::shared_ptr<Ride> basicRide() {
  auto ride = std::make_shared<Ride>();
  const TimeBase t = timeBase(2001, 0.01);
  ride->addChannel(channel("v", "m/s", t, [](double) { return 10.0; }, ChannelGroup::Onboard));
  ride->addChannel(channel("ax", "m/s²", t, [](double s) { return std::sin(s); }, ChannelGroup::Onboard));
  ride->addChannel(channel("gear", "-", t, [](double s) { return 1.0 + std::floor(s / 5.0); }, ChannelGroup::Onboard,
                           Interpolation::Step));
  ride->addChannel(channel("true_slope", "rad", t, [](double) { return 0.01; }, ChannelGroup::Truth));
  ride->addChannel(channel("ramp", "m", t, [](double s) { return 2.0 * s; }));
  ride->addChannel(channel("ramp3", "m", t, [](double s) { return 3.0 * s; }));
  return ride;
}

// The number in a cursor text "name  12.35 unit" (C locale).
inline double numberIn(const QString& text) {
  const QStringList parts = text.split(QStringLiteral("  "));
  if (parts.size() < 2) return std::nan("");
  bool ok = false;
  const double value = QLocale::c().toDouble(parts.at(1).section(u' ', 0, 0), &ok);
  return ok ? value : std::nan("");
}

}  // namespace ridescope::test
