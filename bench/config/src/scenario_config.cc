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

void ReadInitialState(YamlReader m, plant::PlantState& s) {
  s.x[plant::kX] = m.Number("x_m");
  s.x[plant::kY] = m.Number("y_m");
  s.x[plant::kH] = m.Number("altitude_m");
  s.x[plant::kV] = m.PositiveNumber("V_mps");
  s.x[plant::kGamma] = m.Number("gamma_deg") * hgv::kDegToRad;
  s.x[plant::kChi] = m.Number("chi_deg") * hgv::kDegToRad;
  s.x[plant::kMu] = m.Number("mu_deg") * hgv::kDegToRad;
  s.x[plant::kAlpha] = m.Number("alpha_deg") * hgv::kDegToRad;
  s.x[plant::kBeta] = m.Number("beta_deg") * hgv::kDegToRad;
  s.x[plant::kP] = m.Number("p_degps") * hgv::kDegToRad;
  s.x[plant::kQ] = m.Number("q_degps") * hgv::kDegToRad;
  s.x[plant::kR] = m.Number("r_degps") * hgv::kDegToRad;
  m.Finish();
}

void ReadVehicle(YamlReader m, plant::VehicleParams& v) {
  v.mass_kg = m.PositiveNumber("mass_kg");
  v.span_m = m.PositiveNumber("span_m");
  v.chord_m = m.PositiveNumber("chord_m");
  v.ref_area_m2 = m.PositiveNumber("ref_area_m2");
  v.Ixx_kgm2 = m.PositiveNumber("Ixx_kgm2");
  v.Iyy_kgm2 = m.PositiveNumber("Iyy_kgm2");
  v.Izz_kgm2 = m.PositiveNumber("Izz_kgm2");
  v.gravity_mps2 = m.PositiveNumber("gravity_mps2");
  m.Finish();
}

void ReadUncertainty(YamlReader m, plant::ModelUncertainty& u) {
  u.Cl_factor = m.PositiveNumber("Cl_factor");
  u.Cm_factor = m.PositiveNumber("Cm_factor");
  u.Cn_factor = m.PositiveNumber("Cn_factor");
  u.Ixx_factor = m.PositiveNumber("Ixx_factor");
  u.Iyy_factor = m.PositiveNumber("Iyy_factor");
  u.Izz_factor = m.PositiveNumber("Izz_factor");
  u.mass_factor = m.PositiveNumber("mass_factor");
  m.Finish();
}

void ReadAeroValidity(YamlReader m, plant::AeroValidity& a) {
  a.mach_min = m.PositiveNumber("mach_min");
  a.mach_max = m.PositiveNumber("mach_max");
  a.alpha_min_deg = m.Number("alpha_min_deg");
  a.alpha_max_deg = m.Number("alpha_max_deg");
  a.deflection_max_deg = m.PositiveNumber("deflection_max_deg");
  if (a.mach_max <= a.mach_min) m.Fail("mach_max", "must be greater than mach_min");
  if (a.alpha_max_deg <= a.alpha_min_deg)
    m.Fail("alpha_max_deg", "must be greater than alpha_min_deg");
  m.Finish();
}

void ReadSteps(YamlReader m, SimulationSteps& s) {
  s.plant_step_s = m.PositiveNumber("plant_step_s");
  s.control_period_s = m.PositiveNumber("control_period_s");
  const double ratio = s.control_period_s / s.plant_step_s;
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6) {
    m.Fail("control_period_s", "must be a whole multiple of steps.plant_step_s");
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
    last_t = t_s;
    steps.push_back({t_s, value_deg * hgv::kDegToRad});
  }
  return steps;
}

void ReadReference(YamlReader m, control::ReferenceProfile& r) {
  r.omega_n_radps = m.PositiveNumber("omega_n_radps");
  r.channel[0] = ReadSchedule(m, "mu_deg");
  r.channel[1] = ReadSchedule(m, "alpha_deg");
  r.channel[2] = ReadSchedule(m, "beta_deg");
  m.Finish();
}

void ReadServo(YamlReader m, actuator::ServoParams& s) {
  s.bandwidth_radps = m.PositiveNumber("bandwidth_radps");
  s.position_limit_rad = m.PositiveNumber("position_limit_deg") * hgv::kDegToRad;
  s.rate_limit_radps = m.PositiveNumber("rate_limit_degps") * hgv::kDegToRad;
  m.Finish();
}

void ReadNoise(YamlReader m, plant::NoiseParams& n) {
  n.enabled = m.Bool("enabled");
  auto non_negative = [&m](const std::string& key) {
    const double v = m.Number(key);
    if (v < 0.0) m.Fail(key, "must be >= 0");
    return v;
  };
  n.attitude_std_rad = non_negative("attitude_std_deg") * hgv::kDegToRad;
  n.rate_std_radps = non_negative("rate_std_degps") * hgv::kDegToRad;
  n.dynamic_pressure_std_Pa = non_negative("dynamic_pressure_std_Pa");
  n.mach_std = non_negative("mach_std");
  n.V_std_mps = non_negative("V_std_mps");
  n.gamma_std_rad = non_negative("gamma_std_deg") * hgv::kDegToRad;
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
  if (!(r.min > 0.0 && r.max >= r.min)) m.Fail(key, "needs 0 < min <= max");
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

ScenarioConfig ReadScenarioConfig(YamlReader m) {
  ScenarioConfig c;
  c.source_path = m.file();
  if (!m.IsMap()) m.FailHere("must be a mapping");
  {
    YamlReader s = m.Map("scenario");
    c.name = s.String("name");
    c.duration_s = s.PositiveNumber("duration_s");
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
  return c;
}

ScenarioConfig ParseScenarioConfig(const std::string& yaml_text, const std::string& source_name) {
  return ReadScenarioConfig(YamlReader::Parse(yaml_text, source_name));
}

ScenarioConfig LoadScenarioConfig(const std::string& path) {
  return ReadScenarioConfig(YamlReader::LoadFile(path));
}

}  // namespace hgv::bench
