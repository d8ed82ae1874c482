#pragma once
// Reading a PNG's pixels for checks on screenshots: 8-bit RGB or RGBA, not interlaced (what
// headless Chromium writes). Inflates IDAT with Boost.Iostreams' zlib and undoes the filters.
#include <boost/iostreams/copy.hpp>
#include <boost/iostreams/filter/zlib.hpp>
#include <boost/iostreams/filtering_stream.hpp>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pngtest {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3
  const uint8_t* at(int x, int y) const { return &rgb[3 * (size_t(y) * width + x)]; }
};

inline uint32_t be32(const std::string& s, size_t at) {
  return uint32_t(uint8_t(s[at])) << 24 | uint32_t(uint8_t(s[at + 1])) << 16 |
         uint32_t(uint8_t(s[at + 2])) << 8 | uint32_t(uint8_t(s[at + 3]));
}

inline Image readPng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string f = ss.str();
  if (f.size() < 8 || f.compare(1, 3, "PNG") != 0) throw std::runtime_error(path + ": not a PNG");
  Image img;
  int channels = 0;
  std::string idat;
  for (size_t at = 8; at + 8 <= f.size();) {
    const uint32_t len = be32(f, at);
    const std::string type = f.substr(at + 4, 4);
    if (type == "IHDR") {
      img.width = int(be32(f, at + 8));
      img.height = int(be32(f, at + 12));
      const int depth = uint8_t(f[at + 16]), color = uint8_t(f[at + 17]);
      if (depth != 8 || (color != 2 && color != 6) || f[at + 20] != 0)
        throw std::runtime_error(path + ": only 8-bit RGB(A) non-interlaced PNGs are read");
      channels = color == 2 ? 3 : 4;
    } else if (type == "IDAT") {
      idat += f.substr(at + 8, len);
    }
    at += 12 + len;
  }
  namespace io = boost::iostreams;
  std::stringstream packed(idat), raw;
  io::filtering_istream z;
  z.push(io::zlib_decompressor());
  z.push(packed);
  io::copy(z, raw);
  const std::string d = raw.str();
  const size_t stride = size_t(img.width) * channels;
  if (d.size() < (stride + 1) * img.height) throw std::runtime_error(path + ": short image data");
  std::vector<uint8_t> prev(stride, 0), cur(stride);
  img.rgb.resize(size_t(img.width) * img.height * 3);
  for (int y = 0; y < img.height; ++y) {
    const uint8_t filter = uint8_t(d[y * (stride + 1)]);
    for (size_t i = 0; i < stride; ++i) {
      const int x = uint8_t(d[y * (stride + 1) + 1 + i]);
      const int a = i >= size_t(channels) ? cur[i - channels] : 0, b = prev[i],
                c = i >= size_t(channels) ? prev[i - channels] : 0;
      int v = x;
      if (filter == 1) v = x + a;
      if (filter == 2) v = x + b;
      if (filter == 3) v = x + (a + b) / 2;
      if (filter == 4) {
        const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
        v = x + (pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
      }
      cur[i] = uint8_t(v & 0xff);
    }
    for (int px = 0; px < img.width; ++px)
      for (int ch = 0; ch < 3; ++ch)
        img.rgb[3 * (size_t(y) * img.width + px) + ch] = cur[size_t(px) * channels + ch];
    prev = cur;
  }
  return img;
}

// pixels within `tol` (per channel) of the colour 0xRRGGBB in the rectangle [0, w) x [0, h)
inline int countColour(const Image& img, uint32_t rgb, int w, int h, int tol = 24) {
  const int r = rgb >> 16 & 0xff, g = rgb >> 8 & 0xff, b = rgb & 0xff;
  int n = 0;
  for (int y = 0; y < std::min(h, img.height); ++y)
    for (int x = 0; x < std::min(w, img.width); ++x) {
      const uint8_t* p = img.at(x, y);
      if (std::abs(p[0] - r) <= tol && std::abs(p[1] - g) <= tol && std::abs(p[2] - b) <= tol) ++n;
    }
  return n;
}

}  // namespace pngtest
