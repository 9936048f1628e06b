// Scenario-side import of recorded datasets: decodes a dataset's map image (OpenCV, which sim/ does
// not link) and hands it to sim::load_dataset. Call resolve_dataset() on every loaded scenario
// before building a World from it (World refuses an unresolved dataset).
#pragma once

#include <crowdsight/sim/dataset.hpp>
#include <crowdsight/sim/scenario.hpp>

#include <string>

namespace crowdsight::eval {

/// Decode any image OpenCV reads into 8-bit gray. Throws sim::InputError naming the file.
sim::GrayImage read_gray_image(const std::string& path);

/// Load the scenario's `dataset:` (tracks, map obstacles, bounds, duration). No-op for a scenario
/// without one or already resolved. An ewap dataset without map.png (and no explicit `map:`) gets
/// no map obstacles; an explicit `map:` that cannot be read is an error. Throws sim::InputError.
void resolve_dataset(sim::Scenario& scenario);

/// sim::load_scenario followed by resolve_dataset.
sim::Scenario load_scenario_resolved(const std::string& path);

}  // namespace crowdsight::eval
