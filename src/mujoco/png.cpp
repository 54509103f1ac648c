// PNG encoding of rendered pictures with zlib, and decoding with libpng (see armkin/mujoco/png.hpp).
#include "armkin/mujoco/png.hpp"

#ifdef ARMKIN_HAVE_PNG
#include <png.h>
#endif
#include <zlib.h>

#include <csetjmp>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <cstring>

#include "armkin/error.hpp"

namespace armkin::mj {

namespace {

void put_be32(std::string& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xff));
}

// A chunk: length, type, data, and the CRC of type and data.
void put_chunk(std::string& out, const char* type, const std::string& data) {
  put_be32(out, static_cast<uint32_t>(data.size()));
  const size_t from = out.size();
  out.append(type, 4);
  out += data;
  const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(out.data() + from), static_cast<uInt>(out.size() - from));
  put_be32(out, static_cast<uint32_t>(crc));
}

// PNG's five row filters on RGB bytes: a is the byte to the left, b above, c above-left.
unsigned char predict(int filter, unsigned char a, unsigned char b, unsigned char c) {
  switch (filter) {
    case 1: return a;
    case 2: return b;
    case 3: return static_cast<unsigned char>((a + b) / 2);
    case 4: {
      const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
      return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
    }
    default: return 0;
  }
}

}  // namespace

// 8-bit RGB, not interlaced: IHDR, one IDAT of the zlib stream, IEND, and nothing that varies.
// Each row takes the filter whose output has the smallest sum of bytes read as signed (libpng's
// default choice), which keeps the files small.
std::string encode_png(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3)
    throw InputError("PNG: the picture's size does not match its pixels");
  const size_t stride = static_cast<size_t>(image.width) * 3;
  const std::vector<unsigned char> zeros(stride, 0);
  std::string rows;
  rows.reserve((stride + 1) * image.height);
  std::vector<unsigned char> trial(stride), best(stride);
  for (int y = 0; y < image.height; ++y) {
    const unsigned char* row = &image.rgb[static_cast<size_t>(y) * stride];
    const unsigned char* up = y > 0 ? row - stride : zeros.data();
    int best_filter = 0;
    long best_sum = -1;
    for (int f = 0; f < 5; ++f) {
      long sum = 0;
      for (size_t i = 0; i < stride; ++i) {
        const unsigned char a = i >= 3 ? row[i - 3] : 0, c = i >= 3 ? up[i - 3] : 0;
        trial[i] = static_cast<unsigned char>(row[i] - predict(f, a, up[i], c));
        sum += std::abs(static_cast<int>(static_cast<signed char>(trial[i])));
      }
      if (best_sum < 0 || sum < best_sum) best_sum = sum, best_filter = f, best.swap(trial);
    }
    rows.push_back(static_cast<char>(best_filter));
    rows.append(reinterpret_cast<const char*>(best.data()), stride);
  }
  uLongf packed_size = compressBound(static_cast<uLong>(rows.size()));
  std::string packed(packed_size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &packed_size, reinterpret_cast<const Bytef*>(rows.data()),
                static_cast<uLong>(rows.size()), Z_DEFAULT_COMPRESSION) != Z_OK)
    throw InputError("PNG: zlib could not compress the picture");
  packed.resize(packed_size);

  std::string header;
  put_be32(header, static_cast<uint32_t>(image.width));
  put_be32(header, static_cast<uint32_t>(image.height));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, adaptive filters, no interlace
  std::string out("\x89PNG\r\n\x1a\n", 8);
  put_chunk(out, "IHDR", header);
  put_chunk(out, "IDAT", packed);
  put_chunk(out, "IEND", "");
  return out;
}

#ifdef ARMKIN_HAVE_PNG

namespace {

// libpng reports an error through a callback that must not return. It keeps the message and
// jumps back to libpng's setjmp point (an exception must not cross libpng's C frames); warnings
// are dropped (the library never prints).
struct ErrorText {
  char text[256] = "";
};
[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
  auto* e = static_cast<ErrorText*>(png_get_error_ptr(png));
  std::snprintf(e->text, sizeof e->text, "%s", message);
  png_longjmp(png, 1);
}
void on_png_warning(png_structp, png_const_charp) {}

struct Reader {
  const std::string* bytes;
  size_t at = 0;
};
void take(png_structp png, png_bytep data, png_size_t n) {
  auto* r = static_cast<Reader*>(png_get_io_ptr(png));
  if (r->at + n > r->bytes->size()) png_error(png, "truncated file");
  std::memcpy(data, r->bytes->data() + r->at, n);
  r->at += n;
}

}  // namespace

Image decode_png(const std::string& bytes) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw InputError("PNG: not a PNG file");
  ErrorText error;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw InputError("PNG: libpng could not start");
  }
  // Everything with a destructor lives outside the setjmp scope.
  Image img;
  Reader reader{&bytes};
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(std::string("PNG: ") + error.text);
  }
  {
    png_set_read_fn(png, &reader, take);
    png_set_user_limits(png, 16384, 16384);  // a rendered picture is at most 4096 a side
    png_read_info(png, info);
    // Whatever the file holds, read it as 8-bit RGB.
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_strip_alpha(png);
    png_set_gray_to_rgb(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    img.width = static_cast<int>(png_get_image_width(png, info));
    img.height = static_cast<int>(png_get_image_height(png, info));
    if (png_get_rowbytes(png, info) != static_cast<size_t>(img.width) * 3) png_error(png, "unexpected row layout");
    img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
    rows.resize(img.height);
    for (int y = 0; y < img.height; ++y) rows[y] = &img.rgb[static_cast<size_t>(y) * img.width * 3];
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return img;
}

#else  // built without libpng: pictures are still written (zlib), not read
Image decode_png(const std::string&) { throw InputError("this armkin was built without libpng, so it cannot read PNG"); }
#endif

}  // namespace armkin::mj
