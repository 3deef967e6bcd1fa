// Mesh files through assimp: every node's meshes baked into file coordinates, per node and
// for the whole file; parts of objects reference nodes by name.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <filesystem>
#include <functional>

#include "somod/formats/suggest.h"
#include "somod/runtime/geometry.h"

namespace somod::runtime {

namespace {

formats::Diagnostic fileError(const std::string& path, std::string message) {
  formats::Diagnostic d;
  d.code = "mesh-import";
  d.file = path;
  d.message = std::move(message);
  return d;
}

Eigen::Isometry3d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) e(r, c) = m[r][c];
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.matrix() = e;
  return out;
}

Mesh fromAssimp(const aiMesh& m) {
  Mesh out;
  out.vertices.reserve(m.mNumVertices);
  out.normals.reserve(m.mNumVertices);
  for (unsigned i = 0; i < m.mNumVertices; ++i) {
    out.vertices.emplace_back(m.mVertices[i].x, m.mVertices[i].y, m.mVertices[i].z);
    if (m.HasNormals()) {
      out.normals.emplace_back(m.mNormals[i].x, m.mNormals[i].y, m.mNormals[i].z);
    } else {
      out.normals.emplace_back(0.0f, 0.0f, 1.0f);
    }
  }
  out.triangles.reserve(m.mNumFaces);
  for (unsigned f = 0; f < m.mNumFaces; ++f) {
    const aiFace& face = m.mFaces[f];
    if (face.mNumIndices == 3)
      out.triangles.push_back({face.mIndices[0], face.mIndices[1], face.mIndices[2]});
  }
  return out;
}

}  // namespace

std::shared_ptr<const MeshFile> MeshFile::load(const std::string& path, formats::Diagnostics& out,
                                               const ImportOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    out.add(fileError(path, "mesh file does not exist"));
    return nullptr;
  }
  Assimp::Importer importer;
  unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType;
  if (options.joinVertices) flags |= aiProcess_JoinIdenticalVertices;
  if (options.generateNormals) flags |= aiProcess_GenSmoothNormals;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr || scene->mRootNode == nullptr ||
      (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    out.add(fileError(path, std::string("cannot import: ") + importer.GetErrorString()));
    return nullptr;
  }
  auto file = std::make_shared<MeshFile>();
  file->path_ = path;
  std::vector<Mesh> meshes;
  meshes.reserve(scene->mNumMeshes);
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) meshes.push_back(fromAssimp(*scene->mMeshes[i]));

  // Depth-first: each node's geometry in file coordinates, then added to all its ancestors.
  std::function<Mesh(const aiNode&, const Eigen::Isometry3d&, const std::string&)> visit =
      [&](const aiNode& node, const Eigen::Isometry3d& parent, const std::string& parentName) {
        const Eigen::Isometry3d world = parent * toEigen(node.mTransformation);
        Mesh own;
        for (unsigned i = 0; i < node.mNumMeshes; ++i) own.append(meshes[node.mMeshes[i]], world);
        const std::size_t slot = file->nodes_.size();
        const std::string name = node.mName.C_Str();
        const bool named = &node != scene->mRootNode && !name.empty();
        if (named) file->nodes_.push_back({name, parentName, own.triangleCount(), {}});
        Mesh all = own;
        for (unsigned c = 0; c < node.mNumChildren; ++c)
          all.append(visit(*node.mChildren[c], world, named ? name : parentName));
        if (named) {
          if (all.triangles.empty()) {
            file->nodes_.erase(file->nodes_.begin() + static_cast<std::ptrdiff_t>(slot));
          } else {
            file->nodes_[slot].mesh = all;
          }
        }
        return all;
      };
  file->whole_ = visit(*scene->mRootNode, Eigen::Isometry3d::Identity(), "");
  if (file->whole_.triangles.empty()) {
    out.add(fileError(path, "the file holds no triangles"));
    return nullptr;
  }
  return file;
}

const MeshNode* MeshFile::node(const std::string& name) const {
  for (const MeshNode& n : nodes_)
    if (n.name == name) return &n;
  return nullptr;
}

std::shared_ptr<const MeshFile> MeshCache::get(const std::string& path, formats::Diagnostics& out) {
  const std::string key = std::filesystem::weakly_canonical(path).string();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = files_.find(key);
    if (it != files_.end()) return it->second;
  }
  std::shared_ptr<const MeshFile> file = MeshFile::load(path, out);
  std::lock_guard<std::mutex> lock(mutex_);
  if (file) files_.emplace(key, file);
  return file;
}

std::shared_ptr<const Mesh> partMesh(const formats::SmartObject& object, std::size_t partIndex,
                                     MeshCache& cache, formats::Diagnostics& out) {
  const formats::Part& part = object.parts.at(partIndex);
  const formats::Geometry& g = part.geometry;
  if (g.kind == formats::Geometry::Kind::Primitive) return std::make_shared<Mesh>(tessellate(g));
  const std::filesystem::path base = std::filesystem::path(object.source.path).parent_path();
  const std::string path = (base / g.mesh).lexically_normal().string();
  formats::Diagnostics local;
  std::shared_ptr<const MeshFile> file = cache.get(path, local);
  auto report = [&](std::string message, std::string suggestion = "") {
    formats::Diagnostic d;
    d.code = "mesh-import";
    d.file = object.source.path;
    d.pointer = "/parts/" + std::to_string(partIndex) + "/geometry";
    if (object.source.text) {
      const formats::TextPosition p = object.source.text->index().value(d.pointer);
      d.line = p.line;
      d.column = p.column;
    }
    d.message = std::move(message);
    d.suggestion = std::move(suggestion);
    out.add(std::move(d));
  };
  if (!file) {
    for (const formats::Diagnostic& d : local.items())
      report("part '" + part.name + "': " + d.file + ": " + d.message);
    return nullptr;
  }
  if (g.node.empty()) return std::shared_ptr<const Mesh>(file, &file->whole());
  const MeshNode* node = file->node(g.node);
  if (node == nullptr) {
    std::vector<std::string> names;
    for (const MeshNode& n : file->nodes()) names.push_back(n.name);
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    report("part '" + part.name + "': no node '" + g.node + "' with geometry in " + g.mesh +
               " (it has: " + list + ")",
           formats::didYouMean(g.node, names));
    return nullptr;
  }
  return std::shared_ptr<const Mesh>(file, &node->mesh);
}

}  // namespace somod::runtime
