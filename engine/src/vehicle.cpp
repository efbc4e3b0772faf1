#include "ridescope/engine/vehicle.h"

#include <cmath>
#include <utility>

namespace ridescope {

std::optional<double> VehicleParameters::gearRatio(int gear) const {
  if (gear < 1 || gear > static_cast<int>(gear_ratios.size())) return std::nullopt;
  return gear_ratios[static_cast<std::size_t>(gear - 1)];
}

std::optional<ParameterFault> checkVehicle(const VehicleParameters& v) {
  const std::pair<const char*, double> positive[] = {
      {"sprung_mass_kg", v.sprung_mass_kg},
      {"unsprung_mass_front_kg", v.unsprung_mass_front_kg},
      {"unsprung_mass_rear_kg", v.unsprung_mass_rear_kg},
      {"pitch_inertia_kgm2", v.pitch_inertia_kgm2},
      {"roll_inertia_kgm2", v.roll_inertia_kgm2},
      {"stiffness_front_N_per_m", v.stiffness_front_N_per_m},
      {"stiffness_rear_N_per_m", v.stiffness_rear_N_per_m},
      {"damping_front_Ns_per_m", v.damping_front_Ns_per_m},
      {"damping_rear_Ns_per_m", v.damping_rear_Ns_per_m},
      {"tyre_stiffness_N_per_m", v.tyre_stiffness_N_per_m},
      {"wheelbase_m", v.wheelbase_m},
      {"cog_height_m", v.cog_height_m},
      {"velocity_ratio_front", v.velocity_ratio_front},
      {"velocity_ratio_rear", v.velocity_ratio_rear},
      {"wheel_radius_front_m", v.wheel_radius_front_m},
      {"wheel_radius_rear_m", v.wheel_radius_rear_m},
      {"wheel_inertia_front_kgm2", v.wheel_inertia_front_kgm2},
      {"wheel_inertia_rear_kgm2", v.wheel_inertia_rear_kgm2},
      {"final_drive_ratio", v.final_drive_ratio},
      {"driveline_efficiency", v.driveline_efficiency},
      {"crossover_frequency_hz", v.crossover_frequency_hz},
      {"initial_mass_kg", v.initial_mass_kg},
  };
  for (const auto& [key, value] : positive) {
    if (!(value > 0.0) || !std::isfinite(value)) return ParameterFault{key, "must be a positive number"};
  }
  const std::pair<const char*, double> non_negative[] = {
      {"tyre_damping_Ns_per_m", v.tyre_damping_Ns_per_m},
      {"engine_inertia_kgm2", v.engine_inertia_kgm2},
      {"transmission_inertia_kgm2", v.transmission_inertia_kgm2},
      {"final_drive_inertia_kgm2", v.final_drive_inertia_kgm2},
      {"drag_coefficient_kg_per_m", v.drag_coefficient_kg_per_m},
      {"rolling_resistance", v.rolling_resistance},
      {"brake_coefficient_front_Nm_per_Pa", v.brake_coefficient_front_Nm_per_Pa},
      {"brake_coefficient_rear_Nm_per_Pa", v.brake_coefficient_rear_Nm_per_Pa},
  };
  for (const auto& [key, value] : non_negative) {
    if (!(value >= 0.0) || !std::isfinite(value)) return ParameterFault{key, "must be zero or positive"};
  }
  if (!(v.unladen_sprung_mass_kg >= 0.0 && v.unladen_sprung_mass_kg <= v.sprung_mass_kg)) {
    return ParameterFault{"unladen_sprung_mass_kg", "must lie between 0 and sprung_mass_kg"};
  }
  if (!(v.cog_to_rear_axle_m > 0.0 && v.cog_to_rear_axle_m < v.wheelbase_m)) {
    return ParameterFault{"cog_to_rear_axle_m", "must lie between the axles (0 < b < wheelbase_m)"};
  }
  if (v.driveline_efficiency > 1.0) return ParameterFault{"driveline_efficiency", "must not exceed 1"};
  if (v.rolling_resistance >= 1.0) return ParameterFault{"rolling_resistance", "must be below 1"};
  if (v.gear_ratios.empty()) return ParameterFault{"gear_ratios", "needs at least one gear"};
  for (std::size_t i = 0; i < v.gear_ratios.size(); ++i) {
    if (!(v.gear_ratios[i] > 0.0) || !std::isfinite(v.gear_ratios[i])) {
      return ParameterFault{"gear_ratios[" + std::to_string(i) + "]", "must be a positive number"};
    }
    if (i > 0 && !(v.gear_ratios[i] < v.gear_ratios[i - 1])) {
      return ParameterFault{"gear_ratios[" + std::to_string(i) + "]", "must be below the ratio of the gear before"};
    }
  }
  return std::nullopt;
}

}  // namespace ridescope
