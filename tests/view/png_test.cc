// WritePng: what the test reader (and any PNG reader) gets back is the image written.
#include "view/png.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/files.h"
#include "view/png_reader.h"

namespace {

TEST(Png, RoundTripsAnOddSizedImage) {
  const int w = 37, h = 11;  // odd width: rows are not 4-byte aligned
  std::vector<std::uint8_t> rgb(w * h * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i * 7 + i / 3);
  const auto dir = mm::test::CleanTempPath("mm_png_", "round_trip");
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "a.png").string();
  mm::view::WritePng(path, w, h, rgb.data());
  const mm::test::RgbImage back = mm::test::ReadPng(path);
  ASSERT_EQ(back.error, "");
  EXPECT_EQ(back.width, w);
  EXPECT_EQ(back.height, h);
  EXPECT_EQ(back.rgb, rgb);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::filesystem::remove_all(dir);
}

TEST(Png, UnwritablePathNamesIt) {
  std::vector<std::uint8_t> rgb(4 * 4 * 3, 0);
  try {
    mm::view::WritePng("/nonexistent-folder/x.png", 4, 4, rgb.data());
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/x.png"), std::string::npos) << e.what();
  }
}

}  // namespace
