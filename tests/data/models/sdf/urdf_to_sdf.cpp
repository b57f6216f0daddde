// Prints the SDF that libsdformat makes of a URDF (its own URDF->SDF conversion, fixed joints
// lumped as Gazebo does): make_fixtures.sh runs it to write zmpbot.sdf from
// samples/robot/zmpbot.urdf, the SDF loader's oracle against the URDF loader.
#include <iostream>

#include <sdf/sdf.hh>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: urdf_to_sdf FILE.urdf > FILE.sdf\n";
    return 2;
  }
  sdf::Root root;
  const sdf::Errors errors = root.Load(argv[1]);
  for (const sdf::Error& error : errors) std::cerr << "error: " << error.Message() << "\n";
  if (!errors.empty() || root.Element() == nullptr) return 1;
  std::cout << root.Element()->ToString("");
  return 0;
}
