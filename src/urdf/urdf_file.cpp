// read_urdf from the model-I/O layer's ModelFile (armkin/urdf.hpp), in builds with and without
// urdfdom: the layer has told the format; urdfdom keeps its own parser for the text.
#include "armkin/error.hpp"
#include "armkin/urdf.hpp"

namespace armkin::urdf {

KinematicArrays read_urdf(const ModelFile& file) {
  if (file.format() != ModelFormat::kUrdf)
    throw InputError("urdfdom reads URDF files; '" + file.path() + "' is " + format_name(file.format()));
  return read_urdf(file.path());
}

}  // namespace armkin::urdf
