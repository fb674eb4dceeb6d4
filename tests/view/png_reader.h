// Reads the PNGs the viewer writes (8-bit RGB, unfiltered rows) for the tests' pixel checks;
// anything else is a failure, not a best effort.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

#include "common/files.h"

namespace mm::test {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< rows top-down
  std::string error;              ///< non-empty: not read
  const std::uint8_t* at(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
};

inline RgbImage ReadPng(const std::string& path) {
  RgbImage image;
  const std::string file = ReadFile(path);
  auto u32 = [&](std::size_t at) {
    return (std::uint32_t(std::uint8_t(file[at])) << 24) | (std::uint32_t(std::uint8_t(file[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(file[at + 2])) << 8) | std::uint32_t(std::uint8_t(file[at + 3]));
  };
  if (file.size() < 8 || file.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) {
    image.error = path + ": not a PNG";
    return image;
  }
  std::string idat;
  for (std::size_t at = 8; at + 12 <= file.size();) {
    const std::uint32_t length = u32(at);
    const std::string type = file.substr(at + 4, 4);
    if (at + 12 + length > file.size()) break;
    const std::string data = file.substr(at + 8, length);
    const uLong crc = crc32(crc32(0L, nullptr, 0), reinterpret_cast<const Bytef*>(file.data() + at + 4), 4 + length);
    if (crc != u32(at + 8 + length)) {
      image.error = path + ": bad CRC in " + type;
      return image;
    }
    if (type == "IHDR") {
      image.width = static_cast<int>(u32(at + 8));
      image.height = static_cast<int>(u32(at + 12));
      if (data[8] != 8 || data[9] != 2) {
        image.error = path + ": not 8-bit RGB";
        return image;
      }
    } else if (type == "IDAT") {
      idat += data;
    }
    at += 12 + length;
  }
  const std::size_t row = static_cast<std::size_t>(image.width) * 3;
  std::vector<std::uint8_t> raw((row + 1) * image.height);
  uLongf size = raw.size();
  if (uncompress(raw.data(), &size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) != Z_OK ||
      size != raw.size()) {
    image.error = path + ": image data does not inflate to " + std::to_string(raw.size()) + " bytes";
    return image;
  }
  image.rgb.resize(row * image.height);
  for (int y = 0; y < image.height; ++y) {
    if (raw[y * (row + 1)] != 0) {
      image.error = path + ": row filter " + std::to_string(raw[y * (row + 1)]) + " (expected 0)";
      return image;
    }
    std::copy_n(raw.begin() + y * (row + 1) + 1, row, image.rgb.begin() + y * row);
  }
  return image;
}

}  // namespace mm::test
