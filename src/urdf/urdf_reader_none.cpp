// armkin::urdf::read_urdf in a build without urdfdom (-DARMKIN_WITH_URDFDOM=OFF, or a pip
// install on a machine without it): one line naming what is missing and the reader that remains.
#include "armkin/error.hpp"
#include "armkin/urdf.hpp"

namespace armkin::urdf {

KinematicArrays read_urdf(const std::string& path) {
  throw InputError("cannot read '" + path + "' with urdfdom: this armkin was built without urdfdom " +
                   "(Debian: liburdfdom-dev, then -DARMKIN_WITH_URDFDOM=ON); --reader mujoco reads URDF too");
}

}  // namespace armkin::urdf
