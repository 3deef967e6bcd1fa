// Geometry: tessellated primitives are closed, outward-facing and of the right size;
// meshes import with their nodes; broken references say what is there.
#include <gtest/gtest.h>

#include <cmath>

#include "somod/formats/io.h"
#include "somod/runtime/geometry.h"
#include "test_util.h"

namespace somod::runtime {
namespace {

// Signed volume by the divergence theorem: positive and exact only for a closed mesh whose
// triangles all wind counter-clockwise seen from outside.
double signedVolume(const Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.vertices[t[0]].cast<double>().dot(m.vertices[t[1]].cast<double>().cross(m.vertices[t[2]].cast<double>())) / 6.0;
  return v;
}

formats::Geometry primitive(formats::PrimitiveKind kind) {
  formats::Geometry g;
  g.primitive = kind;
  g.size = Vec3(0.2, 0.4, 0.6);
  g.radius = 0.1;
  g.height = 0.3;
  g.sides = 3;
  return g;
}

TEST(Geometry, PrimitivesHaveTheirVolumeAndFaceOutward) {
  using formats::PrimitiveKind;
  const double r = 0.1, h = 0.3;
  struct Case {
    PrimitiveKind kind;
    double volume;
    double tolerance;
  } cases[] = {
      {PrimitiveKind::Box, 0.2 * 0.4 * 0.6, 1e-6},
      {PrimitiveKind::Sphere, 4.0 / 3.0 * M_PI * r * r * r, 0.02},
      {PrimitiveKind::Cylinder, M_PI * r * r * h, 0.01},
      {PrimitiveKind::Cone, M_PI * r * r * h / 3.0, 0.01},
      {PrimitiveKind::Prism, 3.0 * std::sqrt(3.0) / 4.0 * r * r * h, 1e-5},
  };
  for (const Case& c : cases) {
    const Mesh m = tessellate(primitive(c.kind), 48);
    SCOPED_TRACE(formats::primitiveName(c.kind));
    EXPECT_NEAR(signedVolume(m), c.volume, c.volume * c.tolerance);
    ASSERT_EQ(m.normals.size(), m.vertices.size());
    for (const auto& t : m.triangles) {
      const Eigen::Vector3d a = m.vertices[t[0]].cast<double>(), b = m.vertices[t[1]].cast<double>(),
                            cc = m.vertices[t[2]].cast<double>();
      const Eigen::Vector3d face = (b - a).cross(cc - a);
      if (face.norm() < 1e-12) continue;
      EXPECT_GT(face.dot((a + b + cc) / 3.0), 0.0) << "a face points inward";
      EXPECT_GT(face.normalized().dot(m.normals[t[0]].cast<double>()), 0.0) << "normal against the face";
    }
    if (c.kind != PrimitiveKind::Prism) {  // a triangle's bounds are not centred on its centre
      EXPECT_NEAR(m.bounds().center().norm(), 0.0, 1e-6) << "primitives are centred on their origin";
    }
  }
}

TEST(Geometry, ConeAndPrismPointTheWayTheFormatSays) {
  const Aabb cone = tessellate(primitive(formats::PrimitiveKind::Cone)).bounds();
  EXPECT_NEAR(cone.min.z(), -0.15, 1e-6);
  EXPECT_NEAR(cone.max.z(), 0.15, 1e-6);
  const Mesh prism = tessellate(primitive(formats::PrimitiveKind::Prism));
  EXPECT_NEAR(prism.bounds().max.x(), 0.1, 1e-6) << "the first vertex points along +x";
  EXPECT_EQ(prism.triangleCount(), 3u * 2u + 2u);
}

TEST(Geometry, AabbTransforms) {
  Aabb b;
  b.add(Vec3(-1, -2, -3));
  b.add(Vec3(1, 2, 3));
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Vec3(10, 0, 0));
  t.rotate(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
  const Aabb moved = b.transformed(t);
  EXPECT_NEAR(moved.min.x(), 8, 1e-9);
  EXPECT_NEAR(moved.max.y(), 1, 1e-9);
  EXPECT_TRUE(Aabb().empty());
}

TEST(Geometry, SampleMeshesImportWithTheirNodes) {
  formats::Diagnostics d;
  auto door = MeshFile::load((test::samples() / "meshes" / "door.obj").string(), d);
  ASSERT_TRUE(door) << (d.empty() ? "" : d.items()[0].message);
  std::vector<std::string> names;
  for (const MeshNode& n : door->nodes()) names.push_back(n.name);
  EXPECT_EQ(names, (std::vector<std::string>{"frame", "leaf", "handle"}));
  const Aabb handle = door->node("handle")->mesh.bounds();
  EXPECT_NEAR(handle.center().x(), 0.8, 1e-4);
  EXPECT_NEAR(handle.size().z(), 0.3, 1e-4);
  // A 24-sided cylinder of radius 0.02 m and height 0.3 m, as scripts/make-meshes writes it.
  EXPECT_NEAR(signedVolume(door->node("handle")->mesh), 12 * 0.02 * 0.02 * std::sin(M_PI / 12) * 0.3, 1e-8);
  auto chair = MeshFile::load((test::samples() / "meshes" / "chair.obj").string(), d);
  ASSERT_TRUE(chair);
  EXPECT_EQ(chair->nodes().size(), 6u);
}

TEST(Geometry, PartMeshesResolveOrSayWhatIsThere) {
  formats::ObjectRead read = formats::readObjectFile((test::samples() / "objects" / "door.smobj").string());
  ASSERT_TRUE(read.ok());
  MeshCache cache;
  formats::Diagnostics d;
  for (std::size_t i = 0; i < read.object->parts.size(); ++i) EXPECT_TRUE(partMesh(*read.object, i, cache, d));
  EXPECT_TRUE(d.empty());
  formats::SmartObject broken = *read.object;
  broken.parts[2].geometry.node = "handel";
  auto none = partMesh(broken, 2, cache, d);
  EXPECT_FALSE(none);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.items()[0].message,
            "part 'handle': no node 'handel' with geometry in ../meshes/door.obj (it has: frame, leaf, handle)");
  EXPECT_EQ(d.items()[0].suggestion, "did you mean 'handle'?");
  EXPECT_GT(d.items()[0].line, 0);
}

TEST(Geometry, BrokenFilesAreDiagnostics) {
  const auto dir = test::tempDir("mesh");
  {
    std::ofstream out(dir / "garbage.obj");
    out << "this is not\x01 an obj file at all\nf 1 2 3\n";
  }
  formats::Diagnostics d;
  EXPECT_FALSE(MeshFile::load((dir / "garbage.obj").string(), d));
  EXPECT_FALSE(MeshFile::load((dir / "missing.glb").string(), d));
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d.items()[1].message, "mesh file does not exist");
}

}  // namespace
}  // namespace somod::runtime
