// PNG encoding, writing (temporary name + rename) and reading with libpng (png_io.hpp).
#include "stringnet/render/png_io.hpp"

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>

#include <png.h>
#include <zlib.h>

namespace stringnet::render {

namespace {

int filter_flags(PngFilter f) {
  switch (f) {
    case PngFilter::none: return PNG_FILTER_NONE;
    case PngFilter::sub: return PNG_FILTER_SUB;
    case PngFilter::up: return PNG_FILTER_UP;
    case PngFilter::avg: return PNG_FILTER_AVG;
    case PngFilter::paeth: return PNG_FILTER_PAETH;
    case PngFilter::adaptive: return PNG_ALL_FILTERS;
  }
  return PNG_FILTER_NONE;
}

struct ErrorState {
  std::string message;
};

[[noreturn]] void on_error(png_structp png, png_const_charp msg) {
  if (auto* e = static_cast<ErrorState*>(png_get_error_ptr(png))) e->message = msg;
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

/// Sink for the encoded bytes: a memory buffer or a FILE.
struct Output {
  std::vector<std::uint8_t>* buffer = nullptr;
  std::FILE* file = nullptr;
  bool failed = false;
};

void write_bytes(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<Output*>(png_get_io_ptr(png));
  if (out->buffer) {
    out->buffer->insert(out->buffer->end(), data, data + n);
  } else if (std::fwrite(data, 1, n, out->file) != n) {
    out->failed = true;
    png_error(png, "short write");
  }
}
void flush_bytes(png_structp) {}

void check_image(const Image& image) {
  if (image.width <= 0 || image.height <= 0 || (image.channels != 3 && image.channels != 4) ||
      image.pixels.size() != image.stride() * static_cast<std::size_t>(image.height))
    throw std::invalid_argument("png: not an 8-bit RGB/RGBA image");
}

/// Encodes with libpng's classic API (the simplified API cannot set level and filters).
void encode(const Image& image, const PngOptions& options, Output& out) {
  check_image(image);
  ErrorState err;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, on_error, on_warning);
  if (!png) throw std::runtime_error("png: out of memory");
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("png: out of memory");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("png: " + err.message);
  }
  png_set_write_fn(png, &out, write_bytes, flush_bytes);
  png_set_compression_level(png, options.compression_level);
  png_set_compression_strategy(png, options.rle ? Z_RLE : Z_DEFAULT_STRATEGY);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, filter_flags(options.filter));
  png_set_compression_buffer_size(png, 1 << 17);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8,
               image.channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) png_write_row(png, image.row(y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image, const PngOptions& options) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(image.pixels.size() / 4 + 1024);
  Output out;
  out.buffer = &bytes;
  encode(image, options, out);
  return bytes;
}

void write_png(const std::filesystem::path& path, const Image& image, const PngOptions& options) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f)
    throw std::runtime_error("png: cannot create " + tmp.string() + ": " + std::strerror(errno));
  std::setvbuf(f, nullptr, _IOFBF, 1 << 17);
  Output out;
  out.file = f;
  try {
    encode(image, options, out);
  } catch (...) {
    std::fclose(f);
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  if (std::fclose(f) != 0) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("png: cannot write " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);  // atomic: the final name only ever holds a whole file
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("png: cannot rename " + tmp.string() + " to " + path.string());
  }
}

namespace {

/// Decodes a PNG whose header `img` has read; `what` names the source in messages.
Image finish_read(png_image& img, const std::string& what) {
  const bool alpha = (img.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  img.format = alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
  Image out(static_cast<int>(img.width), static_cast<int>(img.height), alpha ? 4 : 3);
  if (!png_image_finish_read(&img, nullptr, out.pixels.data(),
                             static_cast<png_int_32>(out.stride()), nullptr)) {
    const std::string msg = img.message;
    png_image_free(&img);
    throw std::runtime_error("png: cannot decode " + what + ": " + msg);
  }
  return out;
}

}  // namespace

Image read_png(const std::filesystem::path& path) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str()))
    throw std::runtime_error("png: cannot read " + path.string() + ": " + img.message);
  return finish_read(img, path.string());
}

Image decode_png(const std::uint8_t* data, std::size_t size) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&img, data, size))
    throw std::runtime_error(std::string("png: cannot read: ") + img.message);
  return finish_read(img, "the image");
}

}  // namespace stringnet::render
