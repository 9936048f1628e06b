// libFuzzer target: eval::parse_experiment (the scenario loader with the predictor: and eval:
// sections) on arbitrary bytes. It must never crash, hang or leak; the only
// way to refuse input is crowdsight::sim::InputError, and every diagnostic must name the file.
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {
[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_scenario_loader: %s\n", what);
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace crowdsight::sim;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const crowdsight::eval::Experiment x = crowdsight::eval::parse_experiment(text, "fuzz.yaml");
    const Scenario& s = x.scenario;
    // An accepted scenario passes its own semantic checks again (validate is pure).
    if (!validate_scenario(s).empty()) fail("accepted scenario fails validate_scenario");
    if (!(s.dt > 0) || !(s.duration > 0) || s.lidar.rays < 1 || !(s.lidar.range_max > 0))
      fail("accepted scenario has an invalid dt/duration/lidar");
  } catch (const InputError& e) {
    if (e.diagnostics().empty()) fail("InputError without diagnostics");
    for (const auto& d : e.diagnostics()) {
      if (d.file != "fuzz.yaml") fail("diagnostic does not name the file");
      if (d.message.empty()) fail("diagnostic without a message");
      if (d.line < 0) fail("negative line");
    }
  }
  // Any other exception escapes and libFuzzer reports it as a crash.
  return 0;
}
