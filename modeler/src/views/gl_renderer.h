// OpenGL 3.3 core drawing for the viewport: Phong-shaded meshes and coloured lines. Owns
// the GPU buffers of uploaded meshes; must be used with the viewport's context current.
// Uploaded meshes are drawn instanced: drawMesh() queues a copy, and flush() (or the next
// drawLines()) draws every queued copy of a mesh in one call, so a hundred agents built of
// the same few shapes cost a few draw calls, not thousands.
#pragma once

#include <QMatrix4x4>
#include <QOpenGLBuffer>
#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QOpenGLWidget>
#include <QSurfaceFormat>

#include <map>
#include <memory>
#include <unordered_map>
#include <unordered_set>
#include <vector>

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

  /// Uploads a mesh; the id stays valid until forget(id). A closed mesh (counter-clockwise
  /// seen from outside, as runtime::tessellate makes them) is drawn with its back faces
  /// culled: half the triangles for a software rasteriser to set up.
  int upload(const runtime::Mesh& mesh, bool closed = false);
  /// Frees an uploaded mesh.
  void forget(int id);

  /// Sets camera matrices and the eye (metres) for the frame; starts the draw-call count.
  void setCamera(const QMatrix4x4& view, const QMatrix4x4& projection, const QVector3D& eye);
  /// Queues a copy of an uploaded mesh with a Phong material; tint is added to the colour
  /// (selection). It is drawn by the next flush() or drawLines().
  void drawMesh(int id, const QMatrix4x4& model, const formats::Material& material,
                const QVector3D& tint = {});
  /// Uploads and draws a mesh that lives for this call only (small glyphs).
  void drawTransient(const runtime::Mesh& mesh, const QMatrix4x4& model,
                     const formats::Material& material, const QVector3D& tint = {});
  /// Draws the queued meshes, one instanced call per mesh.
  void flush();
  /// Flushes the meshes, then draws line segments; with onTop they ignore depth (gizmos).
  void drawLines(const Lines& lines, bool onTop = false);
  /// Draw calls made since setCamera() (the frame's cost on a software rasteriser).
  int drawCalls() const { return drawCalls_; }
  /// Triangles drawn since setCamera().
  long long triangles() const { return triangles_; }

 private:
  struct GpuMesh;
  static void appendInstance(std::vector<float>& out, const QMatrix4x4& model,
                             const formats::Material& material, const QVector3D& tint);
  void drawInstances(GpuMesh& mesh, const std::vector<float>& instances);
  std::unique_ptr<GpuMesh> create(const runtime::Mesh& mesh, bool closed);

  QOpenGLShaderProgram phong_;
  QOpenGLShaderProgram lines_;
  QOpenGLVertexArrayObject lineVao_;
  QOpenGLBuffer lineBuffer_{QOpenGLBuffer::VertexBuffer};
  QOpenGLBuffer instances_{QOpenGLBuffer::VertexBuffer};  ///< per-instance attributes
  std::unordered_map<int, std::unique_ptr<GpuMesh>> meshes_;
  std::map<int, std::vector<float>> pending_;  ///< queued instances by mesh id
  int meshViewProjection_ = -1, meshEye_ = -1, lineViewProjection_ = -1;
  int drawCalls_ = 0;
  long long triangles_ = 0;
  int nextId_ = 1;
  QMatrix4x4 view_, projection_;
  QVector3D eye_;
};

/// Meshes uploaded to a renderer, by the mesh they were made from; a sweep frees those a
/// frame did not ask for (parts that went away).
class GpuMeshes {
 public:
  /// The id of mesh on renderer, uploaded the first time (closed as for upload()); marks it
  /// used this frame.
  int idOf(GlRenderer& renderer, const std::shared_ptr<const runtime::Mesh>& mesh,
           bool closed = false);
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
