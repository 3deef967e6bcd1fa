// OpenGL 3.3 core drawing for the viewport: Phong-shaded meshes and coloured lines. Owns
// the GPU buffers of uploaded meshes; must be used with the viewport's context current.
#pragma once

#include <QMatrix4x4>
#include <QOpenGLBuffer>
#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QOpenGLWidget>
#include <QSurfaceFormat>

#include <memory>
#include <unordered_map>
#include <unordered_set>

#include "somod/formats/common.h"
#include "somod/runtime/geometry.h"
#include "views/glyphs.h"
#include "views/orbit_camera.h"

namespace somod::modeler {

/// Shaders and buffers of one GL context.
class GlRenderer : protected QOpenGLExtraFunctions {
 public:
  /// Nothing is allocated until initialize().
  GlRenderer();
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  /// Compiles the shaders; false (and log set) when the context cannot run them.
  bool initialize(QString* log);
  /// Frees every buffer (call with the context current).
  void release();

  /// Uploads a mesh; the id stays valid until forget(id).
  int upload(const runtime::Mesh& mesh);
  /// Frees an uploaded mesh.
  void forget(int id);

  /// Sets camera matrices and the eye (metres) for the frame.
  void setCamera(const QMatrix4x4& view, const QMatrix4x4& projection, const QVector3D& eye);
  /// Draws an uploaded mesh with a Phong material; tint is added to the colour (selection).
  void drawMesh(int id, const QMatrix4x4& model, const formats::Material& material,
                const QVector3D& tint = {});
  /// Uploads and draws a mesh that lives for this call only (small glyphs).
  void drawTransient(const runtime::Mesh& mesh, const QMatrix4x4& model,
                     const formats::Material& material, const QVector3D& tint = {});
  /// Draws line segments; with onTop they ignore depth (gizmos).
  void drawLines(const Lines& lines, bool onTop = false);

 private:
  struct GpuMesh;
  void bindMaterial(const QMatrix4x4& model, const formats::Material& material,
                    const QVector3D& tint);
  void drawGpu(GpuMesh& mesh);
  std::unique_ptr<GpuMesh> create(const runtime::Mesh& mesh);

  QOpenGLShaderProgram phong_;
  QOpenGLShaderProgram lines_;
  QOpenGLVertexArrayObject lineVao_;
  QOpenGLBuffer lineBuffer_{QOpenGLBuffer::VertexBuffer};
  std::unordered_map<int, std::unique_ptr<GpuMesh>> meshes_;
  int nextId_ = 1;
  QMatrix4x4 view_, projection_;
  QVector3D eye_;
};

/// Meshes uploaded to a renderer, by the mesh they were made from; a sweep frees those a
/// frame did not ask for (parts that went away).
class GpuMeshes {
 public:
  /// The id of mesh on renderer, uploaded the first time; marks it used this frame.
  int idOf(GlRenderer& renderer, const std::shared_ptr<const runtime::Mesh>& mesh);
  /// Frees the meshes not asked for since the last sweep.
  void sweep(GlRenderer& renderer);
  /// Forgets every mesh (the renderer is going away with its buffers).
  void clear();

 private:
  std::unordered_map<const runtime::Mesh*, std::pair<std::shared_ptr<const runtime::Mesh>, int>>
      meshes_;
  std::unordered_set<const runtime::Mesh*> used_;
};

/// Frees a widget's renderer and meshes with its context current (before the context goes).
void releaseGl(QOpenGLWidget* widget, std::unique_ptr<GlRenderer>& renderer, GpuMeshes& meshes);

/// Starts a viewport's frame: clears to the background and, when there is a renderer,
/// turns depth testing on and sets camera's matrices; false when nothing can be drawn.
bool beginFrame(QOpenGLContext* context, GlRenderer* renderer, const OrbitCamera& camera);

/// An isometry as a Qt matrix.
QMatrix4x4 toQt(const Eigen::Isometry3d& t);
/// A matt material of one colour (linear RGB) for glyphs and figures.
formats::Material glyphMaterial(double r, double g, double b);
/// The surface format the viewports ask for: OpenGL 3.3 core, depth, samples per pixel.
QSurfaceFormat viewportFormat(int samples);
/// A renderer for the current context; null with problem set when the context is older
/// than OpenGL 3.3 or the shaders do not compile. info gets GL_RENDERER and GL_VERSION.
std::unique_ptr<GlRenderer> createRenderer(QOpenGLContext* context, QString* problem,
                                           QString* info);

}  // namespace somod::modeler
