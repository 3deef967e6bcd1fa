#include "views/gl_renderer.h"

#include <QOpenGLContext>
#include <QOpenGLFunctions>

#include <vector>

namespace somod::modeler {

namespace {

const char* kPhongVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 model;
uniform mat4 viewProjection;
uniform mat3 normalMatrix;
out vec3 worldPosition;
out vec3 worldNormal;
void main() {
  vec4 p = model * vec4(position, 1.0);
  worldPosition = p.xyz;
  worldNormal = normalMatrix * normal;
  gl_Position = viewProjection * p;
}
)";

// Phong with the parts' own coefficients: a headlight plus a fixed key light from above.
const char* kPhongFragment = R"(#version 330 core
in vec3 worldPosition;
in vec3 worldNormal;
uniform vec3 color;
uniform vec3 tint;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
uniform vec3 eye;
out vec4 fragColor;
vec3 light(vec3 n, vec3 v, vec3 l, float strength) {
  float d = max(dot(n, l), 0.0);
  vec3 r = reflect(-l, n);
  float s = d > 0.0 ? pow(max(dot(r, v), 0.0), shininess) : 0.0;
  return strength * (kd * d * color + ks * s * vec3(1.0));
}
void main() {
  vec3 v = normalize(eye - worldPosition);
  vec3 n = normalize(worldNormal);
  if (dot(n, v) < 0.0) n = -n;
  vec3 c = ka * color + light(n, v, v, 0.65) + light(n, v, normalize(vec3(0.3, 0.5, 1.0)), 0.55);
  fragColor = vec4(c + tint, 1.0);
}
)";

const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 color;
uniform mat4 viewProjection;
out vec3 lineColor;
void main() {
  lineColor = color;
  gl_Position = viewProjection * vec4(position, 1.0);
}
)";

const char* kLineFragment = R"(#version 330 core
in vec3 lineColor;
out vec4 fragColor;
void main() { fragColor = vec4(lineColor, 1.0); }
)";

}  // namespace

struct GlRenderer::GpuMesh {
  QOpenGLVertexArrayObject vao;
  QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
  QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
  int count = 0;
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
  lineVao_.create();
  lineBuffer_.create();
  return ok;
}

void GlRenderer::release() {
  meshes_.clear();
  lineBuffer_.destroy();
  lineVao_.destroy();
}

std::unique_ptr<GlRenderer::GpuMesh> GlRenderer::create(const runtime::Mesh& mesh) {
  auto gpu = std::make_unique<GpuMesh>();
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
  gpu->vao.release();
  gpu->count = int(mesh.triangles.size() * 3);
  return gpu;
}

int GlRenderer::upload(const runtime::Mesh& mesh) {
  const int id = nextId_++;
  meshes_[id] = create(mesh);
  return id;
}

void GlRenderer::forget(int id) {
  meshes_.erase(id);
}

void GlRenderer::setCamera(const QMatrix4x4& view, const QMatrix4x4& projection,
                           const QVector3D& eye) {
  view_ = view;
  projection_ = projection;
  eye_ = eye;
}

void GlRenderer::bindMaterial(const QMatrix4x4& model, const formats::Material& m,
                              const QVector3D& tint) {
  phong_.bind();
  phong_.setUniformValue("model", model);
  phong_.setUniformValue("viewProjection", projection_ * view_);
  phong_.setUniformValue("normalMatrix", model.normalMatrix());
  phong_.setUniformValue("color",
                         QVector3D(float(m.color.x()), float(m.color.y()), float(m.color.z())));
  phong_.setUniformValue("tint", tint);
  phong_.setUniformValue("ka", float(m.ambient));
  phong_.setUniformValue("kd", float(m.diffuse));
  phong_.setUniformValue("ks", float(m.specular));
  phong_.setUniformValue("shininess", float(std::max(m.shininess, 1.0)));
  phong_.setUniformValue("eye", eye_);
}

void GlRenderer::drawGpu(GpuMesh& mesh) {
  mesh.vao.bind();
  glDrawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr);
  mesh.vao.release();
}

void GlRenderer::drawMesh(int id, const QMatrix4x4& model, const formats::Material& material,
                          const QVector3D& tint) {
  auto it = meshes_.find(id);
  if (it == meshes_.end()) return;
  bindMaterial(model, material, tint);
  drawGpu(*it->second);
}

void GlRenderer::drawTransient(const runtime::Mesh& mesh, const QMatrix4x4& model,
                               const formats::Material& material, const QVector3D& tint) {
  if (mesh.triangles.empty()) return;
  std::unique_ptr<GpuMesh> gpu = create(mesh);
  bindMaterial(model, material, tint);
  drawGpu(*gpu);
}

void GlRenderer::drawLines(const Lines& lines, bool onTop) {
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
  lines_.setUniformValue("viewProjection", projection_ * view_);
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
  if (onTop) glEnable(GL_DEPTH_TEST);
}

int GpuMeshes::idOf(GlRenderer& renderer, const std::shared_ptr<const runtime::Mesh>& mesh) {
  auto it = meshes_.find(mesh.get());
  if (it == meshes_.end())
    it = meshes_.emplace(mesh.get(), std::make_pair(mesh, renderer.upload(*mesh))).first;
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
