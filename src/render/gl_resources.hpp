#pragma once
// The GL objects a Renderer owns, apart from the passes that draw with them (renderer.cpp): its
// OSMesa context, shader programs, meshes in VBO/IBOs, framebuffers by size, the TV texture and
// the read-back. Internal to render/: no public header includes this one.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "core/image.hpp"
#include "core/lens.hpp"
#include "description/body_description.hpp"

namespace zt::render {

// An OSMesa 3.3 core-profile context with depth, drawn into framebuffer objects (its own 8 x 8
// buffer is never read). Made current at the start of every call, so several may share a thread.
class OffscreenContext {
 public:
  OffscreenContext();  // throws std::runtime_error when OSMesa cannot make one
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;
  void makeCurrent();

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<std::uint8_t> dummy_buffer_ = std::vector<std::uint8_t>(8 * 8 * 4, 0);
};

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei index_count = 0;
};

// Positions and normals interleaved in one VBO (a mesh without normals gets +z), indices in an
// IBO; attribute 0 = position, 1 = normal.
GpuMesh uploadMesh(const desc::Mesh& m);
void releaseMesh(GpuMesh& g);

// A linked program and the locations of every uniform the shaders (shaders.hpp) declare; one it
// does not use is -1, which GL ignores.
struct Program {
  GLuint id = 0;
  GLint mvp, model, rgba, to_light, ambient, directional, inv_gamma, field, uv_map, black, label;
  GLint model_view, lens, viewport, cos_clip, cam_rot, cam_pos, screen_rect, panel_rect, panel_rgba,
      label_mode;
};

// A program of a vertex shader from its source parts, in order (the first holds the #version
// line), and a fragment shader; throws std::runtime_error with the compiler's log.
Program linkProgram(const std::vector<const char*>& vertex_parts, const char* fragment_source,
                    const char* what);

// The label id as the flat colour a label pass writes (bytes 0..2 = id bits 0..23).
void setLabel(const Program& p, std::uint32_t label);

struct Fbo {
  GLuint fbo = 0, colour = 0, depth = 0;
};

// RGBA8 + 24-bit depth framebuffers, one per size, made on first use.
class FramebufferCache {
 public:
  const Fbo& get(int w, int h);
  void release();

 private:
  std::map<std::pair<int, int>, Fbo> fbos_;
};

// The image the TV shows, as a mipmapped RGBA texture uploaded only when the shown image
// (pointer or version) changes.
class FieldTexture {
 public:
  void create();
  void release();
  // Shows `img` (an empty one: uniformly white) on a screen of arena_w x arena_h m; `version`
  // tells a changed image behind the same pointer. Throws std::invalid_argument for an image
  // whose buffer does not match its size.
  void show(const ImageRgba8* img, std::uint64_t version, double arena_w, double arena_h);
  GLuint id() const { return id_; }
  // Texture coordinates from arena metres: u = a * x + b, v = c * y + d as {a, b, c, d}.
  const std::array<float, 4>& uvMap() const { return uv_map_; }
  std::uint64_t uploads() const { return uploads_; }

 private:
  GLuint id_ = 0;
  bool uploaded_ = false;
  std::uint64_t uploads_ = 0;
  const ImageRgba8* shown_ = nullptr;
  std::uint64_t version_ = 0;
  std::array<float, 4> uv_map_{};
};

// The bound framebuffer's w x h RGBA pixels into `out`, top row first (GL reads bottom up).
void readTopRowFirst(int w, int h, std::vector<std::uint8_t>& out);

// The plane's mesh for a direct fisheye pass: vertices every `cell` lens pixels (and on the far
// edges) of `lens` at `scale` pass pixels per lens pixel, holding the NDC position and, as the
// normal, the exact camera-frame lens ray there.
GpuMesh uploadRayGrid(const Lens& lens, int scale, int cell);

}  // namespace zt::render
