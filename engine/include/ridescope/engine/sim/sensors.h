#pragma once
// The onboard sensors of the virtual motorcycle: what the CAN bus of channels.md carries,
// not the model's exact states. Each channel gets a constant bias drawn once per ride, white
// noise, and the quantisation of its message, all from one seeded generator so that the
// same seed gives the same ride bit for bit. The physics runs faster than the bus; a sensor
// reads the mean of the physics over its 10 ms frame (the anti-alias filter of an IMU), or
// the last value for signals that are sampled (wheel speeds, pressures, ECU signals).

#include <cstdint>
#include <random>
#include <string_view>

namespace ridescope::sim {

struct SensorSpec {
  std::string_view channel;  // canonical name (channels.md)
  double bias_std;           // standard deviation of the ride's constant bias
  double noise_std;          // white noise per sample
  double quantum;            // resolution of the CAN signal (0 = none)
  bool averaged;             // mean over the frame (IMU) or the value at the frame's end
};

// The sensor set of the reference motorcycle; documented values, typical of a 16-bit MEMS
// IMU (±16 g, ±300 °/s), an ABS with 48 teeth per wheel, a 0.1 mm suspension sensor and the
// ECU's torque and banking-angle signals.
const SensorSpec* findSensor(std::string_view channel);

// Normal variates from raw 64-bit draws (Box–Muller on road::uniform01), so that the
// sequence is the same on every platform, unlike std::normal_distribution.
class GaussianSource {
 public:
  explicit GaussianSource(std::uint64_t seed) : engine_(seed) {}
  double next();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// One sensor channel: bias fixed at construction, noise and quantisation per reading.
class Sensor {
 public:
  Sensor(const SensorSpec& spec, GaussianSource& random);
  double read(double true_value);
  bool averaged() const { return spec_.averaged; }

 private:
  SensorSpec spec_;
  GaussianSource* random_;
  double bias_;
};

}  // namespace ridescope::sim
