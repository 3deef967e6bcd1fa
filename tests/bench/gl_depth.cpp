// EGL context, scene upload, Z-buffer render and read-back (gl_depth.h).
#define GL_GLEXT_PROTOTYPES 1
#include "gl_depth.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace somod::bench {

namespace {

constexpr double kNear = 0.05;  // metres: the near clipping plane

std::string eglFailure(const std::string& call) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
  return call + " failed (EGL error " + code + ")";
}

// Surfaceless Mesa first (no GPU, no X needed); else the first EGL device.
EGLDisplay openDisplay(std::string& platform) {
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay) throw std::runtime_error("no eglGetPlatformDisplayEXT");
  EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  platform = "surfaceless";
  EGLint major = 0, minor = 0;
  if (d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor)) return d;
  auto queryDevices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  EGLDeviceEXT device = nullptr;
  EGLint devices = 0;
  if (!queryDevices || !queryDevices(1, &device, &devices) || devices < 1)
    throw std::runtime_error(eglFailure("surfaceless display, then eglQueryDevicesEXT"));
  d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
  platform = "device";
  if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor))
    throw std::runtime_error(eglFailure("eglInitialize on the first EGL device"));
  return d;
}

GLuint compile(GLenum kind, const char* source) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[512] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader: ") + log);
  }
  return s;
}

const char* const kVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec3 position;\n"
    "uniform mat4 projectionView;\n"
    "void main() { gl_Position = projectionView * vec4(position, 1.0); }\n";
const char* const kFragment = "#version 330 core\nvoid main() {}\n";

}  // namespace

struct GlDepthRenderer::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  GLuint program = 0, vao = 0, vbo = 0, fbo = 0, depth = 0;
  GLint projectionView = -1;
  GLsizei vertices = 0;
  int width = 0, height = 0;
  std::vector<float> readBack;
};

GlDepthRenderer::GlDepthRenderer(const runtime::Model& model, const runtime::State& state)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  std::string platform;
  m.display = openDisplay(platform);
  if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error(eglFailure("eglBindAPI(OpenGL)"));
  const EGLint config[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig chosen = nullptr;
  EGLint configs = 0;
  eglChooseConfig(m.display, config, &chosen, 1, &configs);
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                               3,
                               EGL_CONTEXT_MINOR_VERSION,
                               3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  m.context = eglCreateContext(m.display, configs > 0 ? chosen : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT,
                               attributes);
  if (m.context == EGL_NO_CONTEXT)
    throw std::runtime_error(eglFailure("eglCreateContext (OpenGL 3.3 core)"));
  if (!eglMakeCurrent(m.display, EGL_NO_SURFACE, EGL_NO_SURFACE, m.context))
    throw std::runtime_error(eglFailure("eglMakeCurrent without a surface"));
  description_ = std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) +
                 ", OpenGL " + reinterpret_cast<const char*>(glGetString(GL_VERSION)) + ", " +
                 platform;

  // One triangle soup of every part, in world coordinates (the scene does not move).
  std::vector<float> soup;
  for (std::size_t i = 0; i < model.instances.size(); ++i) {
    const runtime::ObjectModel& om =
        model.objects[static_cast<std::size_t>(model.instances[i].object)];
    for (std::size_t p = 0; p < om.parts.size(); ++p) {
      if (!om.parts[p].mesh) continue;
      const Eigen::Isometry3f pose = state.instances[i].partWorld[p].cast<float>();
      for (const auto& t : om.parts[p].mesh->triangles)
        for (std::uint32_t v : t) {
          const Eigen::Vector3f w = pose * om.parts[p].mesh->vertices[v];
          soup.insert(soup.end(), {w.x(), w.y(), w.z()});
        }
      triangles_ += om.parts[p].mesh->triangles.size();
    }
  }
  m.vertices = static_cast<GLsizei>(soup.size() / 3);
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertex), fs = compile(GL_FRAGMENT_SHADER, kFragment);
  m.program = glCreateProgram();
  glAttachShader(m.program, vs);
  glAttachShader(m.program, fs);
  glLinkProgram(m.program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  m.projectionView = glGetUniformLocation(m.program, "projectionView");
  glGenVertexArrays(1, &m.vao);
  glBindVertexArray(m.vao);
  glGenBuffers(1, &m.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(soup.size() * sizeof(float)), soup.data(),
               GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  glGenFramebuffers(1, &m.fbo);
  glGenRenderbuffers(1, &m.depth);
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("OpenGL scene upload failed");
}

GlDepthRenderer::~GlDepthRenderer() {
  Impl& m = *impl_;
  glDeleteRenderbuffers(1, &m.depth);
  glDeleteFramebuffers(1, &m.fbo);
  glDeleteBuffers(1, &m.vbo);
  glDeleteVertexArrays(1, &m.vao);
  glDeleteProgram(m.program);
  eglMakeCurrent(m.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(m.display, m.context);
  // No eglTerminate: the display is shared by every renderer of the process.
}

void GlDepthRenderer::render(const Eigen::Isometry3d& eye, const runtime::RetinaSpec& spec,
                             double range, std::vector<float>& out) {
  Impl& m = *impl_;
  const int w = spec.width, h = spec.height;
  if (w != m.width || h != m.height) {
    glBindFramebuffer(GL_FRAMEBUFFER, m.fbo);
    glBindRenderbuffer(GL_RENDERBUFFER, m.depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m.depth);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("the depth framebuffer is incomplete");
    m.width = w;
    m.height = h;
    m.readBack.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  }
  // World to the eye frame, then to OpenGL's camera (x right = -y, y up = z, looking down -z),
  // then the retina's pinhole projection (focal lengths in pixels).
  Eigen::Matrix4d toGl;
  toGl << 0, -1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 0, 0, 0, 0, 1;
  const double f = spec.focal(), fv = spec.verticalFocal(), n = kNear, far = range;
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = 2.0 * f / w;
  projection(1, 1) = 2.0 * fv / h;
  projection(2, 2) = -(far + n) / (far - n);
  projection(2, 3) = -2.0 * far * n / (far - n);
  projection(3, 2) = -1.0;
  const Eigen::Matrix4f pv = (projection * toGl * eye.inverse().matrix()).cast<float>();
  glViewport(0, 0, w, h);
  glEnable(GL_DEPTH_TEST);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glUseProgram(m.program);
  glUniformMatrix4fv(m.projectionView, 1, GL_FALSE, pv.data());  // column-major, as Eigen
  glBindVertexArray(m.vao);
  glDrawArrays(GL_TRIANGLES, 0, m.vertices);
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, m.readBack.data());
  // Window depth to distance along the forward axis, then along each pixel's ray; GL rows
  // count from the bottom, the retina's from the top.
  out.resize(m.readBack.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float d = m.readBack[static_cast<std::size_t>((h - 1 - y) * w + x)];
      float& o = out[static_cast<std::size_t>(y * w + x)];
      if (d >= 1.0f) {
        o = std::numeric_limits<float>::infinity();
        continue;
      }
      const double ndc = 2.0 * d - 1.0;
      const double forward = 2.0 * far * n / ((far + n) - ndc * (far - n));
      const double u = (0.5 * w - (x + 0.5)) / f, v = (0.5 * h - (y + 0.5)) / fv;
      o = static_cast<float>(forward * std::sqrt(1.0 + u * u + v * v));
    }
}

DepthAgreement compareDepth(const std::vector<float>& a, const std::vector<float>& b) {
  DepthAgreement out;
  std::vector<double> differences;
  std::size_t mismatch = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    const bool ha = std::isfinite(a[i]), hb = std::isfinite(b[i]);
    if (ha != hb) ++mismatch;
    if (!ha || !hb) continue;
    differences.push_back(std::abs(static_cast<double>(a[i]) - b[i]));
  }
  out.bothHit = differences.size();
  out.coverageMismatch = a.empty() ? 0.0 : static_cast<double>(mismatch) / a.size();
  if (differences.empty()) return out;
  std::sort(differences.begin(), differences.end());
  out.maxDifference = differences.back();
  double sum = 0.0;
  for (double d : differences) sum += d;
  out.meanDifference = sum / differences.size();
  out.p99Difference = differences[static_cast<std::size_t>(0.99 * (differences.size() - 1))];
  return out;
}

}  // namespace somod::bench
