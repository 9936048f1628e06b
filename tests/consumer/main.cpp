// Links against the installed crowdsight::predictor and runs one frame.
#include <crowdsight/predictor/costmap.hpp>
#include <crowdsight/predictor/predictor.hpp>

#include <cstdio>
#include <vector>

int main() {
  crowdsight::predictor::Predictor p;
  crowdsight::predictor::Scan scan;
  scan.angle_increment = 0.0174532925;
  scan.ranges.assign(360, 3.0f);
  std::vector<crowdsight::predictor::Track> tracks = {{1, {1.0, 0.0}, {1.0, 0.0}}};
  p.update(0.0, {}, tracks, scan);
  const auto map = crowdsight::predictor::rasterize(p.predictions(), {});
  std::printf("consumer ok: %zu predictions, %zu cells\n", p.predictions().size(), map.cells.size());
  return p.diagnostics().frame_rejected ? 1 : 0;
}
