// PNG round trips (libpng both ways), temporary-name-then-rename, the background writer.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <random>

#include "png_writer.hpp"
#include "stringnet/render/png_io.hpp"

using namespace stringnet::render;
namespace fs = std::filesystem;

namespace {

/// A deterministic test image: flat areas, gradients and noise (seeded mt19937_64).
Image test_image(int w, int h, int channels, std::uint64_t seed) {
  Image img(w, h, channels);
  std::mt19937_64 rng(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        std::uint8_t v;
        if (x < w / 3)
          v = 255;  // flat
        else if (x < 2 * w / 3)
          v = static_cast<std::uint8_t>((x * 7 + y * 3 + c * 50) & 0xFF);  // gradient
        else
          v = static_cast<std::uint8_t>(rng() & 0xFF);  // noise
        img.row(y)[x * channels + c] = v;
      }
  return img;
}

/// dir/t<threads>_<i>.png
fs::path numbered(const fs::path& dir, int threads, int i) {
  char name[32];
  std::snprintf(name, sizeof name, "t%d_%d.png", threads, i);
  return dir / name;
}

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::path(STRINGNET_BINARY_DIR) / "test-output" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

int count_with_suffix(const fs::path& dir, const std::string& suffix) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().string().ends_with(suffix)) ++n;
  return n;
}

}  // namespace

TEST_CASE("PNG round trip keeps every pixel, for every filter and level", "[render][png]") {
  const fs::path dir = fresh_dir("png_round_trip");
  for (int channels : {3, 4}) {
    const Image img = test_image(97, 31, channels, 42 + static_cast<std::uint64_t>(channels));
    for (PngFilter f : {PngFilter::none, PngFilter::sub, PngFilter::up, PngFilter::avg,
                        PngFilter::paeth, PngFilter::adaptive})
      for (int level : {0, 1, 6, 9})
        for (bool rle : {false, true}) {
          const fs::path p = dir / (channels == 3 ? "img_rgb.png" : "img_rgba.png");
          write_png(p, img, PngOptions{level, f, rle});
          const Image back = read_png(p);
          CHECK(back.width == img.width);
          CHECK(back.height == img.height);
          CHECK(back.channels == channels);
          CHECK(back.pixels == img.pixels);
        }
  }
  CHECK(count_with_suffix(dir, ".tmp") == 0);
}

TEST_CASE("encode_png and write_png produce the same bytes", "[render][png]") {
  const fs::path dir = fresh_dir("png_bytes");
  const Image img = test_image(64, 48, 3, 7);
  write_png(dir / "a.png", img);
  std::vector<std::uint8_t> file(fs::file_size(dir / "a.png"));
  std::FILE* f = std::fopen((dir / "a.png").c_str(), "rb");
  REQUIRE(f);
  REQUIRE(std::fread(file.data(), 1, file.size(), f) == file.size());
  std::fclose(f);
  CHECK(file == encode_png(img));
  // The fast default is level 1 with no filter; libpng's defaults give a different stream.
  CHECK(encode_png(img) != encode_png(img, PngOptions::libpng_defaults()));
}

TEST_CASE("write_png replaces a file atomically and cleans up on failure", "[render][png]") {
  const fs::path dir = fresh_dir("png_atomic");
  const Image a = test_image(20, 10, 3, 1), b = test_image(20, 10, 3, 2);
  write_png(dir / "f.png", a);
  write_png(dir / "f.png", b);
  CHECK(read_png(dir / "f.png").pixels == b.pixels);
  CHECK_THROWS_AS(write_png(dir / "missing" / "f.png", a), std::runtime_error);
  CHECK_THROWS_AS(write_png(dir / "bad.png", Image(0, 0, 3)), std::invalid_argument);
  CHECK_FALSE(fs::exists(dir / "bad.png"));
  CHECK(count_with_suffix(dir, ".tmp") == 0);
  CHECK_THROWS_AS(read_png(dir / "nothing.png"), std::runtime_error);
}

TEST_CASE("the background writer writes every frame through a bounded queue", "[render][png]") {
  const fs::path dir = fresh_dir("png_writer");
  std::vector<Image> images;
  images.reserve(12);
  for (int i = 0; i < 12; ++i)
    images.push_back(test_image(40, 30, 3, static_cast<std::uint64_t>(i)));
  for (int threads : {1, 2}) {
    PngWriter writer(PngOptions{}, 1, threads);  // capacity 1: write() must block, not drop
    for (int i = 0; i < 12; ++i) {
      Image img = writer.recycled();
      img = images[static_cast<std::size_t>(i)];
      writer.write(numbered(dir, threads, i), std::move(img));
    }
    writer.flush();
    CHECK(writer.written() == 12);
    for (int i = 0; i < 12; ++i)
      CHECK(read_png(numbered(dir, threads, i)).pixels ==
            images[static_cast<std::size_t>(i)].pixels);
  }
  CHECK(count_with_suffix(dir, ".tmp") == 0);
}

TEST_CASE("the background writer reports a failed write", "[render][png]") {
  const fs::path dir = fresh_dir("png_writer_error");
  PngWriter writer;
  writer.write(dir / "no" / "such" / "dir.png", Image(4, 4, 3));
  CHECK_THROWS_AS(writer.flush(), std::runtime_error);
}
