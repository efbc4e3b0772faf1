#include "ridescope/engine/loads/loads_chain.h"

namespace ridescope::loads {
namespace {

constexpr double kNominalRider_kg = 85.0;

RainflowCounter counterFor(std::size_t bins, double lower, double upper) {
  const BinGrid grid(bins, lower, upper);
  return RainflowCounter(grid, grid.width());  // hysteresis: one bin (section 2.4.3)
}

}  // namespace

LoadsChain::LoadsChain(const VehicleParameters& vehicle, double sample_rate_hz, const LoadsConfig& config)
    : config_(config),
      // The pitch on the springs is corrected for the vehicle with a rider of kNominalRider_kg:
      // the mass estimate is not known yet when the slope is needed (section 2.3.6 runs the
      // slope estimator first).
      slope_(withPitchCompliance(config.slope, vehicle, vehicle.vehicleMass_kg() + kNominalRider_kg)),
      driveline_(vehicle, config.driveline),
      mass_(vehicle, config.mass),
      forces_(vehicle, sample_rate_hz, config.preprocessing, config.forces),
      counters_{counterFor(config.bins, config.fx_lower_N, config.fx_upper_N),
                counterFor(config.bins, config.fx_lower_N, config.fx_upper_N),
                counterFor(config.bins, config.fyz_lower_N, config.fyz_upper_N),
                counterFor(config.bins, config.fyz_lower_N, config.fyz_upper_N)} {}

LoadsOutput LoadsChain::push(const LoadsInput& in) {
  LoadsOutput out;
  const OnboardSample& s = in.onboard;
  out.slope = slope_.step({in.dt_s, s.ax_mps2, s.v_mps, in.yaw_rate_radps, in.altitude_m});
  const DrivelineOutput traction =
      driveline_.step({in.dt_s, s.Te_Nm, s.gear, s.omega_rr_radps, in.engine_speed_rpm});
  MassInput m;
  m.dt_s = in.dt_s;
  m.traction_force_N = traction.traction_force_N;
  m.traction_valid = traction.engaged;
  m.v_mps = s.v_mps;
  m.vdot_mps2 = driveline_.vehicle_acceleration_mps2();
  m.slope_rad = out.slope.slope_rad;
  m.yaw_rate_radps = in.yaw_rate_radps;
  out.mass_kg = mass_.step(m);
  out.mass_variance_kg2 = mass_.mass_variance_kg2();
  out.mass_active = mass_.active();

  // The wheel forces of Figure 2.8 take the estimators' slope and mass of this instant.
  LoadsInput with = in;
  with.onboard.slope_rad = out.slope.slope_rad;
  with.onboard.mass_kg = out.mass_kg;
  if (!(with.onboard.engine_speed_rpm >= 0.0)) with.onboard.engine_speed_rpm = in.engine_speed_rpm;  // the clutch
  last_ = with;
  any_ = true;
  const WheelForces f = forces_.push(with.onboard);
  if (f.index >= 0) {
    count(f);
    out.forces = f;
  }
  return out;
}

std::vector<WheelForces> LoadsChain::finish() {
  std::vector<WheelForces> tail;
  if (any_) {
    for (int k = 0; k < delay_samples(); ++k) {
      const WheelForces f = forces_.push(last_.onboard);
      if (f.index < 0) continue;
      count(f);
      tail.push_back(f);
    }
  }
  for (RainflowCounter& c : counters_) {
    if (!c.finished()) c.finish();
  }
  return tail;
}

void LoadsChain::count(const WheelForces& f) {
  counters_[kFxFt].push(f.front.Fx_N);
  counters_[kFxRr].push(f.rear.Fx_N);
  counters_[kFyzFt].push(f.front.Fyz_N);
  counters_[kFyzRr].push(f.rear.Fyz_N);
}

FromToMatrix LoadsChain::matrix(LoadComponent c) const {
  FromToMatrix m = counters_[c].matrix();
  for (const Cycle& cycle : residueCycles(counters_[c].residue(), config_.residue)) m.add(cycle);
  return m;
}

double LoadsChain::pseudoDamage(LoadComponent c) const {
  return loads::pseudoDamage(matrix(c), config_.damage_exponent);
}

}  // namespace ridescope::loads
