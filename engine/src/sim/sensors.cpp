#include "ridescope/engine/sim/sensors.h"

#include "ridescope/engine/road/profile_generator.h"

#include <array>
#include <cmath>
#include <numbers>

namespace ridescope::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

constexpr std::array kSensors{
    //          channel      bias      noise     quantum   averaged
    SensorSpec{"ax", 0.05, 0.03, 0.0048, true},         // m/s²: 32 g over 16 bits
    SensorSpec{"ay", 0.05, 0.03, 0.0048, true},
    SensorSpec{"az", 0.05, 0.03, 0.0048, true},
    SensorSpec{"roll_rate", 0.2 * kDeg, 0.05 * kDeg, 0.01 * kDeg, true},  // rad/s
    SensorSpec{"pitch_rate", 0.2 * kDeg, 0.05 * kDeg, 0.01 * kDeg, true},
    SensorSpec{"yaw_rate", 0.2 * kDeg, 0.05 * kDeg, 0.01 * kDeg, true},
    SensorSpec{"roll", 0.0, 0.2 * kDeg, 0.1 * kDeg, false},  // banking angle of the ECU model
    SensorSpec{"omega_ft", 0.0, 0.01, 0.01, false},           // rad/s
    SensorSpec{"omega_rr", 0.0, 0.01, 0.01, false},
    SensorSpec{"v", 0.0, 0.005, 0.01, false},                  // m/s (ABS vehicle speed)
    SensorSpec{"s_ft", 0.0, 5e-5, 1e-4, false},                // m
    SensorSpec{"s_rr", 0.0, 5e-5, 1e-4, false},
    SensorSpec{"p_ft", 0.0, 500.0, 1000.0, false},             // Pa: 0.01 bar
    SensorSpec{"p_rr", 0.0, 500.0, 1000.0, false},
    SensorSpec{"Te", 0.0, 0.3, 0.5, false},                    // N m
    SensorSpec{"n_engine", 0.0, 2.0, 1.0, false},              // 1/min
};

}  // namespace

const SensorSpec* findSensor(std::string_view channel) {
  for (const SensorSpec& s : kSensors) {
    if (s.channel == channel) return &s;
  }
  return nullptr;
}

double GaussianSource::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // u1 in (0, 1] so that the logarithm is finite.
  const double u1 = 1.0 - road::uniform01(engine_());
  const double u2 = road::uniform01(engine_());
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * std::numbers::pi * u2);
  has_spare_ = true;
  return r * std::cos(2.0 * std::numbers::pi * u2);
}

Sensor::Sensor(const SensorSpec& spec, GaussianSource& random)
    : spec_(spec), random_(&random), bias_(spec.bias_std * random.next()) {}

double Sensor::read(double true_value) {
  const double measured = true_value + bias_ + spec_.noise_std * random_->next();
  return spec_.quantum > 0.0 ? spec_.quantum * std::round(measured / spec_.quantum) : measured;
}

}  // namespace ridescope::sim
