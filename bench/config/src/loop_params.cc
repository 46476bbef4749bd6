#include "hgv/config/loop_params.h"

namespace hgv::bench {

loop::PlantParams PlantParamsOf(const ScenarioConfig& config, std::uint64_t noise_seed,
                                const plant::ModelUncertainty& uncertainty) {
  loop::PlantParams p;
  p.vehicle = config.vehicle;
  p.uncertainty = uncertainty;
  p.aero_validity = config.aero_validity;
  p.noise = config.noise;
  p.noise_seed = noise_seed;
  p.plant_step_s = config.steps.plant_step_s;
  p.control_period_s = config.steps.control_period_s;
  return p;
}

loop::PlantParams PlantParamsOf(const ScenarioConfig& config) {
  return PlantParamsOf(config, config.seed, config.uncertainty);
}

loop::ControllerParams ControllerParamsOf(const ScenarioConfig& config) {
  loop::ControllerParams p;
  p.gains = config.gains;
  p.vehicle = config.vehicle;
  p.aero_validity = config.aero_validity;
  p.reference = config.reference;
  p.control_period_s = config.steps.control_period_s;
  return p;
}

}  // namespace hgv::bench
