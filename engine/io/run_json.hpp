#pragma once
// Evolution run files: the run configuration and the checkpoint (DESIGN.md § Files).
#include "evolution/strategy.hpp"
#include "io/json_fields.hpp"

namespace walklab::io {

Json to_json(const trial::TrialConfig& config);
trial::TrialConfig trial_config_from_json(const Field& f);

Json to_json(const evolution::RunConfig& config);
evolution::RunConfig run_config_from_json(const Field& root);

/// The whole state between two generations: exact (doubles round-trip), so a resumed run
/// continues bit for bit.
Json to_json(const evolution::RunState& state);
evolution::RunState run_state_from_json(const Field& root);

}  // namespace walklab::io
