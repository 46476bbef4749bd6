#include "hgv/config/scenario_config.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "hgv/config/yaml_reader.h"
#include "hgv/actuator/fault_profile.h"

namespace hgv::bench {

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

void ReadInitialState(YamlMap m, plant::PlantState& s) {
  s.x[plant::kX] = m.Number("x_m");
  s.x[plant::kY] = m.Number("y_m");
  s.x[plant::kH] = m.Number("altitude_m");
  s.x[plant::kV] = m.PositiveNumber("V_mps");
  s.x[plant::kGamma] = m.Number("gamma_deg") * kDegToRad;
  s.x[plant::kChi] = m.Number("chi_deg") * kDegToRad;
  s.x[plant::kMu] = m.Number("mu_deg") * kDegToRad;
  s.x[plant::kAlpha] = m.Number("alpha_deg") * kDegToRad;
  s.x[plant::kBeta] = m.Number("beta_deg") * kDegToRad;
  s.x[plant::kP] = m.Number("p_degps") * kDegToRad;
  s.x[plant::kQ] = m.Number("q_degps") * kDegToRad;
  s.x[plant::kR] = m.Number("r_degps") * kDegToRad;
  m.Finish();
}

void ReadVehicle(YamlMap m, plant::VehicleParams& v) {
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

void ReadUncertainty(YamlMap m, plant::ModelUncertainty& u) {
  u.Cl_factor = m.PositiveNumber("Cl_factor");
  u.Cm_factor = m.PositiveNumber("Cm_factor");
  u.Cn_factor = m.PositiveNumber("Cn_factor");
  u.Ixx_factor = m.PositiveNumber("Ixx_factor");
  u.Iyy_factor = m.PositiveNumber("Iyy_factor");
  u.Izz_factor = m.PositiveNumber("Izz_factor");
  u.mass_factor = m.PositiveNumber("mass_factor");
  m.Finish();
}

void ReadAeroValidity(YamlMap m, plant::AeroValidity& a) {
  a.mach_min = m.PositiveNumber("mach_min");
  a.mach_max = m.PositiveNumber("mach_max");
  a.alpha_min_deg = m.Number("alpha_min_deg");
  a.alpha_max_deg = m.Number("alpha_max_deg");
  a.deflection_max_deg = m.PositiveNumber("deflection_max_deg");
  if (a.mach_max <= a.mach_min) m.Fail("mach_max", "must be greater than mach_min");
  if (a.alpha_max_deg <= a.alpha_min_deg) m.Fail("alpha_max_deg", "must be greater than alpha_min_deg");
  m.Finish();
}

void ReadSteps(YamlMap m, SimulationSteps& s) {
  s.plant_step_s = m.PositiveNumber("plant_step_s");
  s.control_period_s = m.PositiveNumber("control_period_s");
  const double ratio = s.control_period_s / s.plant_step_s;
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6) {
    m.Fail("control_period_s", "must be a whole multiple of steps.plant_step_s");
  }
  m.Finish();
}

std::vector<control::CommandStep> ReadSchedule(YamlMap& m, const std::string& key) {
  const YAML::Node list = m.Node(key);
  if (!list.IsSequence() || list.size() == 0) {
    m.Fail(key, "expected a non-empty list of [t_s, value_deg] pairs");
  }
  std::vector<control::CommandStep> steps;
  double last_t = -1e300;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string item = m.KeyPath(key) + "[" + std::to_string(i) + "]";
    const YAML::Node pair = list[i];
    if (!pair.IsSequence() || pair.size() != 2) {
      throw ConfigError(m.file() + ":" + std::to_string(pair.Mark().line + 1) + ": " + item +
                        ": expected [t_s, value_deg]");
    }
    const double t_s = NodeNumber(pair[0], item + "[0]", m.file());
    const double value_deg = NodeNumber(pair[1], item + "[1]", m.file());
    if (t_s <= last_t) {
      throw ConfigError(m.file() + ":" + std::to_string(pair.Mark().line + 1) + ": " + item +
                        ": times must increase");
    }
    last_t = t_s;
    steps.push_back({t_s, value_deg * kDegToRad});
  }
  return steps;
}

void ReadReference(YamlMap m, control::ReferenceProfile& r) {
  r.omega_n_radps = m.PositiveNumber("omega_n_radps");
  r.channel[0] = ReadSchedule(m, "mu_deg");
  r.channel[1] = ReadSchedule(m, "alpha_deg");
  r.channel[2] = ReadSchedule(m, "beta_deg");
  m.Finish();
}

void ReadServo(YamlMap m, actuator::ServoParams& s) {
  s.bandwidth_radps = m.PositiveNumber("bandwidth_radps");
  s.position_limit_rad = m.PositiveNumber("position_limit_deg") * kDegToRad;
  s.rate_limit_radps = m.PositiveNumber("rate_limit_degps") * kDegToRad;
  m.Finish();
}

actuator::PiecewiseRamp ReadRamp(YamlMap m, double scale) {
  actuator::PiecewiseRamp r;
  r.before = m.Number("before") * scale;
  r.start_value = m.Number("start") * scale;
  r.end_value = m.Number("end") * scale;
  r.t_start_s = m.Number("t_start_s");
  r.t_end_s = m.Number("t_end_s");
  if (r.t_end_s < r.t_start_s) m.Fail("t_end_s", "must be >= t_start_s");
  m.Finish();
  return r;
}

actuator::SurfaceFault ReadFault(YamlMap m) {
  actuator::SurfaceFault f;
  const std::string mode = m.String("mode");
  if (mode == "none") {
    f.mode = actuator::FaultMode::kNone;
  } else if (mode == "gain_bias") {
    f.mode = actuator::FaultMode::kGainBias;
    f.gain = ReadRamp(m.Map("gain"), 1.0);
    f.bias_rad = ReadRamp(m.Map("bias_deg"), kDegToRad);
    for (double g : {f.gain.before, f.gain.start_value, f.gain.end_value}) {
      if (!(g > 0.0 && g <= 1.0)) m.Fail("gain", "lambda must lie in (0, 1] (eq. 14)");
    }
  } else if (mode == "stuck") {
    f.mode = actuator::FaultMode::kStuck;
    f.t_start_s = m.Number("t_start_s");
    if (m.Has("position_deg")) {
      f.stuck_at_given_position = true;
      f.stuck_position_rad = m.Number("position_deg") * kDegToRad;
    }
  } else if (mode == "floating") {
    f.mode = actuator::FaultMode::kFloating;
    f.t_start_s = m.Number("t_start_s");
    f.floating_time_constant_s = m.PositiveNumber("time_constant_s");
  } else {
    m.Fail("mode", "unknown fault mode '" + mode + "' (none, gain_bias, stuck, floating)");
  }
  m.Finish();
  return f;
}

void ReadNoise(YamlMap m, plant::NoiseParams& n) {
  n.enabled = m.Bool("enabled");
  auto non_negative = [&m](const std::string& key) {
    const double v = m.Number(key);
    if (v < 0.0) m.Fail(key, "must be >= 0");
    return v;
  };
  n.attitude_std_rad = non_negative("attitude_std_deg") * kDegToRad;
  n.rate_std_radps = non_negative("rate_std_degps") * kDegToRad;
  n.dynamic_pressure_std_Pa = non_negative("dynamic_pressure_std_Pa");
  n.mach_std = non_negative("mach_std");
  n.V_std_mps = non_negative("V_std_mps");
  n.gamma_std_rad = non_negative("gamma_std_deg") * kDegToRad;
  m.Finish();
}

control::Dz2Source ParseDz2Source(YamlMap& m) {
  const std::string s = m.String("dz2_source");
  if (s == "fixed_time_differentiator") return control::Dz2Source::kFixedTimeDifferentiator;
  if (s == "filtered_derivative") return control::Dz2Source::kFilteredDerivative;
  if (s == "observer_direct") return control::Dz2Source::kObserverDirect;
  m.Fail("dz2_source",
         "unknown value '" + s +
             "' (fixed_time_differentiator, filtered_derivative, observer_direct)");
}

void ReadGains(YamlMap m, control::ControllerGains& g) {
  g.k1 = m.Number("k1");
  g.k2 = m.Number("k2");
  g.r2 = m.Number("r2");
  g.eta1 = m.Number("eta1");
  g.eta2 = m.Number("eta2");
  g.r3 = m.Number("r3");
  g.dz2_source = ParseDz2Source(m);
  {
    const std::string rule = m.String("r1_rule");
    if (rule == "paper") {
      g.r1_rule = control::R1Rule::kPaper;
    } else if (rule == "homogeneous") {
      g.r1_rule = control::R1Rule::kHomogeneous;
    } else {
      m.Fail("r1_rule", "unknown value '" + rule + "' (paper, homogeneous)");
    }
  }
  {
    YamlMap o = m.Map("observer");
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
    YamlMap d = m.Map("differentiator");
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

DispersionRange ReadRange(YamlMap& m, const std::string& key) {
  const YAML::Node pair = m.Node(key);
  if (!pair.IsSequence() || pair.size() != 2) m.Fail(key, "expected [min, max]");
  DispersionRange r{NodeNumber(pair[0], m.KeyPath(key) + "[0]", m.file()),
                    NodeNumber(pair[1], m.KeyPath(key) + "[1]", m.file())};
  if (!(r.min > 0.0 && r.max >= r.min)) m.Fail(key, "needs 0 < min <= max");
  return r;
}

void ReadMonteCarlo(YamlMap m, MonteCarloConfig& mc) {
  YamlMap d = m.Map("dispersion");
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

std::vector<ControllerKind> ReadControllers(YamlMap& m) {
  const YAML::Node list = m.Node("controllers");
  if (!list.IsSequence() || list.size() == 0) {
    m.Fail("controllers", "expected a non-empty list of 'proposed' and/or 'baseline'");
  }
  std::vector<ControllerKind> kinds;
  for (const auto& item : list) {
    const std::string s = item.IsScalar() ? item.Scalar() : "";
    if (s == "proposed") {
      kinds.push_back(ControllerKind::kProposed);
    } else if (s == "baseline") {
      kinds.push_back(ControllerKind::kBaseline);
    } else {
      m.Fail("controllers", "unknown controller '" + s + "' (proposed, baseline)");
    }
  }
  return kinds;
}

}  // namespace

const char* ToString(ControllerKind kind) {
  return kind == ControllerKind::kProposed ? "proposed" : "baseline";
}

ScenarioConfig ParseScenarioConfig(const std::string& yaml_text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source_name + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " +
                      e.msg);
  }
  ScenarioConfig c;
  c.source_path = source_name;
  YamlMap m(root, "", source_name);
  {
    YamlMap s = m.Map("scenario");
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
    YamlMap f = m.Map("faults");
    for (int i = 0; i < 3; ++i) c.faults[i] = ReadFault(f.Map(actuator::SurfaceName(i)));
    f.Finish();
  }
  ReadNoise(m.Map("noise"), c.noise);
  ReadGains(m.Map("controller"), c.gains);
  c.controllers = ReadControllers(m);
  ReadMonteCarlo(m.Map("monte_carlo"), c.monte_carlo);
  if (m.Has("bench")) {
    c.bench = m.Node("bench");
  }
  m.Finish();
  return c;
}

ScenarioConfig LoadScenarioConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the config file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseScenarioConfig(text.str(), path);
}

}  // namespace hgv::bench
