// Meshes: files read with assimp (loadMesh) and URDF primitives tessellated
// (detail/primitives.hpp).
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <assimp/Importer.hpp>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "description/detail/file_cache.hpp"
#include "description/detail/key_table.hpp"
#include "description/detail/primitives.hpp"
#include "description/urdf_loader.hpp"

namespace zt::desc {
namespace {

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return e;
}

struct Gather {
  const aiScene* scene;
  Vec3 scale;
  bool any_uv = false;
  Mesh out;
  std::vector<bool> vertex_has_uv;  // per output vertex

  void node(const aiNode* n, const Eigen::Matrix4d& parent) {
    const Eigen::Matrix4d global = parent * toEigen(n->mTransformation);
    for (unsigned i = 0; i < n->mNumMeshes; ++i) mesh(scene->mMeshes[n->mMeshes[i]], global);
    for (unsigned i = 0; i < n->mNumChildren; ++i) node(n->mChildren[i], global);
  }

  void mesh(const aiMesh* m, const Eigen::Matrix4d& global) {
    // p' = S (M p + t): node transform first, then the URDF scale, in the mesh file's frame.
    const Eigen::Matrix3d linear = scale.asDiagonal() * global.topLeftCorner<3, 3>();
    const Vec3 offset = scale.cwiseProduct(global.topRightCorner<3, 1>());
    const double det = linear.determinant();
    const Eigen::Matrix3d normal_map = std::abs(det) > 0.0
                                           ? Eigen::Matrix3d(linear.inverse().transpose())
                                           : Eigen::Matrix3d::Identity();
    const bool mirrored = det < 0.0;  // a mirroring transform turns the winding inside out

    const auto base = static_cast<std::uint32_t>(out.positions.size() / 3);
    const bool has_uv = m->HasTextureCoords(0);
    any_uv = any_uv || has_uv;
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D& p = m->mVertices[v];
      const Vec3 q = linear * Vec3(p.x, p.y, p.z) + offset;
      out.positions.insert(
          out.positions.end(),
          {static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z())});
      Vec3 nrm = Vec3::UnitZ();
      if (m->HasNormals()) {
        const aiVector3D& a = m->mNormals[v];
        const Vec3 t = normal_map * Vec3(a.x, a.y, a.z);
        if (t.norm() > 1e-12 && std::isfinite(t.norm())) nrm = t.normalized();
      }
      out.normals.insert(
          out.normals.end(),
          {static_cast<float>(nrm.x()), static_cast<float>(nrm.y()), static_cast<float>(nrm.z())});
      if (has_uv) {
        out.texcoords.push_back(m->mTextureCoords[0][v].x);
        out.texcoords.push_back(m->mTextureCoords[0][v].y);
      } else {
        out.texcoords.push_back(0.0f);
        out.texcoords.push_back(0.0f);
      }
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines survive triangulation: not surfaces
      const std::uint32_t a = base + face.mIndices[0];
      const std::uint32_t b = base + face.mIndices[mirrored ? 2 : 1];
      const std::uint32_t c = base + face.mIndices[mirrored ? 1 : 2];
      out.indices.insert(out.indices.end(), {a, b, c});
    }
  }
};

void addQuad(Mesh& m, const Vec3& centre, const Vec3& u, const Vec3& v, const Vec3& n) {
  const auto base = static_cast<std::uint32_t>(m.positions.size() / 3);
  const Vec3 corners[4] = {centre - u - v, centre + u - v, centre + u + v, centre - u + v};
  const float uv[4][2] = {{0.f, 0.f}, {1.f, 0.f}, {1.f, 1.f}, {0.f, 1.f}};
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < 3; ++i) m.positions.push_back(static_cast<float>(corners[k][i]));
    for (int i = 0; i < 3; ++i) m.normals.push_back(static_cast<float>(n[i]));
    m.texcoords.push_back(uv[k][0]);
    m.texcoords.push_back(uv[k][1]);
  }
  m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

void addVertex(Mesh& m, const Vec3& p, const Vec3& n, float u, float v) {
  for (int i = 0; i < 3; ++i) m.positions.push_back(static_cast<float>(p[i]));
  for (int i = 0; i < 3; ++i) m.normals.push_back(static_cast<float>(n[i]));
  m.texcoords.push_back(u);
  m.texcoords.push_back(v);
}

Mesh importMesh(const std::filesystem::path& mesh_path, const Vec3& scale) {
  Assimp::Importer importer;
  // URDF meshes are z-up in their own coordinates: keep a Collada file's axes as written instead of
  // letting assimp rotate a Z_UP file into y-up (the root node conversion ROS tools also skip).
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(mesh_path.string(), aiProcess_Triangulate |
                                                                   aiProcess_JoinIdenticalVertices |
                                                                   aiProcess_GenNormals);
  const std::string file = mesh_path.string();
  if (scene == nullptr) {
    throw InputError(file, "mesh",
                     "a mesh assimp can read (" + detail::oneLine(importer.GetErrorString()) + ")");
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mRootNode == nullptr) {
    throw InputError(file, "mesh", "a mesh assimp can read (assimp: the scene is incomplete)");
  }
  Gather g{scene, scale, false, {}, {}};
  g.node(scene->mRootNode, Eigen::Matrix4d::Identity());
  if (g.out.indices.empty()) {
    throw InputError(file, "mesh", "a mesh assimp can read (assimp: the file holds no triangles)");
  }
  if (!g.any_uv) g.out.texcoords.clear();
  return std::move(g.out);
}

}  // namespace

Mesh loadMesh(const std::filesystem::path& mesh_path, const Vec3& scale) {
  static detail::FileCache<Mesh, std::array<double, 3>> cache(64);  // the worlds name < 10 meshes
  return cache.get(mesh_path, {scale.x(), scale.y(), scale.z()},
                   [&](const std::filesystem::path& p) { return importMesh(p, scale); });
}

namespace detail {

Mesh boxMesh(const Vec3& size) {
  Mesh m;
  const Vec3 h = size / 2.0;
  const Vec3 X = Vec3::UnitX(), Y = Vec3::UnitY(), Z = Vec3::UnitZ();
  // Each face: in-plane half axes u, v with u x v = outward normal.
  addQuad(m, h.x() * X, h.y() * Y, h.z() * Z, X);
  addQuad(m, -h.x() * X, -h.y() * Y, h.z() * Z, -X);
  addQuad(m, h.y() * Y, -h.x() * X, h.z() * Z, Y);
  addQuad(m, -h.y() * Y, h.x() * X, h.z() * Z, -Y);
  addQuad(m, h.z() * Z, h.x() * X, h.y() * Y, Z);
  addQuad(m, -h.z() * Z, h.x() * X, -h.y() * Y, -Z);
  return m;
}

Mesh cylinderMesh(double radius, double length) {
  Mesh m;
  const int n = kCylinderSegments;
  const double half = length / 2.0;
  auto angle = [n](int j) { return 2.0 * std::numbers::pi * j / n; };
  // Side: rows bottom and top, n + 1 columns (the seam is doubled for the texture coordinate).
  for (int row = 0; row < 2; ++row) {
    for (int j = 0; j <= n; ++j) {
      const double c = std::cos(angle(j)), s = std::sin(angle(j));
      addVertex(m, Vec3(radius * c, radius * s, row == 0 ? -half : half), Vec3(c, s, 0.0),
                static_cast<float>(j) / static_cast<float>(n), static_cast<float>(row));
    }
  }
  const auto cols = static_cast<std::uint32_t>(n + 1);
  for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(n); ++j) {
    const std::uint32_t b0 = j, b1 = j + 1, t0 = cols + j, t1 = cols + j + 1;
    m.indices.insert(m.indices.end(), {b0, b1, t1, b0, t1, t0});
  }
  // Caps: a centre and a ring each, flat normals.
  for (int cap = 0; cap < 2; ++cap) {
    const double z = cap == 0 ? -half : half;
    const Vec3 normal(0.0, 0.0, cap == 0 ? -1.0 : 1.0);
    const auto centre = static_cast<std::uint32_t>(m.positions.size() / 3);
    addVertex(m, Vec3(0.0, 0.0, z), normal, 0.5f, 0.5f);
    for (int j = 0; j < n; ++j) {
      const double c = std::cos(angle(j)), s = std::sin(angle(j));
      addVertex(m, Vec3(radius * c, radius * s, z), normal, static_cast<float>(0.5 + 0.5 * c),
                static_cast<float>(0.5 + 0.5 * s));
    }
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(n); ++j) {
      const std::uint32_t a = centre + 1 + j;
      const std::uint32_t b = centre + 1 + (j + 1) % static_cast<std::uint32_t>(n);
      if (cap == 0) {
        m.indices.insert(m.indices.end(), {centre, b, a});
      } else {
        m.indices.insert(m.indices.end(), {centre, a, b});
      }
    }
  }
  return m;
}

Mesh sphereMesh(double radius) {
  Mesh m;
  const int stacks = kSphereStacks, slices = kSphereSlices;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = std::numbers::pi * i / stacks;  // 0 at +z
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / slices;
      const Vec3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                   std::cos(theta));
      addVertex(m, radius * n, n, static_cast<float>(j) / static_cast<float>(slices),
                1.0f - static_cast<float>(i) / static_cast<float>(stacks));
    }
  }
  const auto cols = static_cast<std::uint32_t>(slices + 1);
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(stacks); ++i) {
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j) {
      const std::uint32_t a = i * cols + j, b = (i + 1) * cols + j, c = (i + 1) * cols + j + 1,
                          d = i * cols + j + 1;
      // The quads touching a pole have one edge collapsed: keep only their non-degenerate half.
      if (i + 1 != static_cast<std::uint32_t>(stacks)) m.indices.insert(m.indices.end(), {a, b, c});
      if (i != 0) m.indices.insert(m.indices.end(), {a, c, d});
    }
  }
  return m;
}

}  // namespace detail
}  // namespace zt::desc
