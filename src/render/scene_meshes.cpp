#include "render/scene_meshes.hpp"

namespace zt::render {
namespace {

// Whether a mesh's back faces may be culled: its triangles wind counter-clockwise seen from the
// side their vertex normals point to (models/generate.py writes every mesh so; a mesh from
// elsewhere that does not is drawn with both faces). Mesh frame, any units.
bool windsOutward(const desc::Mesh& m) {
  if (m.normals.size() != m.positions.size()) return false;
  auto at = [&](const std::vector<float>& v, std::uint32_t i) {
    return Eigen::Vector3f(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  };
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const std::uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    const Eigen::Vector3f face =
        (at(m.positions, b) - at(m.positions, a)).cross(at(m.positions, c) - at(m.positions, a));
    if (face.dot(at(m.normals, a) + at(m.normals, b) + at(m.normals, c)) < 0.0f) return false;
  }
  return true;
}

}  // namespace

VisualLook lookOf(const desc::Visual& v, bool is_arena) {
  VisualLook l;
  l.visual_pose = v.pose.matrix();
  l.rgba = v.rgba;
  l.marker = !is_arena && v.link == "marker";
  if (is_arena && v.link == "screen")
    l.shading = Shading::Screen;
  else if (v.rgba[3] < 1.0f)
    l.shading = Shading::Transparent;
  l.cull = l.shading != Shading::Transparent && windsOutward(v.mesh);
  return l;
}

std::vector<DrawItem> uploadBody(const desc::BodyDescription& body, bool is_arena) {
  std::vector<DrawItem> items;
  for (const desc::Visual& v : body.visuals) {
    if (v.mesh.indices.empty()) continue;
    DrawItem d;
    static_cast<VisualLook&>(d) = lookOf(v, is_arena);
    d.mesh = uploadMesh(v.mesh);
    items.push_back(d);
  }
  return items;
}

std::vector<LodItem> uploadBodyLod(const desc::BodyDescription& body, bool is_arena) {
  std::vector<LodItem> items;
  for (const desc::Visual& v : body.visuals) {
    if (v.mesh.indices.empty()) continue;
    if (is_arena && (v.link == "screen" || v.link == "panel")) continue;
    LodItem d;
    static_cast<VisualLook&>(d) = lookOf(v, is_arena);
    d.lod = LodMesh(v.mesh);
    d.gpu.resize(d.lod.levelCount());
    items.push_back(std::move(d));
  }
  return items;
}

const std::vector<MeshChunk>& levelChunks(LodItem& d, std::size_t k) {
  LodLevel& level = d.lod.level(k);
  if (d.gpu[k].empty())
    for (MeshChunk& c : level.chunks) {
      d.gpu[k].push_back(uploadMesh(c.mesh));
      c.mesh = {};
    }
  return level.chunks;
}

}  // namespace zt::render
