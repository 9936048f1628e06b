// Recorded datasets from the eval side. sim::load_scenario already resolves a scenario's `dataset:`
// (sim decodes map.png with libpng); this adds an OpenCV reader for map images in any format OpenCV
// knows, for scenarios built in code.
#pragma once

#include <crowdsight/sim/dataset.hpp>
#include <crowdsight/sim/scenario.hpp>

#include <string>

namespace crowdsight::eval {

/// Decode any image OpenCV reads into 8-bit gray. Throws sim::InputError naming the file.
sim::GrayImage read_gray_image(const std::string& path);

/// Load the scenario's `dataset:` if not done yet (sim::load_dataset). Throws sim::InputError.
void resolve_dataset(sim::Scenario& scenario);

/// sim::load_scenario (which resolves the dataset).
sim::Scenario load_scenario_resolved(const std::string& path);

}  // namespace crowdsight::eval
