// Geometry the runtime and the modeler draw, ray-cast and collide with: triangle meshes
// tessellated from primitives or imported with assimp, and axis-aligned bounds.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

#include "somod/formats/diagnostics.h"
#include "somod/formats/object.h"
#include "somod/runtime/export.h"

namespace somod::runtime {

using Vec3 = Eigen::Vector3d;

/// An axis-aligned box; empty() until a point is added.
struct Aabb {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());   ///< metres
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());  ///< metres

  bool empty() const { return (min.array() > max.array()).any(); }
  void add(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void add(const Aabb& b) {
    if (!b.empty()) {
      add(b.min);
      add(b.max);
    }
  }
  Vec3 center() const { return 0.5 * (min + max); }
  Vec3 size() const { return empty() ? Vec3::Zero() : Vec3(max - min); }
  /// The bounds of this box after a rigid transform.
  SOMOD_RUNTIME_EXPORT Aabb transformed(const Eigen::Isometry3d& t) const;
};

/// A triangle mesh in one frame (metres). Normals are per vertex; flat faces have vertices
/// of their own so their normals stay flat.
struct Mesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  std::size_t triangleCount() const { return triangles.size(); }
  /// Bounds of the vertices.
  SOMOD_RUNTIME_EXPORT Aabb bounds() const;
  /// Appends another mesh, transformed.
  SOMOD_RUNTIME_EXPORT void append(const Mesh& other,
                                   const Eigen::Isometry3d& t = Eigen::Isometry3d::Identity());
  /// Surface area, square metres.
  SOMOD_RUNTIME_EXPORT double area() const;
};

/// Tessellates an inline primitive; round shapes use `segments` around their axis.
SOMOD_RUNTIME_EXPORT Mesh tessellate(const formats::Geometry& primitive, int segments = 32);

/// One node of an imported file: its name and its geometry (with the node's transform
/// chain in the file applied, descendants included).
struct MeshNode {
  std::string name;
  std::string parent;            ///< empty for children of the root
  std::size_t ownTriangles = 0;  ///< triangles of the node's own meshes
  Mesh mesh;                     ///< own meshes and those of every descendant
};

/// What import does with the file beyond reading it.
struct ImportOptions {
  bool generateNormals = true;  ///< smooth normals where the file has none
  bool joinVertices = true;     ///< merge identical vertices (slower on huge files)
};

/// A mesh file read with assimp (any format it reads).
class SOMOD_RUNTIME_EXPORT MeshFile {
 public:
  /// Reads a file; on failure returns null and a diagnostic naming the file.
  static std::shared_ptr<const MeshFile> load(const std::string& path, formats::Diagnostics& out,
                                              const ImportOptions& options = {});
  /// Every named node that holds geometry itself or below it, in file order.
  const std::vector<MeshNode>& nodes() const { return nodes_; }
  /// The node of that name, or null.
  const MeshNode* node(const std::string& name) const;
  /// The whole file's geometry.
  const Mesh& whole() const { return whole_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<MeshNode> nodes_;
  Mesh whole_;
};

/// Imported files by path, each read once; safe to share between threads.
class SOMOD_RUNTIME_EXPORT MeshCache {
 public:
  std::shared_ptr<const MeshFile> get(const std::string& path, formats::Diagnostics& out);

 private:
  std::mutex mutex_;
  std::unordered_map<std::string, std::shared_ptr<const MeshFile>> files_;
};

/// The geometry of one part: its primitive tessellated, or its mesh node looked up (the
/// mesh path is relative to objectDir). Diagnostics name the object file and the part.
SOMOD_RUNTIME_EXPORT std::shared_ptr<const Mesh> partMesh(const formats::SmartObject& object,
                                                          std::size_t partIndex, MeshCache& cache,
                                                          formats::Diagnostics& out);

}  // namespace somod::runtime
