#pragma once
// The test motorcycle: Table 3.2 of the thesis plus plausible values for what it does not
// print. Shared by the model, simulator and wheel-force tests.

#include "ridescope/engine/vehicle.h"

namespace ridescope::testing {

inline VehicleParameters table32Vehicle() {
  VehicleParameters v;
  v.name = "Table 3.2 test motorcycle";
  v.sprung_mass_kg = 283.0;
  v.unsprung_mass_front_kg = 26.0;
  v.unsprung_mass_rear_kg = 32.0;
  v.pitch_inertia_kgm2 = 55.0;
  v.roll_inertia_kgm2 = 30.0;
  v.stiffness_front_N_per_m = 17000.0;
  v.stiffness_rear_N_per_m = 16000.0;
  v.damping_front_Ns_per_m = 500.0;
  v.damping_rear_Ns_per_m = 1000.0;
  v.tyre_stiffness_N_per_m = 170000.0;
  v.tyre_damping_Ns_per_m = 500.0;
  v.wheelbase_m = 1.5;
  v.cog_to_rear_axle_m = 0.7;
  v.cog_height_m = 0.6;
  v.velocity_ratio_front = 0.9;
  v.velocity_ratio_rear = 0.6;
  v.wheel_radius_front_m = 0.31;
  v.wheel_radius_rear_m = 0.33;
  v.wheel_inertia_front_kgm2 = 0.6;
  v.wheel_inertia_rear_kgm2 = 0.8;
  v.gear_ratios = {3.96, 2.75, 2.19, 1.79, 1.56, 1.41};
  v.final_drive_ratio = 2.91;
  v.engine_inertia_kgm2 = 0.05;
  v.transmission_inertia_kgm2 = 0.01;
  v.final_drive_inertia_kgm2 = 0.005;
  v.driveline_efficiency = 0.92;
  v.drag_coefficient_kg_per_m = 0.35;
  v.rolling_resistance = 0.015;
  v.brake_coefficient_front_Nm_per_Pa = 1.5e-3;
  v.brake_coefficient_rear_Nm_per_Pa = 4e-4;
  v.crossover_frequency_hz = 3.0;
  v.initial_mass_kg = 100.0;
  return v;
}

// The values of the shipped reference preset (resources/vehicles/reference.json) that the
// wheel-force chain reads, for engine tests that cannot read files.
inline VehicleParameters referenceLikeVehicle() {
  VehicleParameters v;
  v.name = "test";
  v.sprung_mass_kg = 283;
  v.unladen_sprung_mass_kg = 187;
  v.unsprung_mass_front_kg = 26;
  v.unsprung_mass_rear_kg = 32;
  v.roll_inertia_kgm2 = 40;
  v.wheelbase_m = 1.5;
  v.cog_to_rear_axle_m = 0.7;
  v.cog_height_m = 0.6;
  v.velocity_ratio_front = 0.55;
  v.velocity_ratio_rear = 0.45;
  v.wheel_radius_front_m = 0.32;
  v.wheel_radius_rear_m = 0.31;
  v.wheel_inertia_front_kgm2 = 0.6;
  v.wheel_inertia_rear_kgm2 = 0.8;
  v.gear_ratios = {4.235, 2.977, 2.251, 1.839, 1.638, 1.473};
  v.final_drive_ratio = 2.91;
  v.engine_inertia_kgm2 = 0.05;
  v.transmission_inertia_kgm2 = 0.01;
  v.final_drive_inertia_kgm2 = 0.02;
  v.driveline_efficiency = 0.92;
  v.drag_coefficient_kg_per_m = 0.35;
  v.rolling_resistance = 0.015;
  v.brake_coefficient_front_Nm_per_Pa = 4.2e-4;
  v.brake_coefficient_rear_Nm_per_Pa = 1.1e-4;
  v.crossover_frequency_hz = 6.0;
  v.initial_mass_kg = 330;
  return v;
}

}  // namespace ridescope::testing
