// The URDF + mesh path: input = a URDF (meshes it names resolve from the source root, e.g.
// package://zumotwin/models/...), loaded in every role; or, after a first line "mesh.obj",
// "mesh.stl" or "mesh.dae" and the marker "---8<---", a mesh file for loadMesh.
#include "description/urdf_loader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  const auto parts = zt::fuzz::splitAtMarker(in);  // not a structured binding: lambdas capture it
  const std::string_view header = parts.first, body = parts.second;
  if (header == "mesh.obj\n" || header == "mesh.stl\n" || header == "mesh.dae\n") {
    const auto file = zt::fuzz::writeInput(std::string(header.substr(0, header.size() - 1)), body);
    zt::fuzz::expectContract([&] { zt::desc::loadMesh(file, zt::Vec3(1.0, 1.0, 1.0)); });
    return 0;
  }
  const auto file = zt::fuzz::writeInput("body.urdf", in);
  for (const zt::desc::BodyRole role :
       {zt::desc::BodyRole::Robot, zt::desc::BodyRole::Puck, zt::desc::BodyRole::Arena}) {
    zt::fuzz::expectContract([&] { zt::desc::loadBody(file, role); });
  }
  return 0;
}
