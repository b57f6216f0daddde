#!/usr/bin/env bash
# Regenerates zmpbot.sdf: libsdformat's own conversion (Debian's libsdformat-dev 12) of
# samples/robot/zmpbot.urdf. zmpbot names each link after its joint, which URDF allows and SDF
# does not (links and joints share SDF's frame names: libsdformat refuses the file as it is), so
# the links are renamed `<name>_link` first. Run from anywhere; needs g++, sed and pkg-config.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
g++ -std=c++17 -O1 "$here/urdf_to_sdf.cpp" $(pkg-config --cflags --libs sdformat12) -o "$work/urdf_to_sdf"
sed -e 's/\(<link name="\)\([^"]*\)"/\1\2_link"/' -e 's/\( link="\)\([^"]*\)"/\1\2_link"/g' \
  "$root/samples/robot/zmpbot.urdf" > "$work/zmpbot.urdf"
(cd "$work" && ./urdf_to_sdf zmpbot.urdf) > "$here/zmpbot.sdf"
echo "wrote $here/zmpbot.sdf"
