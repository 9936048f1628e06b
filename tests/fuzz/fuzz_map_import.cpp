// libFuzzer target: the obstacle-map import (issue 14) on arbitrary bytes — libpng decoding, the
// two-level check, connected components and their convex parts. It must never crash, hang or leak;
// bad input is refused only with crowdsight::sim::InputError naming the file.
#include <crowdsight/sim/dataset.hpp>
#include <crowdsight/sim/diagnostics.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {
[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_map_import: %s\n", what);
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace crowdsight::sim;
  GrayImage img;
  try {
    img = decode_png_gray(data, size, "fuzz.png");
  } catch (const InputError& e) {
    if (e.diagnostics().empty()) fail("InputError without diagnostics");
    for (const auto& d : e.diagnostics())
      if (d.file != "fuzz.png" || d.message.empty()) fail("diagnostic does not name the file");
    return 0;
  }
  if (img.rows <= 0 || img.cols <= 0 || img.pixels.size() != static_cast<std::size_t>(img.rows) * img.cols)
    fail("decoded image has inconsistent size");
  if (img.pixels.size() > 1'000'000) return 0;  // decoding was the point; keep iterations fast
  const MapLevels lv = map_levels(img);
  if (lv.levels < 1 || lv.levels > 256 || !(lv.other_fraction >= 0.0 && lv.other_fraction <= 1.0))
    fail("map_levels out of range");
  const MapImportDef def{static_cast<int>(data[size / 2] % 255), 1 + static_cast<int>(data[size - 1] % 3)};
  int count = 0;
  const auto label = label_components(img, def, count);
  const auto parts = obstacles_from_image(img, Homography(), def);
  std::vector<char> group_done(static_cast<std::size_t>(count), 0);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const int g = parts[i].group;
    if (g < 0 || g >= count) fail("part without a valid component");
    if (i > 0 && parts[i - 1].group != g) {
      if (group_done[static_cast<std::size_t>(g)]) fail("parts of a component are not consecutive");
      group_done[static_cast<std::size_t>(parts[i - 1].group)] = 1;
    }
    if (parts[i].vertices.size() != 4) fail("a part is not a quad");
  }
  if (count > 0 && parts.empty()) fail("components without parts");
  (void)label;
  return 0;
}
