// PNG encoding and decoding of rendered pictures, with libpng (see armkin/mujoco/png.hpp).
#include "armkin/mujoco/png.hpp"

#ifdef ARMKIN_HAVE_PNG
#include <png.h>
#endif

#include <csetjmp>
#include <cstdio>
#include <cstring>

#include "armkin/error.hpp"

namespace armkin::mj {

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

void append(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), n);
}
void flush(png_structp) {}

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

std::string encode_png(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3)
    throw InputError("PNG: the picture's size does not match its pixels");
  std::string out;
  ErrorText error;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw InputError("PNG: libpng could not start");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw InputError(std::string("PNG: ") + error.text);
  }
  {
    png_set_write_fn(png, &out, append, flush);
    png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y)
      png_write_row(png, const_cast<png_bytep>(&image.rgb[static_cast<size_t>(y) * image.width * 3]));
    png_write_end(png, nullptr);
  }
  png_destroy_write_struct(&png, &info);
  return out;
}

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

#else  // built without libpng: the render commands refuse first (renderer_available)
std::string encode_png(const Image&) { throw InputError("this armkin was built without libpng, so it cannot write PNG"); }
Image decode_png(const std::string&) { throw InputError("this armkin was built without libpng, so it cannot read PNG"); }
#endif

}  // namespace armkin::mj
