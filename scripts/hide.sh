#!/usr/bin/env bash
# Runs a command in a mount namespace where Debian's files of armkin's C++ dependencies are hidden
# (an empty folder or /dev/null bound over each): what the wheel must build or run without.
#   headers: the -dev headers of Eigen, fmt, CLI11, nlohmann-json, tinyxml, tinyxml2, urdfdom
#            (and console_bridge), KDL, zlib and libpng (scripts/wheel.sh needs none);
#   libs:    the shared libraries libtinyxml*, libfmt*, liburdfdom*, libconsole_bridge*,
#            liborocos-kdl*, libpng16*, libOSMesa* and libmujoco* (the repaired wheel needs none).
# A hidden library that is still loaded fails loudly (the loader reads an empty file).
# Usage: scripts/hide.sh headers|libs COMMAND [ARGS...]   (as root: unshare -m)
set -euo pipefail
what=${1:?usage: scripts/hide.sh headers|libs COMMAND [ARGS...]}
shift
shopt -s nullglob
case "$what" in
  headers) paths=(/usr/include/{eigen3,fmt,CLI,nlohmann,tinyxml.h,tinystr.h,tinyxml2.h,kdl,console_bridge,console_bridge_export.h,zlib.h,zconf.h,png.h,pngconf.h,pnglibconf.h,libpng16}
                  /usr/include/urdf_*) ;;
  libs) paths=(/usr/lib/x86_64-linux-gnu/{libtinyxml,libfmt,liburdfdom,libconsole_bridge,liborocos-kdl,libpng16,libOSMesa,libmujoco}*) ;;
  *) echo "hide: '$what' is not headers or libs" >&2; exit 2 ;;
esac
present=()
for p in "${paths[@]}"; do [ -e "$p" ] && present+=("$p"); done
paths=("${present[@]}")
[ ${#paths[@]} -gt 0 ] || { echo "hide: nothing to hide for $what (none installed)"; exec "$@"; }
exec unshare -m bash -c '
  set -euo pipefail
  empty=$(mktemp -d)
  for p in "${@:2:$1}"; do
    if [ -d "$p" ]; then mount --bind "$empty" "$p"; else mount --bind /dev/null "$p"; fi
  done
  shift $(($1 + 1))
  exec "$@"' hide "${#paths[@]}" "${paths[@]}" "$@"
