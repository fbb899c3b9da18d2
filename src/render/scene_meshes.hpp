#pragma once
// The descriptions' visuals as the Renderer draws them: each visual's look (pose, colour, shading,
// label, culling) with its mesh on the GPU, whole (DrawItem) or at levels of detail for the direct
// fisheye (LodItem). Internal to render/; the GL context must be current.
#include <array>
#include <cstddef>
#include <vector>

#include "description/body_description.hpp"
#include "render/gl_resources.hpp"
#include "render/lod.hpp"

namespace zt::render {

enum class Shading { Lit, Screen, Transparent };

// How a visual is drawn, whatever mesh carries it (lookOf).
struct VisualLook {
  Eigen::Matrix4d visual_pose;  // visual frame in the body frame
  std::array<float, 4> rgba{};
  Shading shading = Shading::Lit;
  bool marker = false;  // the robot's "marker" link: its own label id
  bool cull = false;    // back faces culled (direct fisheye path, opaque, consistent winding)
};

// A visual with its whole mesh on the GPU.
struct DrawItem : VisualLook {
  GpuMesh mesh;
};

// A visual for the direct fisheye path: its levels of detail on the GPU, chunk by chunk.
struct LodItem : VisualLook {
  LodMesh lod;                            // levels built on first use; their chunk meshes are
                                          // emptied once on the GPU (spheres kept)
  std::vector<std::vector<GpuMesh>> gpu;  // [level][chunk], uploaded on first use
};

// A visual's pose, colour, shading (the arena's screen is the emissive TV; alpha < 1 is blended),
// marker id and whether its back faces may be culled.
VisualLook lookOf(const desc::Visual& v, bool is_arena);

// Every visual of the body with triangles, uploaded whole.
std::vector<DrawItem> uploadBody(const desc::BodyDescription& body, bool is_arena);

// The direct fisheye path's copies of a body's visuals, each at the levels of detail it is
// drawn at (built and uploaded on first use). The arena's screen and panel are left out: the
// plane grid draws the plane z = 0 they lie in exactly (the panel's sides and bottom are below
// the screen, out of the cameras' sight behind the walls).
std::vector<LodItem> uploadBodyLod(const desc::BodyDescription& body, bool is_arena);

// Level k of a LodItem, built and uploaded on first use (its chunk meshes then emptied).
const std::vector<MeshChunk>& levelChunks(LodItem& d, std::size_t k);

}  // namespace zt::render
