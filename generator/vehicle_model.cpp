#include "generator/vehicle_model.hpp"

namespace auvplan::generator {
namespace {

// Today's calibrated suite (docs/simulation.md, "Noise parameters"): a MEMS AHRS of the MicroStrain 3DM-GX class
// with a 600 kHz-1.2 MHz bottom-track DVL (Teledyne RDI Workhorse Navigator, Nortek DVL1000: +-0.2 % long-term,
// about 1 cm/s single ping). The heading-bias walk is the value calibrated against the thesis's table 6-1.
NavigationSensors mems_ahrs_dvl() {
  return NavigationSensors{};
}

// A fibre-optic-gyro INS (iXblue/Exail PHINS C3 class, KVH DSP-1760 gyros): heading 0.01 deg secant latitude after
// gyrocompassing, bias instability < 0.05 deg/h, angle random walk about 0.012 deg/sqrt(h); accelerometers of 20
// micro-g bias stability; the same DVL. The heading error then grows by about 0.02 deg an hour.
NavigationSensors fog_ins_dvl() {
  NavigationSensors s;
  s.accel_noise_mps2 = 0.002;
  s.accel_bias_initial_mps2 = 0.0005;
  s.accel_bias_walk_mps2_rts = 1e-5;
  s.heading_noise_rad = 0.0002;
  s.heading_bias_initial_rad = 1.75e-4;  // 0.01 deg
  s.heading_bias_walk_rad_rts = 6.0e-6;  // 0.02 deg after an hour
  s.pitch_noise_rad = 0.0002;
  return s;
}

// The MEMS AHRS without a DVL: speed through the water from a propeller-speed model (calibrated against GPS runs to
// a few per cent; Fossen, Handbook of Marine Craft Hydrodynamics, ch. 6), so a current is not observed at all.
NavigationSensors mems_ahrs_no_dvl() {
  NavigationSensors s;
  s.velocity_over_ground = false;
  s.velocity_noise_mps = 0.05;
  s.velocity_scale_sigma = 0.03;
  return s;
}

}  // namespace

const std::vector<NavigationGrade>& navigation_grades() {
  static const std::vector<NavigationGrade> grades{
      {"mems_ahrs_dvl", "MEMS AHRS + bottom-track DVL (the calibrated default; LAUV class)", mems_ahrs_dvl()},
      {"fog_ins_dvl", "fibre-optic-gyro INS + bottom-track DVL (PHINS C3 class)", fog_ins_dvl()},
      {"mems_ahrs_no_dvl", "MEMS AHRS, speed through the water from the propeller, no DVL", mems_ahrs_no_dvl()},
  };
  return grades;
}

std::optional<NavigationGrade> find_navigation_grade(std::string_view name) {
  for (const NavigationGrade& g : navigation_grades()) {
    if (g.name == name) return g;
  }
  return std::nullopt;
}

std::string navigation_grade_names() {
  std::string out;
  for (const NavigationGrade& g : navigation_grades()) out += (out.empty() ? "\"" : ", \"") + g.name + "\"";
  return out;
}

const NavigationGrade& default_navigation_grade() {
  return navigation_grades().front();
}

NavigationSensors scaled(const NavigationSensors& s, double k, bool scale_gps) {
  NavigationSensors out = s;
  out.accel_noise_mps2 *= k;
  out.accel_bias_initial_mps2 *= k;
  out.accel_bias_walk_mps2_rts *= k;
  out.heading_noise_rad *= k;
  out.heading_bias_initial_rad *= k;
  out.heading_bias_walk_rad_rts *= k;
  out.pitch_noise_rad *= k;
  out.velocity_noise_mps *= k;
  out.velocity_scale_sigma *= k;
  out.depth_noise_m *= k;
  if (scale_gps) out.gps_noise_m *= k;
  return out;
}

}  // namespace auvplan::generator
