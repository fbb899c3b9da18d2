// The Renderer's passes: what is drawn in which order into which framebuffer, for a camera
// (pinhole, warped fisheye or direct fisheye) or the overhead view. The GL objects they draw with
// (context, programs, meshes, framebuffers, TV texture) are gl_resources.hpp.
#include "render/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

#include "core/geometry.hpp"
#include "render/lens_warp.hpp"
#include "render/lod.hpp"
#include "render/scene_meshes.hpp"
#include "render/shaders.hpp"

namespace zt::render {
namespace {

using Mat4f = Eigen::Matrix4f;

// rad: the direct fisheye path clips what lies farther than this off the optical axis, where
// the equidistant projection wraps round behind the lens. Any triangle reaching the image (at most
// 75 deg off axis) lies within lod_angle of it, so well inside.
constexpr double kLensClipAngle = 100.0 * M_PI / 180.0;
constexpr int kRayGridCell = 8;  // lens px, cell of the plane's ray grid (kPlaneVertexShader)

enum class BodyKind { Arena, Robot, Puck };

struct Pass {
  Eigen::Matrix4d view_proj;  // arena frame -> clip
  int width = 0, height = 0;
  bool labels = false;
  int skip_robot = -1;
  // Direct fisheye pass (render/lod.hpp) when set: lens intrinsics at this pass's resolution.
  const Lens* direct = nullptr;
  Iso3 camera = Iso3::Identity();  // pixy_optical frame in the arena (direct passes)
  int scale = 1;                   // pass pixels per lens pixel (direct passes)
};

// OpenGL eye coordinates look along -z with y up; the pixy_optical frame looks along +z with
// y down.
Eigen::Matrix4d opticalToEye() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(1, 1) = -1.0;
  m(2, 2) = -1.0;
  return m;
}

// Projection of a PinholeIntrinsics camera (image row 0 at the top = NDC y +1, i.e. the LAST row
// glReadPixels returns; the read-back is flipped).
Eigen::Matrix4d pinholeProjection(const PinholeIntrinsics& p, double n, double f) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = 2.0 * p.fx / p.width;
  m(0, 2) = 1.0 - 2.0 * p.cx / p.width;
  m(1, 1) = 2.0 * p.fy / p.height;
  m(1, 2) = 2.0 * p.cy / p.height - 1.0;
  m(2, 2) = -(f + n) / (f - n);
  m(2, 3) = -2.0 * f * n / (f - n);
  m(3, 2) = -1.0;
  return m;
}

Eigen::Matrix4d orthographic(double l, double r, double b, double t, double n, double f) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2.0 / (r - l);
  m(0, 3) = -(r + l) / (r - l);
  m(1, 1) = 2.0 / (t - b);
  m(1, 3) = -(t + b) / (t - b);
  m(2, 2) = -2.0 / (f - n);
  m(2, 3) = -(f + n) / (f - n);
  return m;
}

// Every visual vertex of the body, in the body frame.
std::vector<Vec3> visualVertices(const desc::BodyDescription& body) {
  std::vector<Vec3> out;
  for (const desc::Visual& v : body.visuals)
    for (std::size_t i = 0; i + 2 < v.mesh.positions.size(); i += 3)
      out.push_back(v.pose *
                    Vec3(v.mesh.positions[i], v.mesh.positions[i + 1], v.mesh.positions[i + 2]));
  return out;
}

// The six clip planes of a view-projection matrix (Gribb & Hartmann), each normalised so that
// plane . (p, 1) is the signed distance of arena point p, positive inside.
std::array<Eigen::Vector4d, 6> frustumPlanes(const Eigen::Matrix4d& m) {
  std::array<Eigen::Vector4d, 6> planes;
  for (int k = 0; k < 3; ++k) {
    planes[static_cast<std::size_t>(2 * k)] = (m.row(3) + m.row(k)).transpose();
    planes[static_cast<std::size_t>(2 * k + 1)] = (m.row(3) - m.row(k)).transpose();
  }
  for (Eigen::Vector4d& p : planes) p /= p.head<3>().norm();
  return planes;
}

// True when a body whose bounding sphere is `s` cannot reach the image: skipping it changes no
// pixel, it only saves the GPU its triangles.
bool outsideFrustum(const std::array<Eigen::Vector4d, 6>& planes, const Sphere& s,
                    const Iso3& body) {
  const Vec3 c = body * s.centre;
  for (const Eigen::Vector4d& p : planes)
    if (p.head<3>().dot(c) + p.w() < -s.radius) return true;
  return false;
}

std::uint32_t labelOf(BodyKind kind, int index, bool marker) {
  switch (kind) {
    case BodyKind::Arena:
      return kLabelArena;
    case BodyKind::Robot:
      return (marker ? kLabelMarker : kLabelRobot) + static_cast<std::uint32_t>(index);
    case BodyKind::Puck:
      return kLabelPuck + static_cast<std::uint32_t>(index);
  }
  return kLabelNothing;
}

using LensKey = std::tuple<int, double, double, int, int, int>;
LensKey keyOf(const LensDef& d, int sub) {
  return {static_cast<int>(d.model), d.h_fov, d.v_fov, d.width, d.height, sub};
}

// Label ids from a label pass's RGBA pixels (setLabel's encoding: bytes 0..2 = id bits 0..23).
std::vector<std::uint32_t> idsOf(const std::vector<std::uint8_t>& rgba) {
  std::vector<std::uint32_t> ids(rgba.size() / 4);
  for (std::size_t i = 0; i < ids.size(); ++i)
    ids[i] = std::uint32_t{rgba[i * 4]} | (std::uint32_t{rgba[i * 4 + 1]} << 8) |
             (std::uint32_t{rgba[i * 4 + 2]} << 16);
  return ids;
}

}  // namespace

struct Renderer::Impl {
  const RenderOptions& opt;
  OffscreenContext context;  // first made, last destroyed: every GL object below lives in it
  std::map<LensKey, GpuMesh> ray_grids;  // per lens and pass scale: the plane's grid of lens rays
  Program lit, screen, flat, lens_lit, lens_flat, plane;
  std::vector<LodItem> arena_lod, robot_lod, puck_lod;  // direct fisheye path
  // The robot seen by its own Pixy is fixed in that camera's frame, so what of it the lens can
  // see is found once per lens: each visual refined until its triangles subtend at most
  // lod_angle from the lens (refineForFixedCamera), only those within reach of the image kept.
  const desc::BodyDescription& robot_body;
  Iso3 pixy_in_robot = Iso3::Identity();
  bool has_pixy = false;
  std::map<LensKey, std::vector<DrawItem>> own_views;
  std::array<float, 4> panel_rect{}, panel_rgba{};  // bezel outline (m) and its lit colour
  const Program* current = nullptr;
  std::vector<DrawItem> arena, robot, puck;
  Sphere robot_sphere, puck_sphere;
  FieldTexture field;
  float black_level = 0.0f;
  const ImageRgba8& description_field;
  double arena_w, arena_h;
  Eigen::AlignedBox3d arena_bounds;
  FramebufferCache fbos;
  struct Warp {
    PinholeIntrinsics pinhole;
    WarpTable table;
  };
  std::map<LensKey, Warp> warps;
  std::vector<std::uint8_t> readback;

  Impl(const desc::WorldDescription& world, const RenderOptions& o)
      : opt(o),
        robot_body(world.robots.body),
        description_field(world.arena.field_image),
        arena_w(world.arena.width),
        arena_h(world.arena.height) {
    makeCurrent();
    buildProgram();
    arena = uploadBody(world.arena.body, /*is_arena=*/true);
    robot = uploadBody(world.robots.body, false);
    puck = uploadBody(world.pucks.body, false);
    if (opt.fisheye == FisheyeMethod::Direct) {
      arena_lod = uploadBodyLod(world.arena.body, true);
      robot_lod = uploadBodyLod(world.robots.body, false);
      puck_lod = uploadBodyLod(world.pucks.body, false);
      setPanel(world.arena.body);
      if (const desc::Frame* f = world.robots.body.findFrame("pixy_optical")) {
        pixy_in_robot = f->pose;
        has_pixy = true;
      }
    }
    robot_sphere = boundingSphere(visualVertices(world.robots.body));
    puck_sphere = boundingSphere(visualVertices(world.pucks.body));
    arena_bounds = boundsOf(visualVertices(world.arena.body));
    const double black_rel = world.arena.black_luminance / world.arena.peak_luminance;
    black_level =
        static_cast<float>(std::pow(std::clamp(black_rel, 0.0, 1.0), 1.0 / world.arena.gamma));
    field.create();
  }

  ~Impl() {
    makeCurrent();
    for (auto* items : {&arena, &robot, &puck})
      for (DrawItem& d : *items) releaseMesh(d.mesh);
    for (auto& [key, items] : own_views)
      for (DrawItem& d : items) releaseMesh(d.mesh);
    for (auto* items : {&arena_lod, &robot_lod, &puck_lod})
      for (LodItem& d : *items)
        for (auto& level : d.gpu)
          for (GpuMesh& g : level) releaseMesh(g);
    fbos.release();
    field.release();
    for (auto& [key, grid] : ray_grids) releaseMesh(grid);
    for (const Program* p : {&lit, &screen, &flat, &lens_lit, &lens_flat, &plane})
      if (p->id != 0) glDeleteProgram(p->id);
  }

  void makeCurrent() { context.makeCurrent(); }

  void buildProgram() {
    lit = linkProgram({kMeshVertexCommon, kVertexShader}, kLitFragment, "lit");
    screen = linkProgram({kMeshVertexCommon, kVertexShader}, kScreenFragment, "screen");
    flat = linkProgram({kMeshVertexCommon, kVertexShader}, kFlatFragment, "label");
    if (opt.fisheye != FisheyeMethod::Direct) return;
    lens_lit = linkProgram({kMeshVertexCommon, kLensVertexShader}, kLitFragment, "lens lit");
    lens_flat = linkProgram({kMeshVertexCommon, kLensVertexShader}, kFlatFragment, "lens label");
    plane = linkProgram({kPlaneVertexShader}, kPlaneFragment, "plane");
  }

  // Per-pass uniforms of every program (unused ones have location -1, which GL ignores).
  void setPassUniforms(const Pass& pass) {
    const Lighting& L = opt.lighting;
    const Vec3 to_light = -L.direction.normalized();
    for (const Program* p : {&lit, &screen, &flat, &lens_lit, &lens_flat, &plane}) {
      if (p->id == 0) continue;
      glUseProgram(p->id);
      if (pass.direct != nullptr) setLensUniforms(*p, pass);
      glUniform3f(p->to_light, float(to_light.x()), float(to_light.y()), float(to_light.z()));
      glUniform1f(p->ambient, L.ambient);
      glUniform1f(p->directional, L.directional);
      glUniform1f(p->inv_gamma, 1.0f / L.encoding_gamma);
      glUniform1f(p->black, black_level);
      const std::array<float, 4>& uv = field.uvMap();
      glUniform4f(p->uv_map, uv[0], uv[1], uv[2], uv[3]);
      glUniform1i(p->field, 0);
    }
    current = nullptr;
  }

  // Lens, viewport and camera uniforms of a direct fisheye pass.
  void setLensUniforms(const Program& p, const Pass& pass) {
    const Lens& lens = *pass.direct;
    const double k = pass.scale;
    glUniform4f(p.lens, float(lens.fx() * k), float(lens.fy() * k), float(pass.width / 2.0),
                float(pass.height / 2.0));
    glUniform4f(p.viewport, float(pass.width), float(pass.height), float(opt.near_clip),
                float(opt.far_clip));
    glUniform1f(p.cos_clip, float(std::cos(kLensClipAngle)));
    const Eigen::Matrix3f rot = pass.camera.rotation().cast<float>();
    glUniformMatrix3fv(p.cam_rot, 1, GL_FALSE, rot.data());
    const Eigen::Vector3f pos = pass.camera.translation().cast<float>();
    glUniform3f(p.cam_pos, pos.x(), pos.y(), pos.z());
    glUniform4f(p.screen_rect, 0.0f, 0.0f, float(arena_w), float(arena_h));
    glUniform4f(p.panel_rect, panel_rect[0], panel_rect[1], panel_rect[2], panel_rect[3]);
    glUniform4f(p.panel_rgba, panel_rgba[0], panel_rgba[1], panel_rgba[2], panel_rgba[3]);
    glUniform1i(p.label_mode, pass.labels ? 1 : 0);
    setLabel(p, kLabelArena);
  }

  // The plane's grid of lens rays for a direct pass (uploadRayGrid), made once per lens and scale.
  const GpuMesh& rayGrid(const Lens& lens, int scale) {
    const LensKey key = keyOf(lens.def(), scale);
    auto it = ray_grids.find(key);
    if (it != ray_grids.end()) return it->second;
    return ray_grids.emplace(key, uploadRayGrid(lens, scale, kRayGridCell)).first->second;
  }

  // One item's uniforms: `transform` into `transform_loc` (u_mvp of the pinhole programs,
  // u_model_view of the lens ones), the model matrix for the light, and its label id or colour.
  static void setItemUniforms(const Program& p, GLint transform_loc,
                              const Eigen::Matrix4d& transform, const Eigen::Matrix4d& model,
                              bool labels, std::uint32_t label, const std::array<float, 4>& rgba) {
    const Mat4f t = transform.cast<float>(), m = model.cast<float>();
    glUniformMatrix4fv(transform_loc, 1, GL_FALSE, t.data());
    glUniformMatrix4fv(p.model, 1, GL_FALSE, m.data());
    if (labels)
      setLabel(p, label);
    else
      glUniform4f(p.rgba, rgba[0], rgba[1], rgba[2], rgba[3]);
  }

  void use(const Program& p) {
    if (current == &p) return;
    glUseProgram(p.id);
    current = &p;
  }

  // The bezel: the panel visual's outline in the arena and the colour of its top face (lit as
  // kVertexShader lights a face looking up). Without a panel the plane is the screen alone.
  void setPanel(const desc::BodyDescription& arena_body) {
    panel_rect = {0.0f, 0.0f, static_cast<float>(arena_w), static_cast<float>(arena_h)};
    for (const desc::Visual& v : arena_body.visuals) {
      if (v.link != "panel" || v.mesh.positions.empty()) continue;
      Eigen::AlignedBox3d box;
      for (std::size_t i = 0; i + 2 < v.mesh.positions.size(); i += 3)
        box.extend(v.pose *
                   Vec3(v.mesh.positions[i], v.mesh.positions[i + 1], v.mesh.positions[i + 2]));
      panel_rect = {float(box.min().x()), float(box.min().y()), float(box.max().x()),
                    float(box.max().y())};
      const Lighting& L = opt.lighting;
      const double lambert = std::max(-L.direction.normalized().z(), 0.0);
      for (int k = 0; k < 3; ++k) {
        const double lin = std::clamp(
            v.rgba[static_cast<std::size_t>(k)] * (L.ambient + L.directional * lambert), 0.0, 1.0);
        panel_rgba[static_cast<std::size_t>(k)] =
            static_cast<float>(std::pow(lin, 1.0 / L.encoding_gamma));
      }
      panel_rgba[3] = 1.0f;
    }
  }

  // The TV shows the scene's field, else the description's.
  void updateField(const SceneState& s) {
    const ImageRgba8* img = s.field != nullptr ? s.field : &description_field;
    field.show(img, s.field != nullptr ? s.field_version : 0, arena_w, arena_h);
  }

  void drawItem(const DrawItem& d, const Eigen::Matrix4d& body, const Pass& pass,
                std::uint32_t label) {
    const Eigen::Matrix4d model = body * d.visual_pose;
    const Program& p = pass.labels ? flat : d.shading == Shading::Screen ? screen : lit;
    use(p);
    setItemUniforms(p, p.mvp, pass.view_proj * model, model, pass.labels, label, d.rgba);
    glBindVertexArray(d.mesh.vao);
    glDrawElements(GL_TRIANGLES, d.mesh.index_count, GL_UNSIGNED_INT, nullptr);
  }

  // Fixed order: robots by index, pucks by index, arena; opaque parts first, then (colour pass
  // only) the transparent ones, blended, without depth writes.
  void drawScene(const SceneState& s, const Pass& pass, bool transparent) {
    auto draw = [&](const std::vector<DrawItem>& items, const Eigen::Matrix4d& body, BodyKind kind,
                    int index) {
      for (const DrawItem& d : items)
        if ((d.shading == Shading::Transparent) == transparent)
          drawItem(d, body, pass, labelOf(kind, index, d.marker));
    };
    const auto planes = frustumPlanes(pass.view_proj);
    for (std::size_t i = 0; i < s.robots.size(); ++i)
      if (static_cast<int>(i) != pass.skip_robot &&
          !outsideFrustum(planes, robot_sphere, s.robots[i]))
        draw(robot, s.robots[i].matrix(), BodyKind::Robot, static_cast<int>(i));
    for (std::size_t i = 0; i < s.pucks.size(); ++i)
      if (!outsideFrustum(planes, puck_sphere, s.pucks[i]))
        draw(puck, s.pucks[i].matrix(), BodyKind::Puck, static_cast<int>(i));
    // The arena last: its large screen quad then fails the early depth test wherever a body
    // covers it (llvmpipe's cost is mostly per fragment).
    draw(arena, Eigen::Matrix4d::Identity(), BodyKind::Arena, 0);
  }

  void drawAny(const SceneState& s, const Pass& pass, bool transparent) {
    if (pass.direct != nullptr)
      drawDirectScene(s, pass, transparent);
    else
      drawScene(s, pass, transparent);
  }

  // True when a sphere (centre in the camera frame) lies wholly outside the lens's cone of
  // `max_angle` off axis or beyond the far clip: none of its triangles can reach a pixel.
  bool outsideCone(const Vec3& centre, double radius, double max_angle) const {
    const double dist = centre.norm();
    if (dist <= radius) return false;
    if (dist - radius > opt.far_clip) return true;
    const double off_axis = std::acos(std::clamp(centre.z() / dist, -1.0, 1.0));
    return off_axis - std::asin(radius / dist) > max_angle;
  }

  // One visual at the coarsest level whose edges subtend at most lod_angle from the camera,
  // only the chunks inside the lens's cone.
  void drawLod(LodItem& d, const Eigen::Matrix4d& body, const Eigen::Matrix4d& view,
               const Pass& pass, double max_angle, std::uint32_t label) {
    if (d.lod.levelCount() == 0) return;
    const Eigen::Matrix4d model = body * d.visual_pose;
    const Eigen::Matrix4d model_view = view * model;
    const Eigen::Matrix3d rot = model_view.topLeftCorner<3, 3>();
    const Vec3 shift = model_view.topRightCorner<3, 1>();
    const Vec3 camera_in_mesh = -(rot.transpose() * shift);
    const double edge =
        opt.lod_angle * std::max(d.lod.distanceToBounds(camera_in_mesh), opt.near_clip);
    const std::size_t level = d.lod.chooseLevel(edge);
    const std::vector<MeshChunk>& chunks = levelChunks(d, level);
    const Program& p = pass.labels ? lens_flat : lens_lit;
    bool uniforms_set = false;
    for (std::size_t k = 0; k < chunks.size(); ++k) {
      if (outsideCone(rot * chunks[k].centre + shift, chunks[k].radius, max_angle)) continue;
      if (!uniforms_set) {
        use(p);
        setCulling(d.cull);
        setItemUniforms(p, p.model_view, model_view, model, pass.labels, label, d.rgba);
        uniforms_set = true;
      }
      const GpuMesh& g = d.gpu[level][k];
      glBindVertexArray(g.vao);
      glDrawElements(GL_TRIANGLES, g.index_count, GL_UNSIGNED_INT, nullptr);
    }
  }

  // Back faces of closed, outward-wound meshes never show; culling them halves what llvmpipe sets
  // up and bins (the lens projection keeps the winding: it is orientation-preserving).
  static void setCulling(bool on) {
    if (on) {
      glEnable(GL_CULL_FACE);
      glCullFace(GL_BACK);
    } else {
      glDisable(GL_CULL_FACE);
    }
  }

  // The own robot's visuals as its Pixy can see them through `lens` (see own_views).
  const std::vector<DrawItem>& ownView(const Lens& lens, int scale, double max_angle) {
    const LensKey key = keyOf(lens.def(), scale);
    auto it = own_views.find(key);
    if (it != own_views.end()) return it->second;
    std::vector<DrawItem> items;
    const Iso3 camera_from_robot = pixy_in_robot.inverse();
    for (const desc::Visual& v : robot_body.visuals) {
      if (v.mesh.indices.empty()) continue;
      const Iso3 camera_from_mesh = camera_from_robot * v.pose;
      const desc::Mesh seen = refineForFixedCamera(v.mesh, camera_from_mesh, max_angle,
                                                   opt.lod_angle, 0.5 * opt.near_clip);
      if (seen.indices.empty()) continue;
      DrawItem d;
      static_cast<VisualLook&>(d) = lookOf(v, false);
      d.mesh = uploadMesh(seen);
      items.push_back(std::move(d));
    }
    return own_views.emplace(key, std::move(items)).first->second;
  }

  // Whether the camera of this pass is robot `body`'s own Pixy.
  bool isOwnCamera(const Pass& pass, const Iso3& body) const {
    return has_pixy && ((body.inverse() * pass.camera).matrix() - pixy_in_robot.matrix())
                               .cwiseAbs()
                               .maxCoeff() < 1e-9;
  }

  void drawOwnRobot(const Pass& pass, const Eigen::Matrix4d& view, const Iso3& body,
                    double max_angle, bool transparent, int index) {
    const Program& p = pass.labels ? lens_flat : lens_lit;
    for (const DrawItem& d : ownView(*pass.direct, pass.scale, max_angle)) {
      if ((d.shading == Shading::Transparent) != transparent) continue;
      const Eigen::Matrix4d model = body.matrix() * d.visual_pose;
      use(p);
      setCulling(d.cull);
      setItemUniforms(p, p.model_view, view * model, model, pass.labels,
                      labelOf(BodyKind::Robot, index, d.marker), d.rgba);
      glBindVertexArray(d.mesh.vao);
      glDrawElements(GL_TRIANGLES, d.mesh.index_count, GL_UNSIGNED_INT, nullptr);
    }
  }

  // Same order as drawScene; the plane z = 0 (screen and bezel) last among the opaque parts.
  void drawDirectScene(const SceneState& s, const Pass& pass, bool transparent) {
    const Eigen::Matrix4d view = pass.camera.inverse().matrix();
    // One pixel beyond the image corners, so that no chunk reaching a pixel is dropped.
    const double max_angle = pass.direct->maxFieldAngle() + 1.0 / pass.direct->fx();
    auto draw = [&](std::vector<LodItem>& items, const Sphere& sphere, const Eigen::Matrix4d& body,
                    BodyKind kind, int index) {
      const Vec3 c = (view * body * sphere.centre.homogeneous()).head<3>();
      if (outsideCone(c, sphere.radius, max_angle)) return;
      for (LodItem& d : items)
        if ((d.shading == Shading::Transparent) == transparent)
          drawLod(d, body, view, pass, max_angle, labelOf(kind, index, d.marker));
    };
    for (std::size_t i = 0; i < s.robots.size(); ++i) {
      if (static_cast<int>(i) == pass.skip_robot) continue;
      if (isOwnCamera(pass, s.robots[i]))
        drawOwnRobot(pass, view, s.robots[i], max_angle, transparent, static_cast<int>(i));
      else
        draw(robot_lod, robot_sphere, s.robots[i].matrix(), BodyKind::Robot, static_cast<int>(i));
    }
    for (std::size_t i = 0; i < s.pucks.size(); ++i)
      draw(puck_lod, puck_sphere, s.pucks[i].matrix(), BodyKind::Puck, static_cast<int>(i));
    for (LodItem& d : arena_lod)
      if ((d.shading == Shading::Transparent) == transparent)
        drawLod(d, Eigen::Matrix4d::Identity(), view, pass, max_angle, kLabelArena);
    setCulling(false);
    if (transparent) return;
    use(plane);
    const GpuMesh& grid = rayGrid(*pass.direct, pass.scale);
    glEnable(GL_CLIP_DISTANCE2);
    glEnable(GL_CLIP_DISTANCE3);
    glBindVertexArray(grid.vao);
    glDrawElements(GL_TRIANGLES, grid.index_count, GL_UNSIGNED_INT, nullptr);
    glDisable(GL_CLIP_DISTANCE2);
    glDisable(GL_CLIP_DISTANCE3);
  }

  Pass directPass(const Iso3& camera_in_arena, const Lens& lens, int scale, bool labels,
                  int skip_robot) const {
    Pass p;
    p.view_proj = Eigen::Matrix4d::Identity();
    p.width = lens.def().width * scale;
    p.height = lens.def().height * scale;
    p.labels = labels;
    p.skip_robot = skip_robot;
    p.direct = &lens;
    p.camera = camera_in_arena;
    p.scale = scale;
    return p;
  }

  // Binds the pass's framebuffer and clears it, with the fixed state every pass starts from.
  void beginPass(const Pass& pass) {
    const Fbo& f = fbos.get(pass.width, pass.height);
    glBindFramebuffer(GL_FRAMEBUFFER, f.fbo);
    glViewport(0, 0, pass.width, pass.height);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    const Lighting& L = opt.lighting;
    if (pass.labels)
      glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    else
      glClearColor(L.background.r / 255.0f, L.background.g / 255.0f, L.background.b / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  // The opaque parts, then (colour passes only) the transparent ones blended over them without
  // depth writes.
  void drawOpaqueThenTransparent(const SceneState& s, const Pass& pass) {
    drawAny(s, pass, false);
    if (pass.labels) return;
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    drawAny(s, pass, true);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }

  // One pass into a w x h framebuffer; returns the pixels top row first.
  const std::vector<std::uint8_t>& renderPass(const SceneState& s, const Pass& pass) {
    makeCurrent();
    if (!pass.labels) updateField(s);
    beginPass(pass);
    setPassUniforms(pass);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, field.id());
    if (pass.direct != nullptr) {
      glEnable(GL_CLIP_DISTANCE0);
      glEnable(GL_CLIP_DISTANCE1);
    }
    drawOpaqueThenTransparent(s, pass);
    glBindVertexArray(0);
    glDisable(GL_CLIP_DISTANCE0);
    glDisable(GL_CLIP_DISTANCE1);
    readTopRowFirst(pass.width, pass.height, readback);
    return readback;
  }

  Pass cameraPass(const Iso3& camera_in_arena, const PinholeIntrinsics& p, bool labels,
                  int skip_robot) const {
    const Eigen::Matrix4d view = opticalToEye() * camera_in_arena.inverse().matrix();
    return {pinholeProjection(p, opt.near_clip, opt.far_clip) * view, p.width, p.height, labels,
            skip_robot};
  }

  // A camera image through the lens drawn directly (Pass::direct), supersampled; the label
  // pass at the lens resolution.
  ImageRgba8 directCamera(const SceneState& s, const Iso3& camera_in_arena, const Lens& lens,
                          LabelImage* labels, int skip_robot) {
    const int ss = opt.supersample;
    ImageRgba8 fine;
    fine.width = lens.def().width * ss;
    fine.height = lens.def().height * ss;
    fine.rgba = renderPass(s, directPass(camera_in_arena, lens, ss, false, skip_robot));
    ImageRgba8 out = averageDown(fine, ss);
    if (labels != nullptr) {
      labels->width = lens.def().width;
      labels->height = lens.def().height;
      labels->ids = idsOf(renderPass(s, directPass(camera_in_arena, lens, 1, true, skip_robot)));
    }
    return out;
  }

  // A camera image through a pinhole: the lens's own, or for an equidistant lens the pinhole
  // holding its rays, resampled through the warp table (bilinear colour, nearest label).
  ImageRgba8 pinholeCamera(const SceneState& s, const Iso3& camera_in_arena, const Lens& lens,
                           LabelImage* labels, int skip_robot) {
    const int ss = opt.supersample;
    const bool warped = lens.def().model == LensModel::Equidistant;
    const Warp& colour_warp = warpFor(lens, ss);
    const auto& pixels =
        renderPass(s, cameraPass(camera_in_arena, colour_warp.pinhole, false, skip_robot));
    ImageRgba8 fine;
    if (warped) {
      fine = warpBilinear(pixels, colour_warp.pinhole, colour_warp.table);
    } else {
      fine.width = colour_warp.pinhole.width;
      fine.height = colour_warp.pinhole.height;
      fine.rgba = pixels;
    }
    ImageRgba8 out = averageDown(fine, ss);
    if (labels != nullptr) {
      const Warp& label_warp = warpFor(lens, 1);
      std::vector<std::uint32_t> ids =
          idsOf(renderPass(s, cameraPass(camera_in_arena, label_warp.pinhole, true, skip_robot)));
      labels->width = lens.def().width;
      labels->height = lens.def().height;
      labels->ids =
          warped ? warpNearest(ids, label_warp.pinhole, label_warp.table) : std::move(ids);
    }
    return out;
  }

  const Warp& warpFor(const Lens& lens, int sub) {
    const LensKey key = keyOf(lens.def(), sub);
    auto it = warps.find(key);
    if (it != warps.end()) return it->second;
    Warp w;
    w.pinhole = pinholeFor(lens, sub);
    if (lens.def().model == LensModel::Equidistant) w.table = warpTable(lens, sub, w.pinhole);
    return warps.emplace(key, std::move(w)).first->second;
  }
};

RenderOptions cameraRenderOptions(const desc::WorldDescription& world) {
  const desc::CameraRenderDef& c = world.camera.render;
  RenderOptions o;
  o.supersample = c.supersample;
  o.fisheye =
      c.fisheye == desc::FisheyeRendering::Warp ? FisheyeMethod::Warp : FisheyeMethod::Direct;
  o.lod_angle = c.lod_angle;
  return o;
}

Renderer::Renderer(const desc::WorldDescription& world, const RenderOptions& options)
    : options_(options) {
  if (options_.supersample < 1 || options_.supersample > 4)
    throw std::invalid_argument("render: supersample must be 1..4");
  impl_ = std::make_unique<Impl>(world, options_);
}

Renderer::~Renderer() = default;

ImageRgba8 Renderer::renderCamera(const SceneState& s, const Iso3& camera_in_arena,
                                  const LensDef& lens_def, LabelImage* labels, int skip_robot) {
  const std::string problem = Lens::validate(lens_def);
  if (!problem.empty()) throw std::invalid_argument("render: lens: " + problem);
  const Lens lens(lens_def);
  if (lens_def.model == LensModel::Equidistant && options_.fisheye == FisheyeMethod::Direct) {
    const std::string why = Lens::renderable(lens_def);
    if (!why.empty()) throw std::invalid_argument("render: lens: " + why);
    return impl_->directCamera(s, camera_in_arena, lens, labels, skip_robot);
  }
  return impl_->pinholeCamera(s, camera_in_arena, lens, labels, skip_robot);
}

ImageRgba8 Renderer::renderOverhead(const SceneState& s, int width_px) {
  if (width_px < 1) throw std::invalid_argument("render: overhead width must be >= 1 px");
  const Eigen::AlignedBox3d& b = impl_->arena_bounds;
  const double w = b.sizes().x(), h = b.sizes().y();
  const int ss = options_.supersample;
  const int height_px = std::max(1, static_cast<int>(std::lround(width_px * h / w)));
  // Eye 1 m above the highest arena part, looking straight down (-z): eye x, y = arena x, y.
  const double eye_z = b.max().z() + 1.0;
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view(2, 3) = -eye_z;
  const Pass pass{orthographic(b.min().x(), b.max().x(), b.min().y(), b.max().y(), 0.0,
                               eye_z - b.min().z() + 0.01) *
                      view,
                  width_px * ss, height_px * ss, false, -1};
  ImageRgba8 fine;
  fine.width = pass.width;
  fine.height = pass.height;
  fine.rgba = impl_->renderPass(s, pass);
  return averageDown(fine, ss);
}

std::uint64_t Renderer::fieldUploads() const {
  return impl_->field.uploads();
}

Iso3 pixyCameraPose(const desc::BodyDescription& robot, const Iso3& robot_in_arena) {
  const desc::Frame* f = robot.findFrame("pixy_optical");
  if (f == nullptr)
    throw std::invalid_argument("render: robot " + robot.name + " has no pixy_optical frame");
  return robot_in_arena * f->pose;
}

}  // namespace zt::render
