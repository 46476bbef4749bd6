#pragma once
// The loop core's parameters (bench/loop) taken from a scenario: one place that says which
// scenario value feeds which step, for the model-in-the-loop runner, the participants and the
// launcher's recorder alike.

#include <cstdint>

#include "hgv/config/scenario_config.h"
#include "hgv/loop/controller_stepper.h"
#include "hgv/loop/plant_stepper.h"
#include "hgv/loop/run_record.h"

namespace hgv::bench {

// The plant flying `uncertainty`, measured with noise seeded by noise_seed.
loop::PlantParams PlantParamsOf(const ScenarioConfig& config, std::uint64_t noise_seed,
                                const plant::ModelUncertainty& uncertainty);
// The configured plant: the scenario's seed and uncertainty.
loop::PlantParams PlantParamsOf(const ScenarioConfig& config);
loop::ControllerParams ControllerParamsOf(const ScenarioConfig& config);

}  // namespace hgv::bench
