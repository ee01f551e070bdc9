// Parameters of the uniaxial flow-function test (SPEC §6, the paper's sec. 4 and Table 1). Every
// default is SPEC's; the names of the contact law are SPEC §9's. Plain data, no JSON: the case
// file reader (cases/lib/uniaxial_spec) fills it.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "reference/contact/params.hpp"

namespace demkit::ref::protocol {

// SPEC §6 "Geometry [choice]": mould, rain region and platens (m).
struct UniaxialGeometry {
  double mould_radius = 7.5e-3;       // inside of the cylinder, axis z through the origin
  double rain_margin = 0.75e-3;       // rain region: centres at r <= R - margin, z >= margin
  double rain_solid_fraction = 0.15;  // the rain region's height makes this solid fraction
  double mould_above_rain = 1e-3;     // mould top = rain region top + this
  double platen_radius = 10e-3;       // top platen (a disk, normal -z)
  double platen_gap = 0.5e-3;         // top platen placed this far above the highest sphere
};

// SPEC §6 "Stages": speeds, fill criteria, stop rules, thresholds of the measured quantities.
struct UniaxialStages {
  double consolidation_speed = 5e-3;  // m/s, down to sigma1 and up until the platen is free
  double unconfined_speed = 2e-3;     // m/s
  double relax_time = 0.1;            // s, after the mould is removed
  // fill
  double settle_ke_pe = 1e-5;           // KE/PE below this ...
  double settle_z_change = 0.01;        // ... and (max Z - min Z)/Z over the window below this
  double settle_window = 0.01;          // s
  double settle_check_interval = 1e-3;  // s between two checks (KE, PE, Z)
  double fill_max_time = 3;             // s; not settled by then is a failure
  // unconfined stop rules (relative to the running peak of sigma_a)
  double drop_fraction = 0.5;      // stop when sigma_a < this x peak after the peak
  double post_peak_strain = 0.05;  // ... or at eps_a = eps_a(peak) + this
  double max_strain = 0.25;        // ... or here (then the peak is "not reached")
  // [choice] the drop rule is armed once eps_a >= this and sigma_a >= drop_fraction x the running
  // peak (uniaxial_stop.hpp): a first-contact crush of the rough top layer peaks within
  // eps_a = 0.0015 (reports/flow-function.md, dt-0.3), the samples' own peaks lie at
  // eps_a >= 0.009 (every committed run), so 0.005 is past the one and well before the other.
  double arm_strain = 0.005;
  // measured quantities
  double eta_f_stress = 500;          // fill porosity at the first sigma_a >= this (Pa)
  double eta_f_stress_alt = 300;      // and here (also reported)
  double inertial_min_stress = 1000;  // the inertial number is taken where sigma_a >= this
  double inertial_limit = 1e-3;       // larger fails the run (SPEC §5 asks for < 1e-4)
  double rumpf_diameter = 1e-3;       // d of sigma_u d^2 / f_atp
  double sample_interval = 1e-4;      // s of simulated time between two curve rows
  // Self-check: vertical force balance at quasi-static moments (see uniaxial.hpp).
  double balance_rel_tol = 0.05;
  double balance_window = 5e-3;  // s averaged over at each check (fill, sigma1, peak)
  // ... and at the end of the relaxation (at most relax_time): the relaxed sample rings at
  // 120-140 Hz (7-8 ms, the issue-22 audit of the paper-size run), so a 5 ms mean depends on the
  // phase; 10 ms spans more than one period (a sinusoid's mean over T is at most P / (pi T) of
  // its amplitude: 0.25 at P = 8 ms against 0.51 over 5 ms).
  double relax_balance_window = 10e-3;
  // [choice] The fill is settled when the force balance holds too: once KE/PE and Z have settled,
  // the fill goes on (at most this long) until the mean residual over balance_window is within
  // balance_rel_tol; then the "fill" check runs as before (and fails the run if it still misses).
  // An elastic, soft fill (lambda_p = 0, k2 = 1 kN/m: rings at about 70 Hz, 14 ms, scaled from
  // the calibrated set's 7-8 ms by sqrt(k2)) can meet the KE rule while a 5 ms mean is still at
  // the ring's phase: the paper study's lambda-p-0 seed 2 stopped at 5.012 % against 5 %. A fill
  // whose balance holds at its first settled check ends at the same step as before (same bits).
  double fill_balance_wait = 0.1;
};

struct UniaxialParams {
  EepaParams law;                         // particle-particle (SPEC §6 defaults set below)
  HertzMindlinParams bottom, mould, top;  // walls (SPEC §4/§6)
  double particle_diameter = 1e-3;        // the paired particle of SPEC §5
  double centre_distance = 0.5e-3;
  double density = 1e4;  // kg/m^3 (already scaled, SPEC §5)
  int particles = 2200;
  double gravity = 9.81;     // m/s^2 along -z
  double dt_factor = 0.1;    // dt = dt_factor sqrt(m/k2), m the body mass
  std::optional<double> dt;  // s; replaces the rule
  int threads = 1;           // OpenMP threads of one solver
  UniaxialGeometry geometry;
  UniaxialStages stages;
  std::vector<double> sigma1 = {16e3, 36e3, 56e3, 76e3, 96e3};  // Pa, ascending
  std::vector<std::uint64_t> seeds = {1};

  UniaxialParams() {
    law.k1 = 1000;
    law.k2 = 3500;
    law.f0 = -0.003;
    law.kadh = 0;
    law.e = 0.4;
    law.kt = 2.0 / 7.0 * 1000;
    law.mu = 0.5;
    law.mu_r = 0.001;
    for (auto* w : {&bottom, &mould, &top}) {
      w->G = 1e7;
      w->nu = 0.3;
      w->G_wall = 1e10;
      w->nu_wall = 0.25;
      w->e = 0.4;
    }
    bottom.mu_wall = 0.1;
    mould.mu_wall = 0;
    top.mu_wall = 0.1;
  }
};

}  // namespace demkit::ref::protocol
