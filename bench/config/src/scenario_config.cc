#include "hgv/config/scenario_config.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "hgv/actuator/fault_profile.h"
#include "hgv/config/enum_table.h"
#include "hgv/config/fault_reader.h"
#include "hgv/config/yaml_reader.h"
#include "hgv/units.h"

namespace hgv::bench {

namespace {

using config::YamlReader;

const config::EnumTable<ControllerKind> kControllerKinds{{ControllerKind::kProposed, "proposed"},
                                                         {ControllerKind::kBaseline, "baseline"}};
const config::EnumTable<control::Dz2Source> kDz2Sources{
    {control::Dz2Source::kFixedTimeDifferentiator, "fixed_time_differentiator"},
    {control::Dz2Source::kFilteredDerivative, "filtered_derivative"},
    {control::Dz2Source::kObserverDirect, "observer_direct"}};
const config::EnumTable<control::R1Rule> kR1Rules{{control::R1Rule::kPaper, "paper"},
                                                  {control::R1Rule::kHomogeneous, "homogeneous"}};

// Bounds of the values a run can start from or fly with: beyond them the model means nothing
// (the envelope of loop::Diverged) or the numbers are not a vehicle. They are wide on purpose:
// they catch typos and absurd values (an inertia of 1e-300), not unusual designs.
constexpr double kMaxRateDegps = 3600.0;  // ten turns a second

void ReadInitialState(YamlReader m, plant::PlantState& s) {
  const std::string position = "a position, m";
  s.x[plant::kX] = m.BoundedNumber("x_m", -1e7, 1e7, position);
  s.x[plant::kY] = m.BoundedNumber("y_m", -1e7, 1e7, position);
  s.x[plant::kH] = m.BoundedNumber("altitude_m", 0.0, 1e5, "above ground, below 100 km");
  s.x[plant::kV] = m.BoundedNumber("V_mps", plant::kEnvelopeMinSpeed_mps, 1e4,
                                   "the model's envelope starts at 100 m/s");
  s.x[plant::kGamma] = m.BoundedNumber("gamma_deg", -90.0, 90.0, "flight-path angle") * kDegToRad;
  s.x[plant::kChi] = m.BoundedNumber("chi_deg", -360.0, 360.0, "heading") * kDegToRad;
  s.x[plant::kMu] = m.BoundedNumber("mu_deg", -180.0, 180.0, "the envelope's bank") * kDegToRad;
  s.x[plant::kAlpha] = m.BoundedNumber("alpha_deg", -90.0, 90.0, "the envelope") * kDegToRad;
  s.x[plant::kBeta] = m.BoundedNumber("beta_deg", -90.0, 90.0, "the envelope") * kDegToRad;
  const std::string rate = "a body rate, deg/s";
  s.x[plant::kP] = m.BoundedNumber("p_degps", -kMaxRateDegps, kMaxRateDegps, rate) * kDegToRad;
  s.x[plant::kQ] = m.BoundedNumber("q_degps", -kMaxRateDegps, kMaxRateDegps, rate) * kDegToRad;
  s.x[plant::kR] = m.BoundedNumber("r_degps", -kMaxRateDegps, kMaxRateDegps, rate) * kDegToRad;
  m.Finish();
}

// A rigid body's principal moments obey the triangle inequality (each at most the sum of the
// other two); a set that does not is no body at all, whatever its equations then compute.
void CheckInertiaTriangle(YamlReader& m, const plant::VehicleParams& v) {
  const double I[3] = {v.Ixx_kgm2, v.Iyy_kgm2, v.Izz_kgm2};
  const char* const keys[3] = {"Ixx_kgm2", "Iyy_kgm2", "Izz_kgm2"};
  for (int i = 0; i < 3; ++i) {
    const double others = I[(i + 1) % 3] + I[(i + 2) % 3];
    if (I[i] > others * (1.0 + 1e-12)) {
      m.Fail(keys[i], "exceeds the sum of the other two principal moments (" +
                          std::to_string(others) + " kg m^2): no rigid body has these inertias");
    }
  }
}

void ReadVehicle(YamlReader m, plant::VehicleParams& v) {
  v.mass_kg = m.BoundedNumber("mass_kg", 1.0, 1e7, "a vehicle's mass, kg");
  v.span_m = m.BoundedNumber("span_m", 0.01, 1000.0, "a reference length, m");
  v.chord_m = m.BoundedNumber("chord_m", 0.01, 1000.0, "a reference length, m");
  v.ref_area_m2 = m.BoundedNumber("ref_area_m2", 1e-4, 1e6, "a reference area, m^2");
  const std::string inertia = "a vehicle's moment of inertia, kg m^2";
  v.Ixx_kgm2 = m.BoundedNumber("Ixx_kgm2", 1e-3, 1e10, inertia);
  v.Iyy_kgm2 = m.BoundedNumber("Iyy_kgm2", 1e-3, 1e10, inertia);
  v.Izz_kgm2 = m.BoundedNumber("Izz_kgm2", 1e-3, 1e10, inertia);
  v.gravity_mps2 = m.BoundedNumber("gravity_mps2", 0.1, 100.0, "a gravity, m/s^2");
  CheckInertiaTriangle(m, v);
  m.Finish();
}

void ReadUncertainty(YamlReader m, plant::ModelUncertainty& u) {
  const std::string factor = "a model uncertainty factor";
  u.Cl_factor = m.BoundedNumber("Cl_factor", 0.1, 10.0, factor);
  u.Cm_factor = m.BoundedNumber("Cm_factor", 0.1, 10.0, factor);
  u.Cn_factor = m.BoundedNumber("Cn_factor", 0.1, 10.0, factor);
  u.Ixx_factor = m.BoundedNumber("Ixx_factor", 0.1, 10.0, factor);
  u.Iyy_factor = m.BoundedNumber("Iyy_factor", 0.1, 10.0, factor);
  u.Izz_factor = m.BoundedNumber("Izz_factor", 0.1, 10.0, factor);
  u.mass_factor = m.BoundedNumber("mass_factor", 0.1, 10.0, factor);
  m.Finish();
}

void ReadAeroValidity(YamlReader m, plant::AeroValidity& a) {
  a.mach_min = m.BoundedNumber("mach_min", 0.01, 100.0, "a Mach number");
  a.mach_max = m.BoundedNumber("mach_max", 0.01, 100.0, "a Mach number");
  a.alpha_min_deg = m.BoundedNumber("alpha_min_deg", -90.0, 90.0, "an angle of attack, deg");
  a.alpha_max_deg = m.BoundedNumber("alpha_max_deg", -90.0, 90.0, "an angle of attack, deg");
  a.deflection_max_deg = m.BoundedNumber("deflection_max_deg", 0.1, 90.0, "a deflection, deg");
  if (a.mach_max <= a.mach_min) m.Fail("mach_max", "must be greater than mach_min");
  if (a.alpha_max_deg <= a.alpha_min_deg)
    m.Fail("alpha_max_deg", "must be greater than alpha_min_deg");
  m.Finish();
}

void ReadSteps(YamlReader m, SimulationSteps& s) {
  // 1 us is far below any step this model needs (its fastest mode, the 40 rad/s servo, wants
  // ~1 ms); a 1e-9 s step would run for days. 0.1 s is past RK4's stability for the body rates.
  s.plant_step_s = m.BoundedNumber("plant_step_s", 1e-6, 0.1, "an integration step, s");
  s.control_period_s = m.BoundedNumber("control_period_s", 1e-5, 1.0, "a control period, s");
  const double ratio = s.control_period_s / s.plant_step_s;
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6) {
    m.Fail("control_period_s", "must be a whole multiple of steps.plant_step_s");
  }
  if (ratio > 1000.0 + 1e-6) {
    m.Fail("control_period_s", "at most 1000 plant steps per control period, got " +
                                   std::to_string(std::lround(ratio)));
  }
  m.Finish();
}

std::vector<control::CommandStep> ReadSchedule(YamlReader& m, const std::string& key) {
  const std::vector<YamlReader> list = m.List(key);
  if (list.empty()) m.Fail(key, "expected a non-empty list of [t_s, value_deg] pairs");
  std::vector<control::CommandStep> steps;
  double last_t = -1e300;
  for (const YamlReader& item : list) {
    const std::vector<YamlReader> pair = item.AsList(2);
    const double t_s = pair[0].AsNumber();
    const double value_deg = pair[1].AsNumber();
    if (t_s <= last_t) item.FailHere("times must increase");
    if (t_s < 0.0) pair[0].FailHere("a time must be >= 0 s");
    if (std::abs(value_deg) > 180.0) pair[1].FailHere("an attitude must be within +-180 deg");
    last_t = t_s;
    steps.push_back({t_s, value_deg * hgv::kDegToRad});
  }
  return steps;
}

void ReadReference(YamlReader m, control::ReferenceProfile& r) {
  r.omega_n_radps = m.BoundedNumber("omega_n_radps", 1e-3, 1000.0, "a filter bandwidth, rad/s");
  r.channel[0] = ReadSchedule(m, "mu_deg");
  r.channel[1] = ReadSchedule(m, "alpha_deg");
  r.channel[2] = ReadSchedule(m, "beta_deg");
  m.Finish();
}

void ReadServo(YamlReader m, actuator::ServoParams& s) {
  s.bandwidth_radps = m.BoundedNumber("bandwidth_radps", 1e-3, 1e4, "a servo bandwidth, rad/s");
  s.position_limit_rad =
      m.BoundedNumber("position_limit_deg", 0.01, 90.0, "a surface deflection, deg") * kDegToRad;
  s.rate_limit_radps =
      m.BoundedNumber("rate_limit_degps", 0.01, 1e4, "a surface rate, deg/s") * kDegToRad;
  m.Finish();
}

void ReadNoise(YamlReader m, plant::NoiseParams& n) {
  n.enabled = m.Bool("enabled");
  const std::string sd = "a sensor's standard deviation";
  n.attitude_std_rad = m.BoundedNumber("attitude_std_deg", 0.0, 10.0, sd + ", deg") * kDegToRad;
  n.rate_std_radps = m.BoundedNumber("rate_std_degps", 0.0, 100.0, sd + ", deg/s") * kDegToRad;
  n.dynamic_pressure_std_Pa = m.BoundedNumber("dynamic_pressure_std_Pa", 0.0, 1e6, sd + ", Pa");
  n.mach_std = m.BoundedNumber("mach_std", 0.0, 10.0, sd);
  n.V_std_mps = m.BoundedNumber("V_std_mps", 0.0, 1000.0, sd + ", m/s");
  n.gamma_std_rad = m.BoundedNumber("gamma_std_deg", 0.0, 10.0, sd + ", deg") * kDegToRad;
  m.Finish();
}

void ReadGains(YamlReader m, control::ControllerGains& g) {
  g.k1 = m.Number("k1");
  g.k2 = m.Number("k2");
  g.r2 = m.Number("r2");
  g.eta1 = m.Number("eta1");
  g.eta2 = m.Number("eta2");
  g.r3 = m.Number("r3");
  g.dz2_source = m.Enum("dz2_source", kDz2Sources);
  g.r1_rule = m.Enum("r1_rule", kR1Rules);
  {
    YamlReader o = m.Map("observer");
    g.observer.l1 = o.Number("l1");
    g.observer.l2 = o.Number("l2");
    g.observer.l3 = o.Number("l3");
    g.observer.l4 = o.Number("l4");
    g.observer.l5 = o.Number("l5");
    g.observer.l6 = o.Number("l6");
    g.observer.p = o.Number("p");
    g.observer.L1 = o.Number("L1");
    g.observer.L2 = o.Number("L2");
    g.observer.max_substep_s = o.Number("max_substep_s");
    if (g.observer.max_substep_s < 0.0) o.Fail("max_substep_s", "must be >= 0 (0: one Euler step)");
    o.Finish();
  }
  {
    YamlReader d = m.Map("differentiator");
    g.differentiator.k1 = d.Number("k1");
    g.differentiator.k2 = d.Number("k2");
    g.differentiator.mu = d.Number("mu");
    g.differentiator.filter_tau_s = d.Number("filter_tau_s");
    g.differentiator.max_substep_s = d.PositiveNumber("max_substep_s");
    d.Finish();
  }
  m.Finish();
  try {
    control::ValidateGains(g, "controller");
  } catch (const std::invalid_argument& e) {
    throw ConfigError(m.file() + ": " + e.what());
  }
}

DispersionRange ReadRange(YamlReader& m, const std::string& key) {
  const std::vector<double> pair = m.Numbers(key, 2);
  const DispersionRange r{pair[0], pair[1]};
  if (!(r.min >= 0.1 && r.max >= r.min && r.max <= 10.0)) {
    m.Fail(key, "needs 0.1 <= min <= max <= 10 (a model uncertainty factor)");
  }
  return r;
}

void ReadMonteCarlo(YamlReader m, MonteCarloConfig& mc) {
  const std::uint64_t runs = m.Unsigned("runs");
  if (runs < 1 || runs > 100000) m.Fail("runs", "must be in 1..100000");
  mc.runs = static_cast<int>(runs);
  YamlReader d = m.Map("dispersion");
  mc.Cl = ReadRange(d, "Cl_factor");
  mc.Cm = ReadRange(d, "Cm_factor");
  mc.Cn = ReadRange(d, "Cn_factor");
  mc.Ixx = ReadRange(d, "Ixx_factor");
  mc.Iyy = ReadRange(d, "Iyy_factor");
  mc.Izz = ReadRange(d, "Izz_factor");
  mc.mass = ReadRange(d, "mass_factor");
  d.Finish();
  m.Finish();
}

std::vector<ControllerKind> ReadControllers(YamlReader& m) {
  std::vector<ControllerKind> kinds;
  for (const YamlReader& item : m.List("controllers"))
    kinds.push_back(item.AsEnum(kControllerKinds));
  if (kinds.empty())
    m.Fail("controllers", "expected a non-empty list of " + kControllerKinds.Names());
  return kinds;
}

}  // namespace

const char* ToString(ControllerKind kind) {
  return kControllerKinds.Name(kind);
}

namespace {

// The work a run implies, refused before anything is sized from it: a run of 1e12 s or a 1e-12 s
// substep parses, then allocates without end or runs for days.
constexpr double kMaxPlantSteps = 1e8;          // about 200 s of model-in-the-loop per controller
constexpr double kMaxSubstepsPerPeriod = 1000;  // observer / differentiator Euler substeps

void CheckRunWork(YamlReader& m, const ScenarioConfig& c) {
  const double plant_steps = c.duration_s / c.steps.plant_step_s;
  if (plant_steps > kMaxPlantSteps) {
    m.Map("scenario").Fail(
        "duration_s", "implies " + std::to_string(std::llround(plant_steps)) +
                          " plant steps (duration_s / steps.plant_step_s), more than the " +
                          std::to_string(std::llround(kMaxPlantSteps)) +
                          " a run may take: shorten the run or lengthen the step");
  }
  const double period_s = c.steps.control_period_s;
  const auto check_substeps = [&](YamlReader section, double max_substep_s) {
    if (max_substep_s <= 0.0) return;  // 0: one step per control period
    const double substeps = std::ceil(period_s / max_substep_s - 1e-9);
    if (substeps > kMaxSubstepsPerPeriod) {
      section.Fail("max_substep_s",
                   "implies " + std::to_string(std::llround(substeps)) +
                       " substeps per control period (steps.control_period_s / max_substep_s), "
                       "more than " + std::to_string(static_cast<int>(kMaxSubstepsPerPeriod)));
    }
  };
  YamlReader controller = m.Map("controller");
  check_substeps(controller.Map("observer"), c.gains.observer.max_substep_s);
  check_substeps(controller.Map("differentiator"), c.gains.differentiator.max_substep_s);
}

}  // namespace

ScenarioConfig ReadScenarioConfig(YamlReader m) {
  ScenarioConfig c;
  c.source_path = m.file();
  if (!m.IsMap()) m.FailHere("must be a mapping");
  {
    YamlReader s = m.Map("scenario");
    c.name = s.String("name");
    // An hour of flight is far beyond the glide this bench studies, and bounds the work.
    c.duration_s = s.BoundedNumber("duration_s", 1e-3, 3600.0, "a run's length, s");
    c.seed = s.Unsigned("seed");
    s.Finish();
  }
  ReadInitialState(m.Map("initial_state"), c.initial_state);
  ReadVehicle(m.Map("vehicle"), c.vehicle);
  ReadUncertainty(m.Map("uncertainty"), c.uncertainty);
  ReadAeroValidity(m.Map("aero_validity"), c.aero_validity);
  ReadSteps(m.Map("steps"), c.steps);
  ReadReference(m.Map("reference"), c.reference);
  ReadServo(m.Map("actuators"), c.servo);
  {
    YamlReader f = m.Map("faults");
    for (int i = 0; i < 3; ++i) c.faults[i] = config::ReadFault(f.Map(actuator::SurfaceName(i)));
    f.Finish();
  }
  ReadNoise(m.Map("noise"), c.noise);
  ReadGains(m.Map("controller"), c.gains);
  c.controllers = ReadControllers(m);
  ReadMonteCarlo(m.Map("monte_carlo"), c.monte_carlo);
  c.bench = m.OptionalMap("bench");
  m.Finish();
  CheckRunWork(m, c);
  return c;
}

ScenarioConfig ParseScenarioConfig(const std::string& yaml_text, const std::string& source_name) {
  return ReadScenarioConfig(YamlReader::Parse(yaml_text, source_name));
}

ScenarioConfig LoadScenarioConfig(const std::string& path) {
  return ReadScenarioConfig(YamlReader::LoadFile(path));
}

}  // namespace hgv::bench
