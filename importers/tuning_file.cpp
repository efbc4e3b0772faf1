#include "importers/tuning_file.h"

#include <QJsonValue>
#include <QString>

#include <array>
#include <cmath>
#include <sstream>

namespace ridescope {
namespace {

using loads::LoadsConfig;

template <auto Group, auto Field>
decltype(auto) nested(LoadsConfig& c) {
  return ((c.*Group).*Field);
}

template <auto Field>
decltype(auto) top(LoadsConfig& c) {
  return (c.*Field);
}

// One row: the JSON key is the struct field's own name.
#define RS_TUNING(group, member, type, field, unit, rule, doc) \
  TuningKey{group, #field, unit, TuningRule::rule, doc, &nested<&LoadsConfig::member, &type::field>}
#define RS_TUNING_TOP(group, field, unit, rule, doc) \
  TuningKey{group, #field, unit, TuningRule::rule, doc, &top<&LoadsConfig::field>}
#define SLOPE(field, unit, rule, doc) RS_TUNING("slope", slope, loads::SlopeEstimatorTuning, field, unit, rule, doc)
#define MASS(field, unit, rule, doc) RS_TUNING("mass", mass, loads::MassEstimatorTuning, field, unit, rule, doc)
#define DRIVELINE(field, unit, rule, doc) \
  RS_TUNING("driveline", driveline, loads::DrivelineTuning, field, unit, rule, doc)
#define PREPROCESSING(field, unit, rule, doc) \
  RS_TUNING("preprocessing", preprocessing, loads::PreprocessorSettings, field, unit, rule, doc)
#define FORCES(field, unit, rule, doc) RS_TUNING("forces", forces, loads::WheelForceSettings, field, unit, rule, doc)
#define RAINFLOW(field, unit, rule, doc) RS_TUNING_TOP("rainflow", field, unit, rule, doc)
#define CURVES(field, unit, rule, doc) RS_TUNING("curves", curves, road::CurveEstimatorTuning, field, unit, rule, doc)
#define HILLINESS(field, unit, rule, doc) \
  RS_TUNING("hilliness", hilliness, road::HillinessTuning, field, unit, rule, doc)
#define ROUGHNESS(field, unit, rule, doc) \
  RS_TUNING("roughness", roughness, road::RoughnessTuning, field, unit, rule, doc)

// Not in the table, on purpose: SlopeEstimatorTuning's pitch_compliance_rad_per_N,
// compliance_mass_kg and compliance_drag_kg_per_m. The loads chain derives them from the
// vehicle (withPitchCompliance: its springs, its drag, its mass with a nominal rider), so a
// value in a file would have no effect.
const std::array kKeys{
    // Road slope estimator, section 2.3.1 (eq. 2.2–2.8).
    SLOPE(velocity_noise_variance_m2_per_s2, "m²/s²", kPositive,
          "R_s of eq. 2.6: variance of the measured speed v (thesis: 0.01)."),
    SLOPE(velocity_process_density_m2_per_s3, "m²/s³", kNonNegative,
          "Q_s of eq. 2.5, velocity part, as a spectral density (Q = q·s): model error of the speed (a_x noise, pitch)."),
    SLOPE(slope_process_density_per_s, "1/s", kNonNegative,
          "Q_s of eq. 2.5, slope part: random walk of Φ = sin α, how fast the grade may change along the road."),
    SLOPE(initial_velocity_variance_m2_per_s2, "m²/s²", kPositive, "Initial variance of the velocity state."),
    SLOPE(initial_slope_variance, "-", kPositive, "Initial variance of Φ = sin α; the start value is 0 (flat)."),
    SLOPE(max_yaw_rate_radps, "rad/s", kPositive,
          "On/off logic of section 2.3.1: the filter runs only while |yaw rate| stays below this."),
    SLOPE(max_acceleration_mps2, "m/s²", kPositive,
          "On/off logic: the filter runs only while |v̇| (from the wheel speed, not a_x) stays below this."),
    SLOPE(acceleration_filter_time_constant_s, "s", kPositive,
          "Time constant of the low-pass on the differentiated wheel speed (v̇ of the on/off test)."),
    SLOPE(reactivation_delay_s, "s", kNonNegative,
          "Time the on/off conditions must hold again before the filter updates (pitch motion decays)."),
    SLOPE(ax_offset_initial_std_mps2, "m/s²", kPositive,
          "Offset b of a_x learnt from the GPS altitude (rides with `alt` only): initial standard deviation around 0."),
    SLOPE(ax_offset_process_density_m2_per_s5, "m²/s⁵", kNonNegative,
          "Random walk of the a_x offset b as a spectral density: how fast it may drift (temperature)."),
    SLOPE(altitude_process_density_m2_per_s, "m²/s", kNonNegative,
          "Random walk of the IMU altitude h: a_x noise integrated with v, pitch left over under braking."),
    SLOPE(gps_altitude_error_std_m, "m", kPositive,
          "Stationary standard deviation of the GPS altitude's slowly wandering error (Gauss–Markov)."),
    SLOPE(gps_altitude_error_time_constant_s, "s", kPositive, "Correlation time of that GPS altitude error."),
    SLOPE(gps_altitude_noise_std_m, "m", kPositive, "White noise of one GPS altitude fix."),
    SLOPE(gps_altitude_update_interval_s, "s", kNonNegative,
          "At most one GPS altitude per this interval is used (closer fixes carry no independent news)."),
    // Mass estimator, section 2.3.3 (eq. 2.18–2.34).
    MASS(traction_force_relative_std, "-", kNonNegative,
         "q_m1 of eq. 2.26–2.27: standard deviation of the traction force error, as a fraction of F_T."),
    MASS(wind_speed_std_mps, "m/s", kNonNegative, "q_m2: standard deviation of the wind speed."),
    MASS(slope_std_rad, "rad", kNonNegative, "q_m3: standard deviation of the slope estimate's error."),
    MASS(reciprocal_mass_density_per_kg2_s, "1/(kg² s)", kNonNegative,
         "q_m4 as a spectral density (Var q_m4 = density·s): random walk of Θ = 1/m."),
    MASS(velocity_noise_variance_m2_per_s2, "m²/s²", kPositive, "R_m: variance of the measured speed v."),
    MASS(initial_reciprocal_mass_std_per_kg, "1/kg", kPositive,
         "Initial standard deviation of Θ around 1/m_0 (m_0: the vehicle's initial_mass_kg)."),
    MASS(max_yaw_rate_radps, "rad/s", kPositive, "On/off logic of section 2.3.3: |yaw rate| below this."),
    MASS(min_traction_force_N, "N", kNonNegative, "On/off logic: traction force F_T above this."),
    MASS(max_traction_force_rate_N_per_s, "N/s", kPositive, "On/off logic: |dF_T/dt| (filtered) below this."),
    MASS(traction_force_rate_filter_time_constant_s, "s", kPositive,
         "Time constant of the low-pass on the difference quotient of F_T."),
    MASS(min_acceleration_mps2, "m/s²", kAny, "On/off logic: v̇ above this, so that the event excites the mass."),
    MASS(reactivation_delay_s, "s", kNonNegative, "Time the conditions must hold before the filter updates."),
    MASS(running_mean_time_constant_s, "s", kPositive,
         "Time constant of the running mean of the EKF's mass over valid-event time (the estimate reported)."),
    MASS(standstill_speed_mps, "m/s", kNonNegative, "Below this speed the motorcycle counts as standing."),
    MASS(reopen_after_standstill_s, "s", kAny,
         "After this long at a standstill the filter re-opens (the load may have changed); ≤ 0 disables it."),
    MASS(convergence_window_s, "s", kPositive, "converged: window of valid-event time over which the mean is checked."),
    MASS(convergence_max_change, "-", kPositive, "converged: largest relative change of the mean over the window."),
    MASS(convergence_max_relative_std, "-", kPositive,
         "converged: largest relative standard deviation of the EKF's mass."),
    // Driveline model, section 2.3.2 (eq. 2.9–2.14).
    DRIVELINE(wheel_acceleration_filter_time_constant_s, "s", kPositive,
              "Time constant of each of the two low-passes on the differentiated rear wheel speed ω̇_rr (eq. 2.13)."),
    DRIVELINE(max_clutch_slip, "-", kNonNegative,
              "Relative clutch slip above which the driveline counts as not engaged (needs the engine speed)."),
    DRIVELINE(min_wheel_speed_radps, "rad/s", kNonNegative,
              "Below this rear wheel speed the rolling condition of eq. 2.13 is not trusted."),
    // Preprocessor, section 2.3.6.
    PREPROCESSING(filter_taps, "-", kOddOrZero,
                  "Taps N of every linear-phase FIR filter (odd); 0: a Hamming design with a transition band f_c/2 wide."),
    PREPROCESSING(estimator_delay_samples, "samples", kNonNegative,
                  "Delay of the slope and mass estimates behind the onboard signals in the signal buffer."),
    PREPROCESSING(vertical_accel_cutoff_hz, "Hz", kNonNegative,
                  "Low-pass on a_z,raw, below f_s/2; 0: f_c (Table 2.1). Above f_c the suspension still passes the "
                  "body's response in the wheel-hop band to the tyres (eq. 2.38)."),
    PREPROCESSING(pitch_rate_cutoff_hz, "Hz", kNonNegative,
                  "Low-pass on the pitch rate ω_y before θ̈ is taken (pitch inertia on the axles); 0: f_c."),
    PREPROCESSING(travel_highpass_hz, "Hz", kNonNegative,
                  "High-pass edge on the wheel travel before s̈ of eq. 2.44–2.45 is taken; 0: f_c (Table 2.1)."),
    PREPROCESSING(travel_lowpass_hz, "Hz", kNonNegative,
                  "Low-pass edge on the wheel travel (the travel sensor's noise twice differentiated); 0: none."),
    PREPROCESSING(wheel_speed_cutoff_hz, "Hz", kNonNegative,
                  "Low-pass on the ABS wheel speeds before ω̇_ft, ω̇_rr are taken; 0: none (Table 2.1)."),
    PREPROCESSING(derivative_points, "-", kThreeOrFive,
                  "Points of the central differences of ω̇_x, θ̈ and s̈: 3 (delay 1 sample) or 5 (delay 2)."),
    PREPROCESSING(wheel_derivative_points, "-", kTwoThreeOrFive,
                  "Points of the difference for ω̇_ft, ω̇_rr: 2 (the frame ending at the sample), 3 or 5 (central)."),
    PREPROCESSING(wheel_accel_half_width, "samples", kNonNegative,
                  "The rear wheel's ω̇_rr and T_e are averaged over ± this many samples, the window cut at the steps "
                  "of its commands (segment_mean.h); 0: no mean."),
    PREPROCESSING(command_step_torque_Nm, "N m", kNonNegative,
                  "A change of the engine torque by more than this between two samples starts a new segment of the "
                  "rear wheel's commands (so does a gear change)."),
    PREPROCESSING(command_step_pressure_Pa, "Pa", kNonNegative,
                  "A change of the rear brake pressure by more than this between two samples starts a new segment of "
                  "the rear wheel's commands."),
    PREPROCESSING(imu_frame_mean, "-", kBoolean,
                  "The IMU reports the mean over its frame (lags half a sample): its low-passes get one tap fewer."),
    // Wheel forces, section 2.3.4 (eq. 2.38–2.55).
    FORCES(spin_smoothing_radps, "rad/s", kPositive,
           "ω_s of the direction ω/√(ω² + ω_s²) of the brake and rolling-resistance moments (eq. 2.46–2.49)."),
    FORCES(clutch_slip_tolerance, "-", kNonNegative,
           "Relative slip |n_e − i_tf ω_rr| / (i_tf ω_rr) above which the engine's inertia counts as decoupled (eq. "
           "2.14; needs n_e)."),
    FORCES(pitch_inertia, "-", kBoolean, "F_Z and F_Y carry the pitch inertia of the sprung mass (needs ω_y)."),
    // Rainflow counting and pseudo-damage, section 2.3.5 (eq. 2.56).
    RAINFLOW(bins, "-", kBins, "Bins n of the from-to matrices (Figure 2.15: 100)."),
    RAINFLOW(fx_lower_N, "N", kAny, "Lower end of the bins of F_X (fixed, so that matrices of many rides add up)."),
    RAINFLOW(fx_upper_N, "N", kAny, "Upper end of the bins of F_X; above fx_lower_N."),
    RAINFLOW(fyz_lower_N, "N", kAny, "Lower end of the bins of F_YZ."),
    RAINFLOW(fyz_upper_N, "N", kAny, "Upper end of the bins of F_YZ; above fyz_lower_N."),
    RAINFLOW(damage_exponent, "-", kPositive, "β of the pseudo-damage, eq. 2.56 (slope of the S-N curve)."),
    RAINFLOW(residue, "-", kResidue,
             "How the residue enters the matrices: ignore, half_cycles (ASTM E1049) or repeated (DIN 45667)."),
    // Curves and curviness, section 3.3 (eq. 3.1–3.7).
    CURVES(min_speed_mps, "m/s", kNonNegative,
           "Banking counts only above this speed (section 3.3: no curves detected while parking)."),
    CURVES(start_roll_deg, "°", kPositive, "A curve starts when the roll angle's magnitude rises above this."),
    CURVES(end_roll_deg, "°", kPositive,
           "A curve ends when the roll angle's magnitude falls below this (hysteresis against the rider's roll noise); at most "
           "start_roll_deg."),
    CURVES(min_mean_angle_deg, "°", kNonNegative,
           "Curves with a smaller mean curve angle γ̄ (eq. 3.4) are dropped (section 3.3: 60°)."),
    CURVES(scoring_length_m, "m", kPositive, "Scoring length l of the road curviness C (eq. 3.7: 1 km)."),
    // Hilliness, section 3.4 (eq. 3.8–3.10).
    HILLINESS(scoring_length_m, "m", kPositive, "Scoring length l of H_p and H_n (eq. 3.10: 1 km)."),
    // Road roughness, sections 3.5.4 and 4.4 (Figure 3.7, eq. 3.30–3.33, 4.1–4.2).
    ROUGHNESS(window_s, "s", kPositive, "Length Δt_buf of one classified window (sections 3.6.3, 4.4.1: 1 s)."),
    ROUGHNESS(tukey_r, "-", kFraction, "Taper ratio r of the Tukey window (section 4.4.2: 0.05)."),
    ROUGHNESS(min_speed_mps, "m/s", kNonNegative,
              "On/off logic of section 4.4.2: a window with a slower sample is unknown (3 m/s)."),
    ROUGHNESS(max_acceleration_mps2, "m/s²", kPositive,
              "On/off logic: a window whose v̇ (least-squares slope of v) exceeds this is unknown."),
    ROUGHNESS(max_yaw_rate_radps, "rad/s", kPositive, "On/off logic: a window with a larger yaw rate (either way) is unknown."),
    ROUGHNESS(min_frequency_hz, "Hz", kPositive,
              "Lowest frequency of the response used (the 1 Hz bin of a detrended 1 s window reads low); below "
              "max_frequency_hz."),
    ROUGHNESS(max_frequency_hz, "Hz", kPositive, "Highest frequency of the response used (at most f_s/2)."),
    ROUGHNESS(prewhitening_differences, "-", kNonNegative,
              "Differences of the record before the FFT, divided out after (pre-whitening against the "
              "window's leakage; 0: the thesis' plain periodogram)."),
    ROUGHNESS(max_band_centre_cpm, "cycles/m", kPositive,
              "Highest octave band centre used (Table 3.3's top band: 4 cycles/m)."),
    ROUGHNESS(sigma_octaves, "octaves", kPositive,
              "Width σ of the Gaussian weights that smooth the PSD into the octave bands of Table 3.3."),
    ROUGHNESS(min_points_per_band, "-", kPositive, "PSD values an octave band needs to be used in eq. 3.33."),
    ROUGHNESS(use_front, "-", kBoolean, "The front wheel's estimate enters the octave bands."),
    ROUGHNESS(use_rear, "-", kBoolean, "The rear wheel's estimate enters the octave bands."),
    ROUGHNESS(model_sprung_mass_kg, "kg", kNonNegative,
              "Sprung mass of the linear model of eq. 3.15 (0: the vehicle file's m_s, rider included, Table 3.2)."),
    ROUGHNESS(stack_min_speed_mps, "m/s", kPositive,
              "Lowest speed of the transfer functions' velocity stack (section 3.5.4); below stack_max_speed_mps."),
    ROUGHNESS(stack_max_speed_mps, "m/s", kPositive, "Highest speed of the velocity stack."),
    ROUGHNESS(stack_speed_step_mps, "m/s", kPositive, "Speed step of the velocity stack (linear in between)."),
};

#undef SLOPE
#undef MASS
#undef DRIVELINE
#undef PREPROCESSING
#undef FORCES
#undef RAINFLOW
#undef CURVES
#undef HILLINESS
#undef ROUGHNESS
#undef RS_TUNING
#undef RS_TUNING_TOP

constexpr std::array<std::string_view, 9> kGroups{"slope",    "mass",   "driveline", "preprocessing", "forces",
                                                  "rainflow", "curves", "hilliness", "roughness"};

constexpr std::array<std::pair<loads::ResidueMethod, std::string_view>, 3> kResidueNames{{
    {loads::ResidueMethod::kIgnore, "ignore"},
    {loads::ResidueMethod::kHalfCycles, "half_cycles"},
    {loads::ResidueMethod::kRepeated, "repeated"},
}};

std::string_view residueName(loads::ResidueMethod m) {
  for (const auto& [method, name] : kResidueNames) {
    if (method == m) return name;
  }
  return "?";
}

std::string_view ruleText(TuningRule rule) {
  switch (rule) {
    case TuningRule::kAny: return "a number";
    case TuningRule::kPositive: return "a number > 0";
    case TuningRule::kNonNegative: return "a number ≥ 0";
    case TuningRule::kFraction: return "a number from 0 to 1";
    case TuningRule::kOddOrZero: return "0 or an odd whole number";
    case TuningRule::kBins: return "a whole number ≥ 2";
    case TuningRule::kResidue: return "one of \"ignore\", \"half_cycles\", \"repeated\"";
    case TuningRule::kBoolean: return "true or false";
    case TuningRule::kThreeOrFive: return "3 or 5";
    case TuningRule::kTwoThreeOrFive: return "2, 3 or 5";
  }
  return "?";
}

bool isWhole(double x) { return std::isfinite(x) && x == std::floor(x) && std::abs(x) < 1e9; }

bool admits(TuningRule rule, double x) {
  if (!std::isfinite(x)) return false;
  switch (rule) {
    case TuningRule::kAny: return true;
    case TuningRule::kPositive: return x > 0.0;
    case TuningRule::kNonNegative: return x >= 0.0;
    case TuningRule::kFraction: return x >= 0.0 && x <= 1.0;
    case TuningRule::kOddOrZero: return isWhole(x) && x >= 0.0 && (x == 0.0 || std::fmod(x, 2.0) == 1.0);
    case TuningRule::kBins: return isWhole(x) && x >= 2.0;
    case TuningRule::kThreeOrFive: return x == 3.0 || x == 5.0;
    case TuningRule::kTwoThreeOrFive: return x == 2.0 || x == 3.0 || x == 5.0;
    case TuningRule::kResidue:
    case TuningRule::kBoolean: return false;
  }
  return false;
}

[[noreturn]] void refuse(const std::string& source, const std::string& key, const std::string& problem) {
  throw ImportError(source, "tuning." + key + ": " + problem);
}

std::string validKeys(std::string_view group) {
  std::string out;
  for (const TuningKey& k : kKeys) {
    if (k.group == group) out += (out.empty() ? "" : ", ") + std::string(k.name);
  }
  return out;
}

std::string validGroups() {
  std::string out;
  for (const std::string_view g : kGroups) out += (out.empty() ? "" : ", ") + std::string(g);
  return out;
}

const TuningKey* findKey(std::string_view group, std::string_view name) {
  for (const TuningKey& k : kKeys) {
    if (k.group == group && k.name == name) return &k;
  }
  return nullptr;
}

void read(const TuningKey& key, const QJsonValue& value, LoadsConfig& config, const std::string& source) {
  const std::string path = key.path();
  if (key.rule == TuningRule::kResidue) {
    if (value.isString()) {
      for (const auto& [method, name] : kResidueNames) {
        if (value.toString() == QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()))) {
          std::get<loads::ResidueMethod& (*)(LoadsConfig&)>(key.field)(config) = method;
          return;
        }
      }
    }
    refuse(source, path, "must be " + std::string(ruleText(key.rule)));
  }
  if (key.rule == TuningRule::kBoolean) {
    if (!value.isBool()) refuse(source, path, "expected " + std::string(ruleText(key.rule)));
    std::get<bool& (*)(LoadsConfig&)>(key.field)(config) = value.toBool();
    return;
  }
  if (!value.isDouble()) refuse(source, path, "expected " + std::string(ruleText(key.rule)));
  const double x = value.toDouble();
  if (!admits(key.rule, x)) refuse(source, path, "must be " + std::string(ruleText(key.rule)));
  std::visit(
      [&](auto* field) {
        using T = std::remove_reference_t<decltype(field(config))>;
        if constexpr (std::is_same_v<T, double>) {
          field(config) = x;
        } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::size_t>) {
          if (!isWhole(x) || x < 0.0) refuse(source, path, "expected a whole number ≥ 0");
          field(config) = static_cast<T>(x);
        } else {
          refuse(source, path, "must be " + std::string(ruleText(key.rule)));
        }
      },
      key.field);
}

}  // namespace

std::string TuningKey::path() const { return std::string(group) + "." + std::string(name); }

std::span<const TuningKey> tuningKeys() { return kKeys; }

std::span<const std::string_view> tuningGroups() { return kGroups; }

QJsonValue tuningValue(const TuningKey& key, const LoadsConfig& config) {
  LoadsConfig copy = config;  // the accessors take a mutable config
  return std::visit(
      [&](auto* field) -> QJsonValue {
        using T = std::remove_reference_t<decltype(field(copy))>;
        if constexpr (std::is_same_v<T, loads::ResidueMethod>) {
          const std::string_view name = residueName(field(copy));
          return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
        } else if constexpr (std::is_same_v<T, bool>) {
          return field(copy);
        } else {
          return static_cast<double>(field(copy));
        }
      },
      key.field);
}

LoadsConfig parseTuningObject(const QJsonObject& tuning, const std::string& source) {
  LoadsConfig config;
  for (auto g = tuning.begin(); g != tuning.end(); ++g) {
    const std::string group = g.key().toStdString();
    bool known = false;
    for (const std::string_view name : kGroups) known = known || name == group;
    if (!known) refuse(source, group, "unknown group (valid: " + validGroups() + ")");
    if (!g.value().isObject()) refuse(source, group, "expected an object");
    const QJsonObject values = g.value().toObject();
    for (auto v = values.begin(); v != values.end(); ++v) {
      const std::string name = v.key().toStdString();
      const TuningKey* key = findKey(group, name);
      if (!key) refuse(source, group + "." + name, "unknown key (valid: " + validKeys(group) + ")");
      read(*key, v.value(), config, source);
    }
  }
  // Rules across keys.
  if (!(config.fx_upper_N > config.fx_lower_N)) refuse(source, "rainflow.fx_upper_N", "must be above fx_lower_N");
  if (!(config.fyz_upper_N > config.fyz_lower_N)) refuse(source, "rainflow.fyz_upper_N", "must be above fyz_lower_N");
  if (!(config.curves.end_roll_deg <= config.curves.start_roll_deg)) {
    refuse(source, "curves.end_roll_deg", "must be at most start_roll_deg");
  }
  if (!(config.roughness.max_frequency_hz > config.roughness.min_frequency_hz)) {
    refuse(source, "roughness.max_frequency_hz", "must be above min_frequency_hz");
  }
  if (!(config.roughness.stack_max_speed_mps > config.roughness.stack_min_speed_mps)) {
    refuse(source, "roughness.stack_max_speed_mps", "must be above stack_min_speed_mps");
  }
  return config;
}

QJsonObject tuningToJson(const LoadsConfig& config) {
  QJsonObject out;
  for (const std::string_view group : kGroups) {
    QJsonObject values;
    for (const TuningKey& k : kKeys) {
      if (k.group == group) values.insert(QString::fromUtf8(k.name.data(), static_cast<qsizetype>(k.name.size())),
                                          tuningValue(k, config));
    }
    out.insert(QString::fromUtf8(group.data(), static_cast<qsizetype>(group.size())), values);
  }
  return out;
}

std::string tuningReferenceMarkdown() {
  const LoadsConfig defaults;
  std::ostringstream md;
  md << "# Estimator tuning (`tuning` of a vehicle file)\n\n"
        "Generated from the table in `importers/tuning_file.cpp`; a test fails when this file and the\n"
        "table differ. Every value is optional: a value left out keeps the default below, which is\n"
        "the thesis' value where the thesis prints one. Keys are grouped by estimator:\n\n"
        "```\n\"tuning\": {\"slope\": {\"max_yaw_rate_radps\": 0.1}, \"rainflow\": {\"bins\": 100}}\n```\n\n"
        "An unknown group or key, a wrong type or a value out of range is refused with the file\n"
        "and the key (`bike.json: tuning.slope.foo: unknown key (valid: …)`). `tuning` may also\n"
        "be the path of a JSON file holding this object, relative to the vehicle file.\n";
  for (const std::string_view group : kGroups) {
    md << "\n## `" << group << "`\n\n| key | unit | default | admits | meaning |\n|---|---|---|---|---|\n";
    for (const TuningKey& k : kKeys) {
      if (k.group != group) continue;
      const QJsonValue v = tuningValue(k, defaults);
      std::string value;
      if (v.isString()) {
        value = "\"" + v.toString().toStdString() + "\"";
      } else if (v.isBool()) {
        value = v.toBool() ? "true" : "false";
      } else {
        std::ostringstream number;
        number << v.toDouble();
        value = number.str();
      }
      md << "| `" << k.name << "` | " << k.unit << " | " << value << " | " << ruleText(k.rule) << " | " << k.doc
         << " |\n";
    }
  }
  return md.str();
}

}  // namespace ridescope
