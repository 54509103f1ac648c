// The one rule for which geoms are the arm's (arm_geom_mask, armkin/chain.hpp).
#include "armkin/chain.hpp"

namespace armkin {

std::vector<unsigned char> arm_geom_mask(const Chain& chain, int nbody, const int* body_parentid, int ngeom,
                                         const int* geom_bodyid, const int* geom_type) {
  std::vector<unsigned char> arm(ngeom > 0 ? ngeom : 0, 0);
  if (chain.bodies().empty() || nbody <= 0) return arm;
  const int first = chain.bodies().front().mj_id;
  // under[b]: body b is the chain's first body or below it. Parents come before children.
  std::vector<unsigned char> under(nbody, 0);
  for (int b = 1; b < nbody; ++b) {
    const int p = body_parentid[b];
    under[b] = b == first || (p > 0 && p < b && under[p]);
  }
  for (int g = 0; g < ngeom; ++g) {
    const int b = geom_bodyid[g];
    arm[g] = b > 0 && b < nbody && under[b] && geom_type[g] != static_cast<int>(GeomType::kPlane);
  }
  return arm;
}

}  // namespace armkin
