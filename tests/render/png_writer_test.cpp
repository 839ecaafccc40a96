// PNG frames: what encode_png writes reads back, pixel for pixel, right way
// up; write_file_atomically leaves either the whole file or nothing.
#include "render/png_encoder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/util/atomic_file.hpp"
#include "core/util/atomic_file.hpp"
#include "png_read.hpp"

namespace {

namespace fs = std::filesystem;

class PngWriterTest : public ::testing::Test {
 protected:
  PngWriterTest() {
    dir_ = fs::temp_directory_path() / ("png_writer_test." + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  ~PngWriterTest() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// An odd-sized image with distinct rows and columns, GL order (bottom row
// first): pixel (x, gl_row) = (x, gl_row, x ^ gl_row, 255).
std::vector<std::uint8_t> pattern(int w, int h) {
  std::vector<std::uint8_t> rgba(static_cast<size_t>(w * h * 4));
  for (int r = 0; r < h; ++r) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &rgba[static_cast<size_t>((r * w + x) * 4)];
      p[0] = static_cast<std::uint8_t>(x);
      p[1] = static_cast<std::uint8_t>(r);
      p[2] = static_cast<std::uint8_t>(x ^ r);
      p[3] = 255;
    }
  }
  return rgba;
}

TEST_F(PngWriterTest, RoundTripsAndFlipsToTopRowFirst) {
  const int w = 37, h = 23;
  std::vector<std::uint8_t> png;
  mm::render::encode_png(pattern(w, h).data(), w, h, png);
  const std::string path = (dir_ / "a.png").string();
  mm::write_file_atomically(path.c_str(), png.data(), png.size());

  const mm::test::Image img = mm::test::read_png(path);
  ASSERT_TRUE(img.error.empty()) << img.error;
  ASSERT_EQ(img.width, w);
  ASSERT_EQ(img.height, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int r = h - 1 - y;  // GL row shown at PNG row y
      const std::uint8_t* p = img.at(x, y);
      ASSERT_EQ(p[0], x);
      ASSERT_EQ(p[1], r);
      ASSERT_EQ(p[2], x ^ r);
      ASSERT_EQ(p[3], 255);  // written as RGB: opaque
    }
  }
}

// Flat colour, rows equal to the one above, and a row that differs in one
// pixel, at widths whose zero runs (3 * width bytes) leave every remainder
// after copies of 258: what the runs encoder codes as copies, not literals.
TEST_F(PngWriterTest, FlatAndRepeatedRowsRoundTripAtManyWidths) {
  for (int w : {1, 2, 3, 85, 86, 87, 172, 173, 300}) {
    const int h = 7;
    std::vector<std::uint8_t> rgba(static_cast<size_t>(w * h * 4));
    for (int r = 0; r < h; ++r) {
      for (int x = 0; x < w; ++x) {
        std::uint8_t* p = &rgba[static_cast<size_t>((r * w + x) * 4)];
        const bool odd = r == 3 && x == w / 2;
        p[0] = odd ? 1 : 250;
        p[1] = r < 5 ? 0 : 17;
        p[2] = 0;
        p[3] = 255;
      }
    }
    std::vector<std::uint8_t> png;
    mm::render::encode_png(rgba.data(), w, h, png);
    const std::string path = (dir_ / ("w" + std::to_string(w) + ".png")).string();
    mm::write_file_atomically(path.c_str(), png.data(), png.size());
    const mm::test::Image img = mm::test::read_png(path);
    ASSERT_TRUE(img.error.empty()) << "width " << w << ": " << img.error;
    ASSERT_EQ(img.width, w);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const std::uint8_t* want = &rgba[static_cast<size_t>(((h - 1 - y) * w + x) * 4)];
        const std::uint8_t* got = img.at(x, y);
        ASSERT_EQ(std::vector<int>(got, got + 4), std::vector<int>(want, want + 4))
            << "width " << w << " at " << x << ", " << y;
      }
    }
  }
}

TEST_F(PngWriterTest, EncodingTwiceGivesTheSameBytesInTheSameBuffer) {
  const auto rgba = pattern(64, 48);
  std::vector<std::uint8_t> a, b;
  mm::render::encode_png(rgba.data(), 64, 48, a);
  b = a;
  const std::uint8_t* storage = a.data();
  mm::render::encode_png(rgba.data(), 64, 48, a);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.data(), storage);  // capacity reused
}

TEST_F(PngWriterTest, AnUnwritablePlaceNamesThePathAndLeavesNothing) {
  // A directory under a regular file cannot exist, even for root.
  const fs::path file = dir_ / "afile";
  std::ofstream(file) << "x";
  const std::string path = (file / "b.png").string();
  const std::vector<std::uint8_t> bytes(100, 7);
  try {
    mm::write_file_atomically(path.c_str(), bytes.data(), bytes.size());
    FAIL() << "no error";
  } catch (const mm::IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(PngWriterTest, ReplacesAnOldFileWholeAndLeavesNoTemporary) {
  const std::string path = (dir_ / "c.bin").string();
  std::ofstream(path) << "old contents that are longer";
  const std::vector<std::uint8_t> bytes = {1, 2, 3};
  mm::write_file_atomically(path.c_str(), bytes.data(), bytes.size());
  EXPECT_EQ(fs::file_size(path), 3u);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

}  // namespace
