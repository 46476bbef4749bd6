#pragma once
// The scenario a run executes, loaded from one YAML file (default config/paper.yaml). Every default
// NOTES.md fixes is a value in the file; the loader rejects missing keys, unknown keys, wrong types
// and out-of-range values with a ConfigError naming the file, the key path and the line.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hgv/actuator/fault_profile.h"
#include "hgv/actuator/servo_model.h"
#include "hgv/config/config_error.h"
#include "hgv/config/yaml_reader.h"
#include "hgv/controller/gains.h"
#include "hgv/controller/reference_generator.h"
#include "hgv/loop/controller_kind.h"
#include "hgv/plant/aerodynamics.h"
#include "hgv/plant/measurement.h"
#include "hgv/plant/state.h"
#include "hgv/plant/vehicle_params.h"

namespace hgv::bench {

// The one config error type (hgv/config/config_error.h), under the name its callers use.
using config::ConfigError;

struct SimulationSteps {
  double plant_step_s = 0.001;
  double control_period_s = 0.001;  // a multiple of plant_step_s
};

// Uniform dispersion ranges of a Monte Carlo run (NOTES.md: each factor in [0.8, 1.2]).
struct DispersionRange {
  double min = 1.0;
  double max = 1.0;
};
struct MonteCarloConfig {
  int runs = 200;  // paired runs of the default report (the headline), >= 1
  DispersionRange Cl, Cm, Cn, Ixx, Iyy, Izz, mass;
};

const char* ToString(ControllerKind kind);  // "proposed" / "baseline"

struct ScenarioConfig {
  std::string source_path;  // the file it came from
  std::string name;
  double duration_s = 20.0;
  std::uint64_t seed = 1;

  plant::PlantState initial_state;
  plant::VehicleParams vehicle;         // nominal: what the controller knows
  plant::ModelUncertainty uncertainty;  // what the plant flies
  plant::AeroValidity aero_validity;
  SimulationSteps steps;
  control::ReferenceProfile reference;
  actuator::ServoParams servo;
  std::array<actuator::SurfaceFault, 3> faults;  // [aileron, elevator, rudder]
  plant::NoiseParams noise;
  control::ControllerGains gains;  // shared by both controllers; use_observer set per run
  std::vector<ControllerKind> controllers;
  MonteCarloConfig monte_carlo;

  // The `bench:` section (DDS participants, CAN, real time), read by ParseBenchConfig
  // (bench_config.h); an empty mapping if the file (and what it extends) has none.
  config::YamlReader bench{YAML::Node(YAML::NodeType::Map), ""};
};

// Throws ConfigError.
ScenarioConfig LoadScenarioConfig(const std::string& path);
ScenarioConfig ParseScenarioConfig(const std::string& yaml_text, const std::string& source_name);
// The scenario document viewed by `document` (a whole file, or the plan's `scenario:`).
ScenarioConfig ReadScenarioConfig(config::YamlReader document);

}  // namespace hgv::bench
