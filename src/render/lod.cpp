#include "render/lod.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace zt::render {
namespace {

using Tri = std::array<std::uint32_t, 3>;

Eigen::Vector3f positionOf(const desc::Mesh& m, std::uint32_t i) {
  return {m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]};
}

// Squared length: (a - b)^2 and (b - a)^2 are the same float, so both sides of an edge agree.
float edgeLength2(const desc::Mesh& m, std::uint32_t a, std::uint32_t b) {
  return (positionOf(m, a) - positionOf(m, b)).squaredNorm();
}

// Adds the midpoint of edge (a, b) once per pass (shared by the triangles that use that edge).
class Midpoints {
 public:
  explicit Midpoints(desc::Mesh& m) : m_(m) {}
  std::uint32_t of(std::uint32_t a, std::uint32_t b) {
    const auto key = std::minmax(a, b);
    auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    const auto n = static_cast<std::uint32_t>(m_.positions.size() / 3);
    // 0.5 (a + b) in the same order for every caller: equal positions give an equal midpoint.
    for (int k = 0; k < 3; ++k)
      m_.positions.push_back(0.5f *
                             (m_.positions[3 * key.first + k] + m_.positions[3 * key.second + k]));
    if (m_.normals.size() == m_.positions.size() - 3) appendNormal(key.first, key.second);
    if (!m_.texcoords.empty())
      for (int k = 0; k < 2; ++k)
        m_.texcoords.push_back(
            0.5f * (m_.texcoords[2 * key.first + k] + m_.texcoords[2 * key.second + k]));
    index_.emplace(key, n);
    return n;
  }

 private:
  void appendNormal(std::uint32_t a, std::uint32_t b) {
    Eigen::Vector3f n(m_.normals[3 * a] + m_.normals[3 * b],
                      m_.normals[3 * a + 1] + m_.normals[3 * b + 1],
                      m_.normals[3 * a + 2] + m_.normals[3 * b + 2]);
    if (n.squaredNorm() > 0.0f) n.normalize();
    for (int k = 0; k < 3; ++k) m_.normals.push_back(n[k]);
  }
  desc::Mesh& m_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> index_;
};

// An edge by the positions of its ends (bit patterns, smaller end first), so that triangles
// sharing an edge through separate vertices of equal position (flat-shaded faces) see one edge.
using EdgeKey = std::array<std::uint32_t, 6>;

EdgeKey edgeKey(const desc::Mesh& m, std::uint32_t a, std::uint32_t b) {
  std::array<std::uint32_t, 3> pa{}, pb{};
  std::memcpy(pa.data(), &m.positions[3 * a], sizeof pa);
  std::memcpy(pb.data(), &m.positions[3 * b], sizeof pb);
  if (pb < pa) std::swap(pa, pb);
  return {pa[0], pa[1], pa[2], pb[0], pb[1], pb[2]};
}

struct TriEdges {
  std::array<EdgeKey, 3> key;  // edge k runs from vertex k to vertex k + 1
  int longest = 0;             // by length, ties by key: the same choice seen from any side
};

TriEdges edgesOf(const desc::Mesh& m, const Tri& v) {
  TriEdges e;
  std::array<float, 3> len2{};
  for (int k = 0; k < 3; ++k) {
    e.key[k] = edgeKey(m, v[k], v[(k + 1) % 3]);
    len2[k] = edgeLength2(m, v[k], v[(k + 1) % 3]);
  }
  for (int k = 1; k < 3; ++k)
    if (std::tie(len2[k], e.key[k]) > std::tie(len2[e.longest], e.key[e.longest])) e.longest = k;
  return e;
}

// One pass of conforming longest-edge bisection (Rivara): every triangle whose longest edge
// exceeds the limit has that edge marked; then any triangle with a marked edge has its longest
// edge marked too, until nothing changes; then each triangle is bisected at its longest edge and
// its halves at the other marked edges. Shared edges are split on both sides, and bisecting at
// the longest edge keeps the triangles from growing ever thinner. False when nothing was marked.
// `too_coarse(mesh, triangle)` says whether a triangle must be bisected this pass.
template <class TooCoarse>
bool refineOnce(desc::Mesh& m, const TooCoarse& too_coarse) {
  std::vector<Tri> tris;
  std::vector<TriEdges> edges;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    tris.push_back({m.indices[t], m.indices[t + 1], m.indices[t + 2]});
    edges.push_back(edgesOf(m, tris.back()));
  }
  std::set<EdgeKey> marked;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    if (too_coarse(m, tris[t])) marked.insert(edges[t].key[edges[t].longest]);
  }
  if (marked.empty()) return false;
  for (bool grew = true; grew;) {
    grew = false;
    for (const TriEdges& e : edges) {
      if (marked.count(e.key[e.longest])) continue;
      if (marked.count(e.key[0]) || marked.count(e.key[1]) || marked.count(e.key[2])) {
        marked.insert(e.key[e.longest]);
        grew = true;
      }
    }
  }
  Midpoints mid(m);
  std::vector<Tri> out;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const TriEdges& e = edges[t];
    const int r = e.longest;
    if (!marked.count(e.key[r])) {
      out.push_back(tris[t]);
      continue;
    }
    // Rotated so that the longest edge is (a, b); (b, c) and (c, a) are the others.
    const std::uint32_t a = tris[t][r], b = tris[t][(r + 1) % 3], c = tris[t][(r + 2) % 3];
    const std::uint32_t ab = mid.of(a, b);
    if (marked.count(e.key[(r + 1) % 3])) {
      const std::uint32_t bc = mid.of(b, c);
      out.push_back({ab, b, bc});
      out.push_back({ab, bc, c});
    } else {
      out.push_back({ab, b, c});
    }
    if (marked.count(e.key[(r + 2) % 3])) {
      const std::uint32_t ca = mid.of(c, a);
      out.push_back({a, ab, ca});
      out.push_back({ca, ab, c});
    } else {
      out.push_back({a, ab, c});
    }
  }
  m.indices.clear();
  for (const Tri& t : out) m.indices.insert(m.indices.end(), t.begin(), t.end());
  return true;
}

}  // namespace

desc::Mesh refineMesh(const desc::Mesh& mesh, float max_edge) {
  desc::Mesh m = mesh;
  // Every pass bisects each triangle whose longest edge is too long; 200 passes is a far bound.
  const float max2 = max_edge * max_edge;
  auto too_long = [max2](const desc::Mesh& mesh, const Tri& v) {
    for (int k = 0; k < 3; ++k)
      if (edgeLength2(mesh, v[k], v[(k + 1) % 3]) > max2) return true;
    return false;
  };
  for (int pass = 0; pass < 200 && refineOnce(m, too_long); ++pass) {
  }
  return m;
}

desc::Mesh refineForFixedCamera(const desc::Mesh& mesh, const Iso3& camera_from_mesh, double cone,
                                double max_angle, double min_edge) {
  desc::Mesh m = mesh;
  auto inCamera = [&](const desc::Mesh& mm, std::uint32_t i) -> Vec3 {
    return camera_from_mesh * positionOf(mm, i).cast<double>();
  };
  auto offAxis = [](const Vec3& p) {
    const double n = p.norm();
    return n > 0.0 ? std::acos(std::clamp(p.z() / n, -1.0, 1.0)) : 0.0;
  };
  // Widest angle one of its edges subtends, and whether the triangle may reach the cone: every
  // point of a triangle whose edges subtend at most A lies within A of a corner (A < 90 deg).
  auto spanAndReach = [&](const desc::Mesh& mm, const Tri& v) {
    std::array<Vec3, 3> p{inCamera(mm, v[0]), inCamera(mm, v[1]), inCamera(mm, v[2])};
    double span = 0.0, nearest = M_PI;
    for (int k = 0; k < 3; ++k) {
      const Vec3& a = p[k];
      const Vec3& b = p[(k + 1) % 3];
      if (a.norm() > 0.0 && b.norm() > 0.0)
        span = std::max(span, std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0)));
      nearest = std::min(nearest, offAxis(a));
    }
    return std::pair{span, span >= M_PI / 2 || nearest <= cone + span};
  };
  const float min2 = static_cast<float>(min_edge * min_edge);
  auto too_coarse = [&](const desc::Mesh& mm, const Tri& v) {
    const auto [span, reach] = spanAndReach(mm, v);
    if (!reach || span <= max_angle) return false;
    // Edges near the lens (one through it subtends 180 deg however short) stop at min_edge.
    for (int k = 0; k < 3; ++k)
      if (edgeLength2(mm, v[k], v[(k + 1) % 3]) > min2) return true;
    return false;
  };
  for (int pass = 0; pass < 200 && refineOnce(m, too_coarse); ++pass) {
  }
  std::vector<std::uint32_t> kept;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Tri v{m.indices[t], m.indices[t + 1], m.indices[t + 2]};
    if (spanAndReach(m, v).second) kept.insert(kept.end(), v.begin(), v.end());
  }
  m.indices = std::move(kept);
  return m;
}

float longestEdge(const desc::Mesh& m) {
  float longest2 = 0.0f;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k)
      longest2 = std::max(longest2, edgeLength2(m, m.indices[t + k], m.indices[t + (k + 1) % 3]));
  return std::sqrt(longest2);
}

std::vector<MeshChunk> splitIntoCells(const desc::Mesh& mesh, float cell) {
  using Cell = std::tuple<long, long, long>;
  std::map<Cell, std::vector<std::size_t>> cells;  // cell -> first index of each triangle
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Eigen::Vector3f c =
        (positionOf(mesh, mesh.indices[t]) + positionOf(mesh, mesh.indices[t + 1]) +
         positionOf(mesh, mesh.indices[t + 2])) /
        3.0f;
    cells[{std::lround(std::floor(c.x() / cell)), std::lround(std::floor(c.y() / cell)),
           std::lround(std::floor(c.z() / cell))}]
        .push_back(t);
  }
  std::vector<MeshChunk> chunks;
  for (const auto& [key, triangles] : cells) {
    MeshChunk ch;
    std::unordered_map<std::uint32_t, std::uint32_t> remap;
    const bool with_normals = mesh.normals.size() == mesh.positions.size();
    const bool with_uv = !mesh.texcoords.empty();
    for (std::size_t t : triangles)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t old = mesh.indices[t + static_cast<std::size_t>(k)];
        auto [it, fresh] = remap.emplace(old, static_cast<std::uint32_t>(remap.size()));
        if (fresh) {
          for (int j = 0; j < 3; ++j) ch.mesh.positions.push_back(mesh.positions[3 * old + j]);
          if (with_normals)
            for (int j = 0; j < 3; ++j) ch.mesh.normals.push_back(mesh.normals[3 * old + j]);
          if (with_uv)
            for (int j = 0; j < 2; ++j) ch.mesh.texcoords.push_back(mesh.texcoords[2 * old + j]);
        }
        ch.mesh.indices.push_back(it->second);
      }
    Eigen::AlignedBox3d box;
    for (std::size_t i = 0; i + 2 < ch.mesh.positions.size(); i += 3)
      box.extend(Vec3(ch.mesh.positions[i], ch.mesh.positions[i + 1], ch.mesh.positions[i + 2]));
    ch.centre = box.center();
    ch.radius = 0.5 * box.diagonal().norm();
    chunks.push_back(std::move(ch));
  }
  return chunks;
}

LodMesh::LodMesh(const desc::Mesh& mesh) : refined_(mesh) {
  Eigen::AlignedBox3d box;
  for (std::size_t i = 0; i + 2 < mesh.positions.size(); i += 3)
    box.extend(Vec3(mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]));
  if (box.isEmpty()) return;
  box_min_ = box.min();
  box_max_ = box.max();
  edges_.push_back(longestEdge(mesh));
  for (float edge = kLodCoarsestEdge; edge >= kLodFinestEdge * 0.999f; edge /= std::sqrt(2.0f))
    if (edge < edges_.back()) edges_.push_back(edge);
}

LodLevel& LodMesh::level(std::size_t k) {
  while (levels_.size() <= k) {
    const std::size_t next = levels_.size();
    LodLevel l;
    if (next == 0) {
      MeshChunk whole;
      whole.mesh = refined_;
      whole.centre = 0.5 * (box_min_ + box_max_);
      whole.radius = 0.5 * (box_max_ - box_min_).norm();
      l.chunks.push_back(std::move(whole));
    } else {
      refined_ = refineMesh(refined_, edges_[next]);
      l.chunks = splitIntoCells(refined_, kLodCellPerEdge * edges_[next]);
    }
    l.max_edge = longestEdge(refined_);
    levels_.push_back(std::move(l));
  }
  return levels_[k];
}

double LodMesh::distanceToBounds(const Vec3& p) const {
  const Vec3 outside = (box_min_ - p).cwiseMax(p - box_max_).cwiseMax(0.0);
  return outside.norm();
}

std::size_t LodMesh::chooseLevel(double edge) const {
  for (std::size_t k = 0; k < edges_.size(); ++k)
    if (edges_[k] <= edge) return k;
  return edges_.empty() ? 0 : edges_.size() - 1;
}

}  // namespace zt::render
