#include "views/gl_renderer.h"

#include <QOpenGLContext>
#include <QOpenGLFunctions>

#include <vector>

#include "views/gl_shaders.h"

namespace somod::modeler {

struct GlRenderer::GpuMesh {
  QOpenGLVertexArrayObject vao;
  QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
  QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
  int count = 0;
  bool closed = false;
};

GlRenderer::GlRenderer() = default;
GlRenderer::~GlRenderer() = default;

bool GlRenderer::initialize(QString* log) {
  initializeOpenGLFunctions();
  bool ok = phong_.addShaderFromSourceCode(QOpenGLShader::Vertex, kPhongVertex) &&
            phong_.addShaderFromSourceCode(QOpenGLShader::Fragment, kPhongFragment) &&
            phong_.link();
  ok = ok && lines_.addShaderFromSourceCode(QOpenGLShader::Vertex, kLineVertex) &&
       lines_.addShaderFromSourceCode(QOpenGLShader::Fragment, kLineFragment) && lines_.link();
  if (!ok && log != nullptr) *log = phong_.log() + lines_.log();
  meshViewProjection_ = phong_.uniformLocation("viewProjection");
  meshEye_ = phong_.uniformLocation("eye");
  lineViewProjection_ = lines_.uniformLocation("viewProjection");
  lineVao_.create();
  lineBuffer_.create();
  instances_.create();
  instances_.setUsagePattern(QOpenGLBuffer::StreamDraw);
  return ok;
}

void GlRenderer::release() {
  pending_.clear();
  meshes_.clear();
  instances_.destroy();
  lineBuffer_.destroy();
  lineVao_.destroy();
}

std::unique_ptr<GlRenderer::GpuMesh> GlRenderer::create(const runtime::Mesh& mesh, bool closed) {
  auto gpu = std::make_unique<GpuMesh>();
  gpu->closed = closed;
  std::vector<float> interleaved;
  interleaved.reserve(mesh.vertices.size() * 6);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3f& p = mesh.vertices[i];
    const Eigen::Vector3f n = i < mesh.normals.size() ? mesh.normals[i] : Eigen::Vector3f::UnitZ();
    interleaved.insert(interleaved.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  }
  gpu->vao.create();
  gpu->vao.bind();
  gpu->vertices.create();
  gpu->vertices.bind();
  gpu->vertices.allocate(interleaved.data(), int(interleaved.size() * sizeof(float)));
  gpu->indices.create();
  gpu->indices.bind();
  gpu->indices.allocate(mesh.triangles.data(),
                        int(mesh.triangles.size() * 3 * sizeof(std::uint32_t)));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  // The per-instance attributes come from the one instance buffer, refilled before each draw.
  instances_.bind();
  const GLsizei stride = kInstanceFloats * sizeof(float);
  auto perInstance = [&](GLuint location, int size, int offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(std::size_t(offset) * sizeof(float)));
    glVertexAttribDivisor(location, 1);
  };
  for (int c = 0; c < 4; ++c) perInstance(kModel + c, 4, 4 * c);
  for (int c = 0; c < 3; ++c) perInstance(kNormalMatrix + c, 3, 16 + 3 * c);
  perInstance(kColor, 3, 25);
  perInstance(kTint, 3, 28);
  perInstance(kCoefficients, 4, 31);
  gpu->vao.release();
  gpu->count = int(mesh.triangles.size() * 3);
  return gpu;
}

int GlRenderer::upload(const runtime::Mesh& mesh, bool closed) {
  const int id = nextId_++;
  meshes_[id] = create(mesh, closed);
  return id;
}

void GlRenderer::forget(int id) {
  pending_.erase(id);
  meshes_.erase(id);
}

void GlRenderer::setCamera(const QMatrix4x4& view, const QMatrix4x4& projection,
                           const QVector3D& eye) {
  view_ = view;
  projection_ = projection;
  eye_ = eye;
  drawCalls_ = 0;
  triangles_ = 0;
}

void GlRenderer::appendInstance(std::vector<float>& out, const QMatrix4x4& model,
                                const formats::Material& m, const QVector3D& tint) {
  const float* columns = model.constData();
  out.insert(out.end(), columns, columns + 16);
  const QMatrix3x3 normal = model.normalMatrix();
  out.insert(out.end(), normal.constData(), normal.constData() + 9);
  out.insert(out.end(), {float(m.color.x()), float(m.color.y()), float(m.color.z()), tint.x(),
                         tint.y(), tint.z(), float(m.ambient), float(m.diffuse), float(m.specular),
                         float(std::max(m.shininess, 1.0))});
}

void GlRenderer::drawInstances(GpuMesh& mesh, const std::vector<float>& instances) {
  const int count = int(instances.size()) / kInstanceFloats;
  if (count == 0) return;
  phong_.bind();
  phong_.setUniformValue(meshViewProjection_, projection_ * view_);
  phong_.setUniformValue(meshEye_, eye_);
  instances_.bind();
  instances_.allocate(instances.data(), int(instances.size() * sizeof(float)));
  mesh.vao.bind();
  if (mesh.closed) glEnable(GL_CULL_FACE);
  glDrawElementsInstanced(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr, count);
  if (mesh.closed) glDisable(GL_CULL_FACE);
  mesh.vao.release();
  ++drawCalls_;
  triangles_ += (long long)(mesh.count / 3) * count;
}

void GlRenderer::drawMesh(int id, const QMatrix4x4& model, const formats::Material& material,
                          const QVector3D& tint) {
  if (meshes_.count(id) == 0) return;
  appendInstance(pending_[id], model, material, tint);
}

void GlRenderer::flush() {
  for (auto& [id, instances] : pending_) {
    auto it = meshes_.find(id);
    if (it != meshes_.end()) drawInstances(*it->second, instances);
  }
  pending_.clear();
}

void GlRenderer::drawTransient(const runtime::Mesh& mesh, const QMatrix4x4& model,
                               const formats::Material& material, const QVector3D& tint) {
  if (mesh.triangles.empty()) return;
  std::unique_ptr<GpuMesh> gpu = create(mesh, false);
  std::vector<float> one;
  appendInstance(one, model, material, tint);
  drawInstances(*gpu, one);
}

void GlRenderer::drawLines(const Lines& lines, bool onTop) {
  flush();  // meshes first: lines drawn on top must come after them
  if (lines.points.empty()) return;
  std::vector<float> data;
  data.reserve(lines.points.size() * 6);
  for (std::size_t i = 0; i < lines.points.size(); ++i) {
    const Eigen::Vector3f& p = lines.points[i];
    const Eigen::Vector3f& c = lines.colors[i];
    data.insert(data.end(), {p.x(), p.y(), p.z(), c.x(), c.y(), c.z()});
  }
  if (onTop) glDisable(GL_DEPTH_TEST);
  lines_.bind();
  lines_.setUniformValue(lineViewProjection_, projection_ * view_);
  lineVao_.bind();
  lineBuffer_.bind();
  lineBuffer_.allocate(data.data(), int(data.size() * sizeof(float)));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glDrawArrays(GL_LINES, 0, GLsizei(lines.points.size()));
  lineVao_.release();
  ++drawCalls_;
  if (onTop) glEnable(GL_DEPTH_TEST);
}

int GpuMeshes::idOf(GlRenderer& renderer, const std::shared_ptr<const runtime::Mesh>& mesh,
                    bool closed) {
  auto it = meshes_.find(mesh.get());
  if (it == meshes_.end())
    it = meshes_.emplace(mesh.get(), std::make_pair(mesh, renderer.upload(*mesh, closed))).first;
  used_.insert(mesh.get());
  return it->second.second;
}

void GpuMeshes::sweep(GlRenderer& renderer) {
  for (auto it = meshes_.begin(); it != meshes_.end();) {
    if (used_.count(it->first) == 0) {
      renderer.forget(it->second.second);
      it = meshes_.erase(it);
    } else {
      ++it;
    }
  }
  used_.clear();
}

void GpuMeshes::clear() {
  meshes_.clear();
  used_.clear();
}

void releaseGl(QOpenGLWidget* widget, std::unique_ptr<GlRenderer>& renderer, GpuMeshes& meshes) {
  if (!renderer || widget->context() == nullptr) return;
  widget->makeCurrent();
  meshes.clear();
  renderer->release();
  renderer.reset();
  widget->doneCurrent();
}

bool beginFrame(QOpenGLContext* context, GlRenderer* renderer, const OrbitCamera& camera) {
  QOpenGLFunctions* gl = context->functions();
  gl->glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
  gl->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (renderer == nullptr) return false;
  gl->glEnable(GL_DEPTH_TEST);
  const Eigen::Vector3d eye = camera.eye();
  renderer->setCamera(camera.view(), camera.projection(),
                      QVector3D(float(eye.x()), float(eye.y()), float(eye.z())));
  return true;
}

QMatrix4x4 toQt(const Eigen::Isometry3d& t) {
  const Eigen::Matrix4d m = t.matrix();
  return QMatrix4x4(float(m(0, 0)), float(m(0, 1)), float(m(0, 2)), float(m(0, 3)), float(m(1, 0)),
                    float(m(1, 1)), float(m(1, 2)), float(m(1, 3)), float(m(2, 0)), float(m(2, 1)),
                    float(m(2, 2)), float(m(2, 3)), 0, 0, 0, 1);
}

formats::Material glyphMaterial(double r, double g, double b) {
  formats::Material m;
  m.color = Eigen::Vector3d(r, g, b);
  m.ambient = 0.35;
  m.diffuse = 0.6;
  m.specular = 0.1;
  return m;
}

QSurfaceFormat viewportFormat(int samples) {
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setSamples(samples);
  return format;
}

std::unique_ptr<GlRenderer> createRenderer(QOpenGLContext* context, QString* problem,
                                           QString* info) {
  const QSurfaceFormat f = context->format();
  if (f.majorVersion() * 10 + f.minorVersion() < 33) {
    *problem = QObject::tr("OpenGL 3.3 is needed; this display offers %1.%2")
                   .arg(f.majorVersion())
                   .arg(f.minorVersion());
    return nullptr;
  }
  auto renderer = std::make_unique<GlRenderer>();
  QString log;
  if (!renderer->initialize(&log)) {
    *problem = QObject::tr("the viewport shaders did not compile: %1").arg(log);
    return nullptr;
  }
  auto* gl = context->functions();
  if (info != nullptr)
    *info = QStringLiteral("%1, OpenGL %2")
                .arg(reinterpret_cast<const char*>(gl->glGetString(GL_RENDERER)),
                     reinterpret_cast<const char*>(gl->glGetString(GL_VERSION)));
  return renderer;
}

}  // namespace somod::modeler
