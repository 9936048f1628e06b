// Obstacle-map PNGs decoded with libpng's simplified API (any bit depth, palette, interlacing,
// alpha), converted to gray by the maximum colour channel so that any marked colour counts.
#include <crowdsight/sim/dataset.hpp>
#include <crowdsight/sim/diagnostics.hpp>

#include <png.h>

#include <algorithm>
#include <fstream>
#include <iterator>

namespace crowdsight::sim {

GrayImage decode_png_gray(const std::uint8_t* data, std::size_t size, const std::string& name) {
  auto fail = [&](const std::string& m) { return InputError(Diagnostic{name, 0, "", m}); };
  if (size < 8 || png_sig_cmp(data, 0, 8) != 0) throw fail("not a PNG file");
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, data, size)) {
    const std::string why = image.message;
    png_image_free(&image);
    throw fail("cannot decode the PNG: " + why);
  }
  if (image.width == 0 || image.height == 0 || image.width > kMaxMapSide || image.height > kMaxMapSide ||
      static_cast<std::uint64_t>(image.width) * image.height > kMaxMapPixels) {
    png_image_free(&image);
    throw fail("PNG size " + std::to_string(image.width) + " x " + std::to_string(image.height) +
               " out of range (at most " + std::to_string(kMaxMapSide) + " per side, " +
               std::to_string(kMaxMapPixels) + " pixels)");
  }
  image.format = PNG_FORMAT_RGBA;  // alpha kept apart (not composited), then ignored
  std::vector<std::uint8_t> rgba(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, rgba.data(), 0, nullptr)) {
    const std::string why = image.message;
    png_image_free(&image);
    throw fail("corrupt PNG: " + why);
  }
  GrayImage img;
  img.rows = static_cast<int>(image.height);
  img.cols = static_cast<int>(image.width);
  img.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
  for (std::size_t i = 0; i < img.pixels.size(); ++i) {
    const std::uint8_t* px = &rgba[4 * i];
    img.pixels[i] = std::max({px[0], px[1], px[2]});
  }
  png_image_free(&image);
  return img;
}

GrayImage read_png_gray(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(Diagnostic{path, 0, "", "no such image file (or unreadable)"});
  const std::vector<std::uint8_t> d((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decode_png_gray(d.data(), d.size(), path);
}

}  // namespace crowdsight::sim
