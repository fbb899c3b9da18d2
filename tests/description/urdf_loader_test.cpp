#include "description/urdf_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <unistd.h>

#include "core/paths.hpp"
#include "description/image_file.hpp"
#include "test_support.hpp"

namespace zt::desc {
namespace {

using test::data;
using test::endsWith;
using test::inputError;
using test::startsWith;

constexpr double kEps = 1e-12;

const CollisionShape* shapeOf(const BodyDescription& b, const std::string& link) {
  for (const CollisionShape& s : b.shapes) {
    if (s.link == link) return &s;
  }
  return nullptr;
}

const Visual* visualOf(const BodyDescription& b, const std::string& link) {
  for (const Visual& v : b.visuals) {
    if (v.link == link) return &v;
  }
  return nullptr;
}

// Every triangle of a mesh centred on its origin faces away from the centre (outward winding).
void expectOutwardWinding(const Mesh& m) {
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = m.indices[t + static_cast<std::size_t>(k)];
      p[k] = Vec3(m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]);
    }
    const Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]);
    const Vec3 centroid = (p[0] + p[1] + p[2]) / 3.0;
    ASSERT_GT(n.dot(centroid), 0.0) << "triangle " << t / 3 << " faces inwards";
  }
}

TEST(UrdfLoader, FixedJointsComposeLinkPosesInTheRootFrame) {
  const BodyDescription b = loadBody(data("urdf/two_link.urdf"), BodyRole::Puck);
  EXPECT_EQ(b.name, "two_link");
  ASSERT_EQ(b.frames.size(), 3u);
  EXPECT_EQ(b.frames[0].name, "base");
  EXPECT_TRUE(b.frames[0].pose.isApprox(Iso3::Identity()));

  const Frame* arm = b.findFrame("arm");
  ASSERT_NE(arm, nullptr);
  EXPECT_TRUE(arm->pose.translation().isApprox(Vec3(0.1, 0.0, 0.0)));
  EXPECT_TRUE(arm->pose.linear().isApprox(
      Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()).toRotationMatrix()));

  // tip sits at (0.02, 0, 0.01) in the arm frame, which is yawed 90 degrees: (0.1, 0.02, 0.01) in
  // the root.
  const Frame* tip = b.findFrame("tip");
  ASSERT_NE(tip, nullptr);
  EXPECT_LT((tip->pose.translation() - Vec3(0.1, 0.02, 0.01)).norm(), kEps);
  EXPECT_EQ(b.findFrame("no_such_link"), nullptr);

  // The arm's cylinder, 5 cm along the arm's x, ends up along the root's +y.
  const CollisionShape* cyl = shapeOf(b, "arm");
  ASSERT_NE(cyl, nullptr);
  EXPECT_EQ(cyl->kind, ShapeKind::Cylinder);
  EXPECT_DOUBLE_EQ(cyl->radius, 0.01);
  EXPECT_DOUBLE_EQ(cyl->length, 0.1);
  EXPECT_LT((cyl->pose.translation() - Vec3(0.1, 0.05, 0.0)).norm(), kEps);
  const CollisionShape* box = shapeOf(b, "base");
  ASSERT_NE(box, nullptr);
  EXPECT_EQ(box->kind, ShapeKind::Box);
  EXPECT_TRUE(box->box_size.isApprox(Vec3(0.1, 0.08, 0.02)));
}

TEST(UrdfLoader, InertialsCombineByTheParallelAxisTheoremNotFromShapes) {
  const BodyDescription b = loadBody(data("urdf/two_link.urdf"), BodyRole::Puck);
  // base: 2 kg at (0, 0, 0), I = diag(0.01, 0.01, 0.01).
  // arm: 1 kg at (0.1, 0.05, 0) (its (0.05, 0, 0) yawed 90 degrees), diag(0.001, 0.002, 0.003) in
  // its own
  //      axes = diag(0.002, 0.001, 0.003) in root axes. tip: no <inertial>, contributes nothing.
  // COM = (0.1, 0.05, 0) / 3. Offsets from the COM: base d = (-1/30, -1/60, 0), arm d = (1/15,
  // 1/30, 0).
  EXPECT_DOUBLE_EQ(b.mass, 3.0);
  EXPECT_LT((b.com - Vec3(1.0 / 30.0, 1.0 / 60.0, 0.0)).norm(), kEps);
  // Ixx = 0.01 + 2 (1/60)^2 + 0.002 + (1/30)^2            = 0.012 + 1/1800 + 1/900     =
  // 0.0136666... Iyy = 0.01 + 2 (1/30)^2 + 0.001 + (1/15)^2            = 0.011 + 2/900 + 4/900 =
  // 0.0176666... Izz = 0.01 + 2 (1/900 + 1/3600) + 0.003 + 5/900       = 0.013 + 10/3600 + 5/900 =
  // 0.0213333... Ixy = -(2 (-1/30)(-1/60) + 1 (1/15)(1/30))            = -(1/900 + 2/900) =
  // -0.0033333...
  Eigen::Matrix3d expected;
  expected << 0.012 + 1.0 / 1800 + 1.0 / 900, -3.0 / 900, 0.0,  //
      -3.0 / 900, 0.011 + 6.0 / 900, 0.0,                       //
      0.0, 0.0, 0.013 + 10.0 / 3600 + 5.0 / 900;
  EXPECT_LT((b.inertia - expected).norm(), 1e-15) << b.inertia;
}

TEST(UrdfLoader, PrimitiveVisualsAreTessellatedWithTheirMaterials) {
  const BodyDescription b = loadBody(data("urdf/two_link.urdf"), BodyRole::Puck);
  ASSERT_EQ(b.visuals.size(), 3u);
  const Visual* box = visualOf(b, "base");
  const Visual* cyl = visualOf(b, "arm");
  const Visual* sphere = visualOf(b, "tip");
  ASSERT_TRUE(box != nullptr && cyl != nullptr && sphere != nullptr);

  EXPECT_EQ(box->mesh.indices.size() / 3, 12u);
  EXPECT_EQ(cyl->mesh.indices.size() / 3, 4u * 32u);
  EXPECT_EQ(sphere->mesh.indices.size() / 3, 32u * (2u * 16u - 2u));
  for (const Visual* v : {box, cyl, sphere}) {
    EXPECT_EQ(v->mesh_file, "");
    EXPECT_EQ(v->mesh.normals.size(), v->mesh.positions.size());
    EXPECT_EQ(v->mesh.texcoords.size() / 2, v->mesh.positions.size() / 3);
    expectOutwardWinding(v->mesh);
  }
  // Box extents are the URDF size.
  float max_x = 0.0f;
  for (std::size_t i = 0; i < box->mesh.positions.size(); i += 3)
    max_x = std::max(max_x, box->mesh.positions[i]);
  EXPECT_FLOAT_EQ(max_x, 0.05f);

  // A named material defined at robot level, an inline one, and none (the default grey).
  EXPECT_EQ(box->material, "blue");
  EXPECT_FLOAT_EQ(box->rgba[2], 0.9f);
  EXPECT_EQ(cyl->material, "red");
  EXPECT_FLOAT_EQ(cyl->rgba[0], 1.0f);
  EXPECT_FLOAT_EQ(cyl->rgba[3], 0.5f);
  EXPECT_EQ(sphere->material, "");
  EXPECT_FLOAT_EQ(sphere->rgba[0], 0.7f);
  EXPECT_LT((cyl->pose.translation() - Vec3(0.1, 0.05, 0.0)).norm(), kEps);
}

TEST(UrdfLoader, RobotUrdfLoadsWithAPackageMeshAsAScaledConvexHull) {
  const BodyDescription b = loadBody(data("urdf/robot.urdf"), BodyRole::Robot);
  EXPECT_DOUBLE_EQ(b.mass, 0.25);
  EXPECT_LT((b.com - Vec3(0.0, 0.0, 0.015)).norm(), kEps);
  for (const char* name :
       {"base_link", "left_track", "right_track", "skirt", "pixy", "pixy_optical", "marker",
        "proximity_front", "line_sensor_dn1", "line_sensor_dn5"}) {
    EXPECT_NE(b.findFrame(name), nullptr) << name;
  }
  const CollisionShape* skirt = shapeOf(b, "skirt");
  ASSERT_NE(skirt, nullptr);
  EXPECT_EQ(skirt->kind, ShapeKind::ConvexHull);
  ASSERT_EQ(skirt->hull_points.size(), 8u);  // the cube's corners, once each
  for (const Vec3& p : skirt->hull_points) {
    EXPECT_NEAR(std::abs(p.x()), 0.06, 1e-7);
    EXPECT_NEAR(std::abs(p.y()), 0.05, 1e-7);
    EXPECT_NEAR(std::abs(p.z()), 0.005, 1e-7);
  }
  EXPECT_LT((skirt->pose.translation() - Vec3(0.0, 0.0, 0.005)).norm(), kEps);

  const Visual* v = visualOf(b, "skirt");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(
      std::filesystem::path(v->mesh_file),
      sourceRoot() / "tests/data/description/meshes/cube.obj");  // package://<pkg>/ = the repo root
  EXPECT_EQ(v->material, "skirt_white");
  EXPECT_FLOAT_EQ(v->rgba[2], 0.9f);
  EXPECT_EQ(v->mesh.indices.size() / 3, 12u);
  EXPECT_EQ(v->mesh.texcoords.size() / 2, v->mesh.positions.size() / 3);
  expectOutwardWinding(v->mesh);

  const Frame* optical = b.findFrame("pixy_optical");
  ASSERT_NE(optical, nullptr);
  EXPECT_LT((optical->pose.translation() - Vec3(0.04, 0.0, 0.06)).norm(), kEps);
}

TEST(UrdfLoader, NonFixedJointIsRejectedWithItsName) {
  const InputError e =
      inputError([] { loadBody(data("urdf/continuous_joint.urdf"), BodyRole::Puck); });
  EXPECT_TRUE(endsWith(e.file(), "continuous_joint.urdf")) << e.file();
  EXPECT_EQ(e.field(), "joint wheel_joint");
  EXPECT_EQ(e.expected(), "type fixed (links are merged into one rigid body)");
}

TEST(UrdfLoader, MalformedUrdfIsRejectedWithUrdfdomsReason) {
  const InputError e = inputError([] { loadBody(data("urdf/malformed.urdf"), BodyRole::Puck); });
  EXPECT_TRUE(endsWith(e.file(), "malformed.urdf"));
  EXPECT_EQ(e.field(), "urdf");
  EXPECT_TRUE(startsWith(e.expected(), "a well-formed URDF (urdfdom: ")) << e.expected();
  EXPECT_GT(e.expected().size(), std::string("a well-formed URDF (urdfdom: )").size());

  const InputError missing =
      inputError([] { loadBody(data("urdf/no_such_file.urdf"), BodyRole::Puck); });
  EXPECT_EQ(missing.field(), "urdf");
  EXPECT_EQ(missing.expected(), "a readable URDF file");
}

// urdfdom's own file reader logs a missing path as a printf format; `%s` in it read stray memory.
TEST(UrdfLoader, MissingUrdfWhosePathLooksLikeAPrintfFormatIsRejectedNamingIt) {
  const InputError e =
      inputError([] { loadBody(data("urdf/no_such_%s%s%s%s%n.urdf"), BodyRole::Arena); });
  EXPECT_TRUE(endsWith(e.file(), "no_such_%s%s%s%s%n.urdf")) << e.file();
  EXPECT_EQ(e.field(), "urdf");
  EXPECT_EQ(e.expected(), "a readable URDF file");
}

TEST(UrdfLoader, MissingRobotFrameIsRejectedWithTheLinkName) {
  const InputError e =
      inputError([] { loadBody(data("urdf/robot_missing_dn3.urdf"), BodyRole::Robot); });
  EXPECT_TRUE(endsWith(e.file(), "robot_missing_dn3.urdf"));
  EXPECT_EQ(e.field(), "link line_sensor_dn3");
  EXPECT_EQ(e.expected(), "a link named line_sensor_dn3 (front line sensor frame)");
}

TEST(UrdfLoader, TrackWithFewerThanTwoContactSpheresIsRejected) {
  const InputError e =
      inputError([] { loadBody(data("urdf/robot_one_sphere_track.urdf"), BodyRole::Robot); });
  EXPECT_EQ(e.field(), "link left_track");
  EXPECT_TRUE(startsWith(e.expected(), "at least 2 sphere collisions")) << e.expected();
}

TEST(UrdfLoader, UnreadableMeshIsRejectedWithTheMeshPathAndLink) {
  const InputError broken =
      inputError([] { loadBody(data("urdf/broken_mesh.urdf"), BodyRole::Puck); });
  EXPECT_TRUE(endsWith(broken.file(), "broken.stl")) << broken.file();
  EXPECT_EQ(broken.field(), "link body visual mesh");
  EXPECT_TRUE(startsWith(broken.expected(), "a mesh assimp can read (")) << broken.expected();

  const InputError missing =
      inputError([] { loadBody(data("urdf/missing_mesh.urdf"), BodyRole::Puck); });
  EXPECT_EQ(std::filesystem::path(missing.file()),
            sourceRoot() / "tests/data/description/meshes/absent.stl");
  EXPECT_EQ(missing.field(), "link body collision mesh");
  EXPECT_TRUE(startsWith(missing.expected(), "a mesh assimp can read (")) << missing.expected();
}

TEST(UrdfLoader, ArenaIsStaticWithItsScreenFootprintAtTheOrigin) {
  const BodyDescription arena = loadBody(data("urdf/arena.urdf"), BodyRole::Arena);
  EXPECT_EQ(arena.mass, 0.0);
  EXPECT_EQ(arena.shapes.size(), 2u);

  const InputError raised =
      inputError([] { loadBody(data("urdf/arena_raised_screen.urdf"), BodyRole::Arena); });
  EXPECT_EQ(raised.field(), "link screen");
  EXPECT_TRUE(startsWith(raised.expected(), "one box collision with its top face at z = 0"))
      << raised.expected();

  const InputError massive =
      inputError([] { loadBody(data("urdf/two_link.urdf"), BodyRole::Arena); });
  EXPECT_EQ(massive.field(), "link base");
  EXPECT_TRUE(startsWith(massive.expected(), "a total <inertial> mass of 0 kg"))
      << massive.expected();
}

TEST(UrdfLoader, PuckWithoutMassIsRejected) {
  const InputError e = inputError([] { loadBody(data("urdf/arena.urdf"), BodyRole::Puck); });
  EXPECT_EQ(e.field(), "link tv");
  EXPECT_TRUE(startsWith(e.expected(), "a total <inertial> mass > 0 kg")) << e.expected();
}

TEST(MeshLoader, ScaleAppliesToPositionsAndKeepsNormalsUnitAndWindingOutward) {
  const Mesh m = loadMesh(data("meshes/cube.obj"), Vec3(2.0, 3.0, 4.0));
  ASSERT_EQ(m.indices.size() / 3, 12u);  // six quads, triangulated
  ASSERT_EQ(m.positions.size(), m.normals.size());
  ASSERT_EQ(m.texcoords.size() / 2, m.positions.size() / 3);
  for (std::size_t i = 0; i < m.positions.size(); i += 3) {
    EXPECT_FLOAT_EQ(std::abs(m.positions[i]), 1.0f);
    EXPECT_FLOAT_EQ(std::abs(m.positions[i + 1]), 1.5f);
    EXPECT_FLOAT_EQ(std::abs(m.positions[i + 2]), 2.0f);
    const Vec3 n(m.normals[i], m.normals[i + 1], m.normals[i + 2]);
    EXPECT_NEAR(n.norm(), 1.0, 1e-6);
  }
  expectOutwardWinding(m);
  // A mirroring scale keeps triangles facing outwards.
  expectOutwardWinding(loadMesh(data("meshes/cube.obj"), Vec3(-1.0, 1.0, 1.0)));
}

TEST(MeshLoader, UnreadableFileIsAnInputErrorNamingTheFile) {
  const InputError e = inputError([] { loadMesh(data("meshes/broken.stl"), Vec3::Ones()); });
  EXPECT_TRUE(endsWith(e.file(), "broken.stl"));
  EXPECT_TRUE(startsWith(e.expected(), "a mesh assimp can read ("));
}

// Meshes and PNGs are decoded once per content of a file (description/detail/file_cache.hpp): a
// file rewritten between two loads in one process must be read again, not served from before.
std::filesystem::path freshFolder(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("zt_file_cache_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(MeshLoader, AFileRewrittenBetweenLoadsIsReadAgain) {
  const std::filesystem::path file = freshFolder("mesh") / "shape.obj";
  std::filesystem::copy_file(data("meshes/cube.obj"), file);
  EXPECT_EQ(loadMesh(file, Vec3::Ones()).indices.size() / 3, 12u);
  std::ofstream(file) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  EXPECT_EQ(loadMesh(file, Vec3::Ones()).indices.size() / 3, 1u);
  std::filesystem::copy_file(data("meshes/cube.obj"), file,
                             std::filesystem::copy_options::overwrite_existing);
  EXPECT_EQ(loadMesh(file, Vec3::Ones()).indices.size() / 3, 12u);
}

TEST(PngReader, AFileRewrittenBetweenLoadsIsReadAgain) {
  const std::filesystem::path file = freshFolder("png") / "field.png";
  writePngFile(file, ImageRgba8::filled(2, 1, Rgba8{10, 20, 30, 255}));
  EXPECT_EQ(readPngFile(file, "arena.field").width, 2);
  writePngFile(file, ImageRgba8::filled(3, 1, Rgba8{10, 20, 30, 255}));
  const ImageRgba8 again = readPngFile(file, "arena.field");
  EXPECT_EQ(again.width, 3);
  EXPECT_EQ(again.rgba[0], 10);
}

}  // namespace
}  // namespace zt::desc
