#include <crowdsight/eval/dataset_map.hpp>
#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <opencv2/imgcodecs.hpp>

#include <cstring>
#include <filesystem>

namespace crowdsight::eval {

sim::GrayImage read_gray_image(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw sim::InputError(sim::Diagnostic{path, 0, "", "no such image file"});
  const cv::Mat m = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (m.empty() || m.type() != CV_8UC1)
    throw sim::InputError(sim::Diagnostic{path, 0, "", "cannot decode the image (expected an 8-bit PNG)"});
  sim::GrayImage img;
  img.rows = m.rows;
  img.cols = m.cols;
  img.pixels.resize(static_cast<std::size_t>(m.rows) * m.cols);
  for (int r = 0; r < m.rows; ++r)
    std::memcpy(img.pixels.data() + static_cast<std::size_t>(r) * m.cols, m.ptr(r), m.cols);
  return img;
}

void resolve_dataset(sim::Scenario& s) {
  sim::load_dataset(s);
}

sim::Scenario load_scenario_resolved(const std::string& path) {
  sim::Scenario s = sim::load_scenario(path);
  resolve_dataset(s);
  return s;
}

}  // namespace crowdsight::eval
