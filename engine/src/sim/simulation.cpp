#include "ridescope/engine/sim/simulation.h"

#include "ridescope/engine/sim/motorcycle.h"
#include "ridescope/engine/sim/rider.h"
#include "ridescope/engine/sim/road_surface.h"
#include "ridescope/engine/sim/sensors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <string_view>

namespace ridescope::sim {
namespace {

constexpr double kPhysicsRate_hz = 1000.0;  // 1 ms steps (motorcycle.h: RK4 stability)
constexpr double kStandAtEnd_s = 2.0;       // the ride's last samples stand still

// Special events of the truth (channels.md `true_event`), a rule on the simulated loads in
// place of the thesis' rider judgement (section 4.3): an obstacle crossing is
//   severe  when a suspension reaches its bump stop, or the front suspension runs into its
//           bump rubber (the last SimExtras::bump_length_m of its travel): the impact uses
//           up the front wheel's travel, the thesis' "near miss" (section 4.3.3);
//   mild    when the front tyre force peaks at kMildRatio times its static load or more,
//           or a tyre leaves the road;
//   none    otherwise (a service load).
// Not the tyre force alone for severe: on sharp 3–5 cm edges (rails, potholes) the stiff
// tyre peaks at 3–7 times the static load while the suspension barely moves, crossings
// the thesis' rider judged mild (Table 4.2: only the kerb severe). With this rule the
// simulated crossings of Table 4.2 are judged as the rider judged them: 46 mild, 6
// severe, the slowest kerb mild (docs/impacts.md).
constexpr double kMildRatio = 1.8;
constexpr double kBottomMargin_m = 0.002;  // travel this close to the end counts as the stop

// The event window: from the front wheel this far before the obstacle to the rear wheel
// this far after it.
constexpr double kEventLead_m = 0.5;
constexpr double kEventTrail_m = 1.0;

// GPS error: a first-order Gauss–Markov process per axis (typical of a consumer receiver).
constexpr double kGpsHorizontalStd_m = 1.0;
constexpr double kGpsVerticalStd_m = 2.0;
constexpr double kGpsCorrelation_s = 60.0;

enum Column : std::size_t {
  kV, kOmegaFt, kOmegaRr, kAx, kAy, kAz, kRollRate, kPitchRate, kYawRate, kRoll, kSFt, kSRr, kPFt, kPRr, kTe,
  kGear, kNEngine, kOnboardColumns
};
constexpr std::array<std::string_view, kOnboardColumns> kOnboardNames{
    "v", "omega_ft", "omega_rr", "ax", "ay", "az", "roll_rate", "pitch_rate", "yaw_rate", "roll", "s_ft", "s_rr",
    "p_ft", "p_rr", "Te", "gear", "n_engine"};
constexpr std::array<std::string_view, kOnboardColumns> kOnboardUnits{
    "m/s", "rad/s", "rad/s", "m/s²", "m/s²", "m/s²", "rad/s", "rad/s", "rad/s", "rad", "m", "m",
    "Pa", "Pa", "N m", "-", "1/min"};

enum TruthColumn : std::size_t {
  kTrueSlope, kTrueMass, kTrueClass, kTrueZr, kTrueCurve, kTrueEvent, kTrueFxFt, kTrueFxRr, kTrueFyFt, kTrueFyRr,
  kTrueFzFt, kTrueFzRr, kTruthColumns
};
constexpr std::array<std::string_view, kTruthColumns> kTruthNames{
    "true_slope", "true_mass", "true_road_class", "true_zr", "true_curve_id", "true_event",
    "true_Fx_ft", "true_Fx_rr", "true_Fy_ft", "true_Fy_rr", "true_Fz_ft", "true_Fz_rr"};
constexpr std::array<std::string_view, kTruthColumns> kTruthUnits{
    "rad", "kg", "-", "m", "-", "-", "N", "N", "N", "N", "N", "N"};

// A crossing in progress: the loads seen while the obstacle is under a wheel.
struct Crossing {
  ObstacleTruth obstacle;
  TruthEvent event;
  double from_s_m = 0.0;  // front wheel position where the window opens
  double to_s_m = 0.0;    // and where it closes (rear wheel past the end)
};

class GaussMarkov {
 public:
  GaussMarkov(double std_m, double tau_s, double dt_s)
      : a_(std::exp(-dt_s / tau_s)), b_(std_m * std::sqrt(1.0 - a_ * a_)) {}
  double next(GaussianSource& g) { return x_ = a_ * x_ + b_ * g.next(); }
  void start(double std_m, GaussianSource& g) { x_ = std_m * g.next(); }

 private:
  double a_, b_;
  double x_ = 0.0;
};

// Vehicle-plane gravity test for traction: on grade g the rear tyre must carry
// m g sin α with a normal load of about m g (cos α (p − b) / p + sin α h / p).
void checkTraction(const Scenario& scenario, const VehicleParameters& vehicle, double mu) {
  const double p = vehicle.wheelbase_m;
  const double b = vehicle.cog_to_rear_axle_m;
  const double h = vehicle.cog_height_m;
  for (std::size_t i = 0; i < scenario.segments.size(); ++i) {
    const double alpha = std::atan(scenario.segments[i].slope);
    const double uphill = std::abs(alpha);
    // Uphill the rear wheel drives; downhill both brake, the front more loaded.
    const double need = std::sin(uphill);
    const double have = mu * (std::cos(uphill) * (p - b) / p + std::sin(uphill) * h / p);
    if (alpha > 0.0 && need > have) {
      throw ScenarioError({"segments[" + std::to_string(i) + "].slope_pct",
                           "the rear tyre cannot climb this grade (friction " + std::to_string(mu) + ")"});
    }
    if (alpha < 0.0 && std::sin(uphill) > mu * std::cos(uphill)) {
      throw ScenarioError({"segments[" + std::to_string(i) + "].slope_pct",
                           "the tyres cannot hold the vehicle on this descent"});
    }
  }
}

}  // namespace

SimulationResult simulate(const Scenario& scenario, const VehicleParameters& vehicle,
                          const SimulationProgress& progress) {
  if (auto fault = checkVehicle(vehicle)) throw ScenarioError({"vehicle", fault->key + ": " + fault->problem});
  if (!(scenario.sample_rate_hz >= 10.0 && scenario.sample_rate_hz <= kPhysicsRate_hz)) {
    throw ScenarioError({"sample_rate_hz", "must lie between 10 and 1000 Hz"});
  }
  const auto steps_per_frame = static_cast<int>(std::lround(kPhysicsRate_hz / scenario.sample_rate_hz));
  if (std::abs(steps_per_frame * scenario.sample_rate_hz - kPhysicsRate_hz) > 1e-6) {
    throw ScenarioError({"sample_rate_hz", "must divide 1000 Hz (100, 200, 250, 500 …)"});
  }
  const double frame_dt = 1.0 / scenario.sample_rate_hz;
  const double dt = frame_dt / steps_per_frame;
  const auto frames_per_fix = std::max(1L, std::lround(scenario.sample_rate_hz / scenario.gps_rate_hz));

  const SimExtras extras;
  checkTraction(scenario, vehicle, extras.friction_mu);
  const Route route = Route::build(scenario);
  const RoadSurface surface = RoadSurface::build(scenario, route);
  const SpeedPlan plan = SpeedPlan::build(scenario, route);
  Rider rider(scenario, route, plan);
  Motorcycle bike(vehicle, scenario.load.total_kg(), extras);
  LongitudinalController controller(vehicle, bike.totalMass_kg());

  GaussianSource noise(scenario.seed ^ 0x53454e534f525321ULL);
  std::vector<Sensor> sensors;
  for (std::string_view name : kOnboardNames) {
    const SensorSpec* spec = findSensor(name);
    sensors.emplace_back(spec ? *spec : SensorSpec{name, 0.0, 0.0, 0.0, false}, noise);
  }
  std::array<GaussMarkov, 3> gps_error{GaussMarkov(kGpsHorizontalStd_m, kGpsCorrelation_s, frame_dt * frames_per_fix),
                                       GaussMarkov(kGpsHorizontalStd_m, kGpsCorrelation_s, frame_dt * frames_per_fix),
                                       GaussMarkov(kGpsVerticalStd_m, kGpsCorrelation_s, frame_dt * frames_per_fix)};
  gps_error[0].start(kGpsHorizontalStd_m, noise);
  gps_error[1].start(kGpsHorizontalStd_m, noise);
  gps_error[2].start(kGpsVerticalStd_m, noise);

  const double p = vehicle.wheelbase_m;
  auto inputsAt = [&](double s, double roll, double roll_rate, const ControlCommand& c) {
    MotorcycleInputs in;
    in.engine_torque_Nm = c.engine_torque_Nm;
    in.gear = c.gear;
    in.brake_pressure_ft_Pa = c.brake_pressure_ft_Pa;
    in.brake_pressure_rr_Pa = c.brake_pressure_rr_Pa;
    in.slope_rad = route.slope_rad(s);
    // The tyre's envelope wants the road ahead of each contact point (motorcycle.h).
    const double ahead = bike.roadLookahead_m();
    in.road_ft_m = surface.elevation_m(std::min(s + ahead, route.length_m()));
    in.road_rr_m = surface.elevation_m(std::clamp(s - p + ahead, 0.0, route.length_m()));
    in.roll_rad = roll;
    in.roll_rate_radps = roll_rate;
    return in;
  };
  ControlCommand command;
  command.gear = 1;
  controller.reset(0.0);
  bike.settle(inputsAt(0.0, 0.0, 0.0, command));
  const MotorcycleOutputs at_rest = bike.outputs();
  const double front_share = at_rest.Fz_ft_N / (at_rest.Fz_ft_N + at_rest.Fz_rr_N);

  // Recording.
  SimulationResult result;
  auto time = std::make_shared<SampleVector>();
  std::array<SampleVector, kOnboardColumns> onboard;
  std::array<SampleVector, kTruthColumns> truth;
  const double expected_frames = 1.2 * scenario.sample_rate_hz * (route.length_m() / 8.0);
  time->reserve(static_cast<std::size_t>(expected_frames));

  std::array<double, kOnboardColumns> frame_sum{};
  std::optional<Crossing> crossing;
  std::size_t next_obstacle = 0;
  const auto& obstacles = surface.obstacles();
  bool held_before = false;
  bool done = false;
  double finished_for_s = 0.0;

  std::size_t frame = 0;
  const double max_time_s = 48.0 * 3600.0;
  double t = 0.0;
  for (;;) {
    for (int k = 0; k < steps_per_frame; ++k) {
      const MotorcycleState& st = bike.state();
      const RiderCommand rc = rider.step(dt, st.s_m, st.v_mps);
      if (rc.holding && !held_before && rc.stop && scenario.stops[*rc.stop].load_after) {
        // The load changes while the vehicle stands (a passenger gets on).
        bike.setLoad(scenario.stops[*rc.stop].load_after->total_kg());
        controller.setMass(bike.totalMass_kg());
      }
      held_before = rc.holding;
      command = controller.update(dt, rc.accel_mps2, st.v_mps, route.slope_rad(st.s_m));
      bike.step(dt, inputsAt(st.s_m, rc.roll_rad, rc.roll_rate_radps, command));
      t += dt;

      const MotorcycleOutputs out = bike.outputs();
      const double kappa = route.curvature_per_m(out.s_m);
      const double yaw = out.v_mps * kappa;  // ψ̇ of the path
      const double phi = rider.roll_rad();
      frame_sum[kAx] += out.ax_mps2;
      frame_sum[kAy] += out.v_mps * yaw * std::cos(phi) - Motorcycle::kGravity * std::cos(route.slope_rad(out.s_m)) * std::sin(phi);
      frame_sum[kAz] += out.az_mps2;
      frame_sum[kRollRate] += rider.rollRate_radps();
      frame_sum[kPitchRate] += out.pitch_rate_radps + yaw * std::sin(phi);
      frame_sum[kYawRate] += yaw * std::cos(phi);

      // Special events: open a window before each obstacle, close it behind the rear wheel.
      if (!crossing && next_obstacle < obstacles.size() &&
          out.s_m >= obstacles[next_obstacle].start_s_m - kEventLead_m) {
        Crossing c;
        c.obstacle = obstacles[next_obstacle];
        c.event.obstacle = c.obstacle.type;
        c.event.obstacle_index = c.obstacle.index;
        c.event.t_start_s = t;
        c.from_s_m = c.obstacle.start_s_m - kEventLead_m;
        c.to_s_m = c.obstacle.end_s_m + p + kEventTrail_m;
        crossing = c;
        ++next_obstacle;
      }
      if (crossing) {
        TruthEvent& e = crossing->event;
        const double ratio = out.Fz_ft_N / (front_share * bike.totalMass_kg() * Motorcycle::kGravity);
        if (ratio > e.peak_force_ratio) e.peak_force_ratio = ratio, e.t_peak_s = t;
        e.bottomed_out = e.bottomed_out || out.travel_ft_m >= extras.travel_max_ft_m - kBottomMargin_m ||
                         out.travel_rr_m >= extras.travel_max_rr_m - kBottomMargin_m;
        e.lifted_off = e.lifted_off || out.Fz_ft_N <= 0.0 || out.Fz_rr_N <= 0.0;
        e.travel_ft_max_m = std::max(e.travel_ft_max_m, out.travel_ft_m);
        if (out.s_m >= crossing->to_s_m) {
          e.t_end_s = t;
          const bool front_rubber = e.travel_ft_max_m >= extras.travel_max_ft_m - extras.bump_length_m;
          e.label = (e.bottomed_out || front_rubber) ? "severe"
                    : (e.peak_force_ratio >= kMildRatio || e.lifted_off)   ? "mild"
                                                                          : "none";
          result.events.push_back(e);
          crossing.reset();
        }
      }
      // At the end the rider holds the brakes until the motorcycle stands.
      if (rc.finished && (finished_for_s += dt) > kStandAtEnd_s) {
        done = true;
        break;
      }
    }

    // One frame of the bus.
    const MotorcycleOutputs out = bike.outputs();
    const double s = out.s_m;
    time->push_back(static_cast<double>(frame) * frame_dt);
    std::array<double, kOnboardColumns> value{};
    value[kV] = out.omega_ft_radps * vehicle.wheel_radius_front_m;  // the ABS' speed
    value[kOmegaFt] = out.omega_ft_radps;
    value[kOmegaRr] = out.omega_rr_radps;
    for (Column c : {kAx, kAy, kAz, kRollRate, kPitchRate, kYawRate}) value[c] = frame_sum[c] / steps_per_frame;
    value[kRoll] = rider.roll_rad();
    value[kSFt] = out.s_ft_m;
    value[kSRr] = out.s_rr_m;
    value[kPFt] = command.brake_pressure_ft_Pa;
    value[kPRr] = command.brake_pressure_rr_Pa;
    value[kTe] = command.engine_torque_Nm;
    value[kGear] = command.gear;
    value[kNEngine] = out.n_engine_rpm;
    for (std::size_t c = 0; c < kOnboardColumns; ++c) {
      onboard[c].push_back(c == kGear ? value[c] : sensors[c].read(value[c]));
    }
    frame_sum.fill(0.0);

    const RoutePoint rp = route.at(s);
    truth[kTrueSlope].push_back(rp.slope_rad);
    truth[kTrueMass].push_back(vehicle.vehicleMass_kg() + bike.load_kg());
    truth[kTrueClass].push_back(static_cast<double>(surface.roadClass(s)));
    truth[kTrueZr].push_back(surface.elevation_m(s));
    truth[kTrueCurve].push_back(rp.curve_id);
    truth[kTrueEvent].push_back(0.0);  // labelled below, once each crossing is judged
    truth[kTrueFxFt].push_back(out.Fx_ft_N);
    truth[kTrueFxRr].push_back(out.Fx_rr_N);
    truth[kTrueFyFt].push_back(out.Fy_ft_N);
    truth[kTrueFyRr].push_back(out.Fy_rr_N);
    truth[kTrueFzFt].push_back(out.Fz_ft_N);
    truth[kTrueFzRr].push_back(out.Fz_rr_N);

    if (frame % static_cast<std::size_t>(frames_per_fix) == 0) {
      result.gps_sample.push_back(frame);
      result.gps_east_m.push_back(rp.x_m + gps_error[0].next(noise));
      result.gps_north_m.push_back(rp.y_m + gps_error[1].next(noise));
      result.gps_up_m.push_back(rp.altitude_m - scenario.start.alt_m + gps_error[2].next(noise));
    }
    ++frame;
    if (!std::isfinite(s) || !std::isfinite(out.Fz_ft_N)) throw std::runtime_error("the simulation diverged");
    if (frame % 1000 == 0 && progress && !progress(std::min(1.0, s / route.length_m()))) throw SimulationCanceled();
    // The ride ends when the rider has stopped at the route's end (rider.h).
    if (done) break;
    if (t > max_time_s) throw ScenarioError({"segments", "the ride does not reach the end of the route"});
  }

  // Label the samples of each judged crossing with its class.
  const std::vector<std::string> event_labels{"none", "mild", "severe"};
  for (const TruthEvent& e : result.events) {
    const double code = e.label == "severe" ? 2.0 : e.label == "mild" ? 1.0 : 0.0;
    const auto first = static_cast<std::size_t>(std::ceil(e.t_start_s / frame_dt));
    const auto last = std::min(time->size(), static_cast<std::size_t>(std::floor(e.t_end_s / frame_dt)) + 1);
    for (std::size_t k = first; k < last; ++k) truth[kTrueEvent][k] = code;
  }

  const TimeBase base = std::move(time);
  for (std::size_t c = 0; c < kOnboardColumns; ++c) {
    result.ride.addChannel(Channel(std::string(kOnboardNames[c]), std::string(kOnboardUnits[c]), base,
                                   std::move(onboard[c]), ChannelGroup::Onboard,
                                   c == kGear ? Interpolation::Step : Interpolation::Linear));
  }
  for (std::size_t c = 0; c < kTruthColumns; ++c) {
    const CanonicalChannel* canonical = findCanonicalChannel(kTruthNames[c]);
    Channel channel(std::string(kTruthNames[c]), std::string(kTruthUnits[c]), base, std::move(truth[c]),
                    ChannelGroup::Truth, canonical ? canonical->interpolation : Interpolation::Linear);
    if (c == kTrueClass) channel.setCategories({"A", "B", "C", "D", "E", "F", "G", "H"});
    if (c == kTrueEvent) channel.setCategories(event_labels);
    result.ride.addChannel(std::move(channel));
  }
  result.ride.metadata.format = "simulation";
  result.ride.metadata.vehicle = vehicle.name;
  if (progress) progress(1.0);
  return result;
}

}  // namespace ridescope::sim
