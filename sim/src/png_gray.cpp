// A minimal PNG reader for dataset obstacle maps: non-interlaced, 8-bit, gray / gray+alpha / RGB /
// RGBA (converted to gray by the maximum channel, so any marked colour counts). zlib inflates.
#include <crowdsight/sim/dataset.hpp>
#include <crowdsight/sim/diagnostics.hpp>

#include <zlib.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>

namespace crowdsight::sim {

namespace {
std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}
int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}
}  // namespace

GrayImage read_png_gray(const std::string& path) {
  auto fail = [&](const std::string& m) { return InputError(Diagnostic{path, 0, "", m}); };
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail("no such image file (or unreadable)");
  const std::vector<unsigned char> d((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (d.size() < 8 || !std::equal(sig, sig + 8, d.begin())) throw fail("not a PNG file");
  std::uint32_t w = 0, h = 0;
  int depth = 0, color = -1, interlace = 0;
  std::vector<unsigned char> idat;
  for (std::size_t i = 8; i + 12 <= d.size();) {
    const std::uint32_t n = be32(&d[i]);
    if (i + 12 + n > d.size()) throw fail("truncated PNG chunk");
    const std::string type(d.begin() + static_cast<long>(i) + 4, d.begin() + static_cast<long>(i) + 8);
    const unsigned char* p = &d[i + 8];
    if (type == "IHDR" && n >= 13) {
      w = be32(p), h = be32(p + 4), depth = p[8], color = p[9], interlace = p[12];
    } else if (type == "IDAT") {
      idat.insert(idat.end(), p, p + n);
    } else if (type == "IEND") {
      break;
    }
    i += 12 + n;
  }
  const int channels = color == 0 ? 1 : color == 4 ? 2 : color == 2 ? 3 : color == 6 ? 4 : 0;
  if (channels == 0 || depth != 8 || interlace != 0)
    throw fail("unsupported PNG (need 8-bit gray, gray+alpha, RGB or RGBA, non-interlaced)");
  if (w == 0 || h == 0 || w > 20000 || h > 20000) throw fail("PNG size out of range");
  const std::size_t stride = static_cast<std::size_t>(w) * channels;
  std::vector<unsigned char> raw((stride + 1) * h);
  uLongf len = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &len, idat.data(), static_cast<uLong>(idat.size())) != Z_OK || len != raw.size())
    throw fail("corrupt PNG image data");
  GrayImage img;
  img.rows = static_cast<int>(h);
  img.cols = static_cast<int>(w);
  img.pixels.resize(static_cast<std::size_t>(w) * h);
  std::vector<unsigned char> prev(stride, 0), cur(stride);
  for (std::uint32_t r = 0; r < h; ++r) {
    const unsigned char* line = &raw[r * (stride + 1)];
    const int filter = line[0];
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= static_cast<std::size_t>(channels) ? cur[x - channels] : 0, b = prev[x],
                c = x >= static_cast<std::size_t>(channels) ? prev[x - channels] : 0;
      int v = line[1 + x];
      switch (filter) {
        case 0:
          break;
        case 1:
          v += a;
          break;
        case 2:
          v += b;
          break;
        case 3:
          v += (a + b) / 2;
          break;
        case 4:
          v += paeth(a, b, c);
          break;
        default:
          throw fail("corrupt PNG (bad filter type)");
      }
      cur[x] = static_cast<unsigned char>(v & 0xff);
    }
    for (std::uint32_t c = 0; c < w; ++c) {
      const unsigned char* px = &cur[static_cast<std::size_t>(c) * channels];
      const int colour = channels >= 3 ? 3 : 1;
      img.pixels[static_cast<std::size_t>(r) * w + c] = *std::max_element(px, px + colour);
    }
    std::swap(prev, cur);
  }
  return img;
}

}  // namespace crowdsight::sim
