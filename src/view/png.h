// Screenshots: an 8-bit RGB image as a PNG file (zlib's deflate, no PNG library needed).
#pragma once

#include <cstdint>
#include <string>

namespace mm::view {

/// `rgb`: width * height * 3 bytes, rows top-down. Writes `path` through a temporary name, so
/// that a reader never sees half a file. Throws std::runtime_error naming the path.
void WritePng(const std::string& path, int width, int height, const std::uint8_t* rgb);

}  // namespace mm::view
