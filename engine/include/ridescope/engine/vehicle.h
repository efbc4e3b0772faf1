#pragma once
// The parameters of one motorcycle (vehicle.md): the in-plane model of Table 3.2, the
// driveline of eq. 2.9–2.14, the external forces of eq. 2.38–2.49 and the start value of
// the mass estimator. Units are in the names. The shipped `reference.json` is the thesis'
// test motorcycle.

#include <optional>
#include <string>
#include <vector>

namespace ridescope {

struct VehicleParameters {
  std::string name;
  // In-plane model, Table 3.2 (reduced at the wheel, eq. 4.6).
  // m_s of Table 3.2. The thesis' sprung mass "comprises the frame, the engine, the
  // chassis, and the rider" (section 3.5.3): the linear road model uses it as it is.
  double sprung_mass_kg = 0.0;
  // The sprung mass without rider and load (optional key; 0: the file gives none and
  // sprung_mass_kg is taken as unladen). The simulator adds the scenario's load to it.
  double unladen_sprung_mass_kg = 0.0;
  double unsprung_mass_front_kg = 0.0;  // m_ft
  double unsprung_mass_rear_kg = 0.0;   // m_rr
  double pitch_inertia_kgm2 = 0.0;      // J_s
  double roll_inertia_kgm2 = 0.0;       // I_x, eq. 2.42
  double stiffness_front_N_per_m = 0.0;  // k_ft
  double stiffness_rear_N_per_m = 0.0;   // k_rr
  double damping_front_Ns_per_m = 0.0;   // c_ft
  double damping_rear_Ns_per_m = 0.0;    // c_rr
  double tyre_stiffness_N_per_m = 0.0;   // k_T
  double tyre_damping_Ns_per_m = 0.0;    // c_T
  double wheelbase_m = 0.0;              // p
  double cog_to_rear_axle_m = 0.0;       // b = l_cog
  double cog_height_m = 0.0;             // h_cog|0, eq. 2.35
  double velocity_ratio_front = 1.0;     // β_ft, eq. 4.2: suspension travel per wheel travel
  double velocity_ratio_rear = 1.0;      // β_rr
  // Wheels and driveline, eq. 2.9–2.14.
  double wheel_radius_front_m = 0.0;  // r_ft, dynamic rolling radius
  double wheel_radius_rear_m = 0.0;   // r_rr
  double wheel_inertia_front_kgm2 = 0.0;  // I_ft
  double wheel_inertia_rear_kgm2 = 0.0;   // I_rr
  std::vector<double> gear_ratios;        // i_t per gear, gear 1 first, primary ratio included
  double final_drive_ratio = 0.0;         // i_f
  double engine_inertia_kgm2 = 0.0;       // I_e
  double transmission_inertia_kgm2 = 0.0; // I_t
  double final_drive_inertia_kgm2 = 0.0;  // I_f
  double driveline_efficiency = 1.0;      // µ_eff, eq. 2.13
  // External forces, eq. 2.38–2.49.
  double drag_coefficient_kg_per_m = 0.0;   // κ = ½ ρ c_x A, eq. 2.40
  double rolling_resistance = 0.0;          // f_r, eq. 2.46
  double brake_coefficient_front_Nm_per_Pa = 0.0;  // eq. 2.48
  double brake_coefficient_rear_Nm_per_Pa = 0.0;   // eq. 2.49
  double crossover_frequency_hz = 0.0;  // f_c, section 2.2
  double initial_mass_kg = 0.0;         // m_0, start value of the mass estimator

  double unladenSprungMass_kg() const { return unladen_sprung_mass_kg > 0.0 ? unladen_sprung_mass_kg : sprung_mass_kg; }
  // Mass of the vehicle alone, without rider and load (sprung and unsprung).
  double vehicleMass_kg() const { return unladenSprungMass_kg() + unsprung_mass_front_kg + unsprung_mass_rear_kg; }
  // Gear ratio i_t of `gear` (1-based); nullopt in neutral or beyond the last gear.
  std::optional<double> gearRatio(int gear) const;
};

// The first key whose value is not physical (a mass ≤ 0, a wheelbase ≤ 0, b outside the
// wheelbase, an efficiency outside (0, 1], no gears, …), with what is wrong; nullopt when
// the parameters are sound.
struct ParameterFault {
  std::string key;
  std::string problem;
};
std::optional<ParameterFault> checkVehicle(const VehicleParameters& vehicle);

}  // namespace ridescope
