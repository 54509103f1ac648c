// PNG files of rendered pictures, encoded with zlib alone: 8-bit RGB, no timestamp or other
// varying chunk, so that the same picture gives the same bytes. Only the bytes: the file is written
// by the one writer (armkin/files.hpp). Read back through libpng, where the build has it (the tests).
#pragma once

#include <string>

#include "armkin/mujoco/render.hpp"

namespace armkin::mj {

// The PNG file's bytes.
std::string encode_png(const Image& image);
// Reads a PNG (any colour type libpng reads) into 8-bit RGB; alpha is dropped. Throws InputError
// when bytes is not a PNG libpng can decode, or the build has no libpng.
Image decode_png(const std::string& bytes);

}  // namespace armkin::mj
