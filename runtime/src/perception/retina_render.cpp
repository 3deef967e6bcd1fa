// Embree scenes and ray casting of retinas: one prototype scene per part mesh, instanced per
// part where the state puts it; rays one by one, in packets of eight, or as a stream.
#include <embree3/rtcore.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>

#include "shading.h"
#include "somod/runtime/retina.h"
#include "unit_directions.h"

namespace somod::runtime {

struct RetinaRenderer::Impl {
  RTCDevice device = nullptr;
  std::map<const Mesh*, RTCScene> prototypes;
  ~Impl() {
    for (auto& [mesh, scene] : prototypes) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }
};

class RetinaRenderer::Scene {
 public:
  RTCScene handle = nullptr;
  std::uint64_t id = 0;  // unique among the scenes of this process, from 1
  struct Entry {
    int instance;
    int part;
    const Mesh* mesh;
    Eigen::Matrix3d normalMatrix;
  };
  std::vector<Entry> entries;  // by instance geometry id
  std::vector<formats::Light> lights;
  double ambient = 0.0;
  ~Scene() {
    if (handle != nullptr) rtcReleaseScene(handle);
  }
};

void RetinaRenderer::SceneDeleter::operator()(Scene* scene) const {
  delete scene;
}

double RetinaSpec::focal() const {
  return 0.5 * width / std::tan(0.5 * fieldOfView);
}

double RetinaSpec::verticalFocal() const {
  return verticalFieldOfView > 0 ? 0.5 * height / std::tan(0.5 * verticalFieldOfView) : focal();
}

const char* rayModeName(RayMode mode) {
  switch (mode) {
    case RayMode::Single:
      return "single";
    case RayMode::Packet4:
      return "packet4";
    case RayMode::Packet8:
      return "packet8";
    case RayMode::Packet16:
      return "packet16";
    case RayMode::Stream:
      return "stream";
  }
  return "unknown";
}

void RetinaImage::resize(int w, int h) {
  width = w;
  height = h;
  const auto n = static_cast<std::size_t>(w * h);
  intensity.assign(n, 0.0f);
  depth.assign(n, std::numeric_limits<float>::infinity());
  instance.assign(n, -1);
  part.assign(n, -1);
  clean.scene = 0;
  clean.value.assign(n, 0.0);
}

Vec3 pixelDirection(const RetinaSpec& spec, double x, double y) {
  const double f = spec.focal(), fv = spec.verticalFocal();
  return Vec3(1.0, (0.5 * spec.width - x) / f, (0.5 * spec.height - y) / fv).normalized();
}

RetinaRenderer::RetinaRenderer(const Model& model)
    : model_(model), impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice("threads=1,set_affinity=0");
  if (impl_->device == nullptr) throw std::runtime_error("cannot create an Embree device");
  for (const ObjectModel& om : model.objects)
    for (const PartModel& part : om.parts) {
      if (!part.mesh || part.mesh->triangles.empty() || impl_->prototypes.count(part.mesh.get()))
        continue;
      const Mesh& m = *part.mesh;
      RTCGeometry g = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
          g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.vertices.size()));
      for (std::size_t i = 0; i < m.vertices.size(); ++i)
        for (int k = 0; k < 3; ++k) v[3 * i + static_cast<std::size_t>(k)] = m.vertices[i][k];
      auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
          g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.triangles.size()));
      for (std::size_t i = 0; i < m.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k)
          t[3 * i + static_cast<std::size_t>(k)] = m.triangles[i][static_cast<std::size_t>(k)];
      rtcCommitGeometry(g);
      RTCScene s = rtcNewScene(impl_->device);
      rtcAttachGeometry(s, g);
      rtcReleaseGeometry(g);
      rtcCommitScene(s);
      impl_->prototypes.emplace(part.mesh.get(), s);
    }
}

RetinaRenderer::~RetinaRenderer() = default;

RetinaRenderer::ScenePtr RetinaRenderer::scene(const State& state,
                                               const std::vector<int>& instances,
                                               const SceneOptions* options) const {
  static std::atomic<std::uint64_t> scenes{0};
  ScenePtr out(new Scene);
  out->id = ++scenes;
  out->handle = rtcNewScene(impl_->device);
  out->lights = options != nullptr && !options->lights.empty() ? options->lights : model_.lights;
  out->ambient = options != nullptr && options->ambient >= 0 ? options->ambient : model_.ambient;
  for (std::size_t k = 0; k < instances.size(); ++k) {
    const int i = instances[k];
    const Eigen::Affine3d stretch = options != nullptr && k < options->stretch.size()
                                        ? options->stretch[k]
                                        : Eigen::Affine3d::Identity();
    const ObjectModel& om = model_.objects[static_cast<std::size_t>(
        model_.instances[static_cast<std::size_t>(i)].object)];
    for (std::size_t p = 0; p < om.parts.size(); ++p) {
      const auto proto = impl_->prototypes.find(om.parts[p].mesh.get());
      if (proto == impl_->prototypes.end()) continue;
      const Eigen::Affine3d pose =
          stretch * state.instances[static_cast<std::size_t>(i)].partWorld[p];
      RTCGeometry g = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_INSTANCE);
      rtcSetGeometryInstancedScene(g, proto->second);
      const Eigen::Matrix4f m = pose.matrix().cast<float>();
      rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, m.data());
      rtcCommitGeometry(g);
      rtcAttachGeometryByID(out->handle, g, static_cast<unsigned>(out->entries.size()));
      rtcReleaseGeometry(g);
      out->entries.push_back(
          {i, static_cast<int>(p), om.parts[p].mesh.get(), pose.linear().inverse().transpose()});
    }
  }
  rtcCommitScene(out->handle);
  return out;
}

namespace {

struct Hit {
  bool hit = false;
  float t = 0;
  unsigned inst = 0, prim = 0;
  float u = 0, v = 0;
};

/// The unit directions, in the eye's frame, of the pixels of a window of a retina.
struct EyeRays {
  int width = 0, height = 0, x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  double fieldOfView = 0, verticalFieldOfView = 0;
  std::vector<Vec3> local;
  std::uint64_t used = 0;  // when last used, for evicting the oldest
};

/// The per-render buffers of one thread.
struct RenderScratch {
  std::vector<Vec3> dirs;
  std::vector<double> across;  // the tangent of each column's angle
  std::vector<double> norms;   // of one row's directions
  std::vector<std::size_t> index;
  std::vector<Hit> hits;
  std::vector<RTCRayHit> rays;
  // The eye-frame directions of the last few retinas rendered: an agent's overview retinas
  // are the same every tick (the foveal views change with what is in focus).
  std::array<EyeRays, 4> eyes;
  std::uint64_t renders = 0;
};

// This thread's buffers. Out of line on purpose: in a shared library every use of a
// thread_local costs a call to __tls_get_addr, and GCC repeated that call for each pixel's
// use of a buffer inside the render loops (4.5% of a crowd's tick); the reference this returns
// is looked up once a render.
[[gnu::noinline]] RenderScratch& threadScratch() {
  thread_local RenderScratch scratch;
  return scratch;
}

// pixelDirection() for every pixel of the window, with the focal lengths worked out once and
// each column's tangent once (the same arithmetic, so the same directions), kept for the
// next render of the same retina.
const std::vector<Vec3>& eyeDirections(RenderScratch& scratch, const RetinaSpec& spec, int x0,
                                       int x1, int y0, int y1) {
  ++scratch.renders;
  EyeRays* oldest = &scratch.eyes[0];
  for (EyeRays& e : scratch.eyes) {
    if (e.width == spec.width && e.height == spec.height && e.x0 == x0 && e.x1 == x1 &&
        e.y0 == y0 && e.y1 == y1 && e.fieldOfView == spec.fieldOfView &&
        e.verticalFieldOfView == spec.verticalFieldOfView && !e.local.empty()) {
      e.used = scratch.renders;
      return e.local;
    }
    if (e.used < oldest->used) oldest = &e;
  }
  EyeRays& e = *oldest;
  e.width = spec.width;
  e.height = spec.height;
  e.x0 = x0;
  e.x1 = x1;
  e.y0 = y0;
  e.y1 = y1;
  e.fieldOfView = spec.fieldOfView;
  e.verticalFieldOfView = spec.verticalFieldOfView;
  e.used = scratch.renders;
  const double f = spec.focal(), fv = spec.verticalFocal();
  std::vector<double>& across = scratch.across;
  across.resize(static_cast<std::size_t>(x1 - x0));
  for (int x = x0; x < x1; ++x)
    across[static_cast<std::size_t>(x - x0)] = (0.5 * spec.width - (x + 0.5)) / f;
  // A foveal view's directions change with every look, and one pixel at a time the square
  // roots and divisions were a third of a look with a small fovea; a row at a time they
  // vectorise (the same values bit for bit).
  const int n = x1 - x0;
  std::vector<double>& norms = scratch.norms;
  norms.resize(static_cast<std::size_t>(n));
  e.local.resize(static_cast<std::size_t>(n * (y1 - y0)));
  for (int y = y0; y < y1; ++y)
    detail::unitDirections(across.data(), n, (0.5 * spec.height - (y + 0.5)) / fv, norms.data(),
                           e.local.data() + static_cast<std::ptrdiff_t>(y - y0) * n);
  return e.local;
}

// The grey level of a pixel before noise; its depth, instance and part into out.
double shadePixel(const Model& model, const RetinaRenderer::Scene& scene, const Vec3& origin,
                  const Vec3& dir, const Hit& h, RetinaImage& out, std::size_t index) {
  double value = 0.0;
  if (h.hit && h.inst < scene.entries.size()) {
    const RetinaRenderer::Scene::Entry& e = scene.entries[h.inst];
    const auto& tri = e.mesh->triangles[h.prim];
    const Eigen::Vector3f nl = (1.0f - h.u - h.v) * e.mesh->normals[tri[0]] +
                               h.u * e.mesh->normals[tri[1]] + h.v * e.mesh->normals[tri[2]];
    const Vec3 normal = (e.normalMatrix * nl.cast<double>()).normalized();
    const Vec3 point = origin + static_cast<double>(h.t) * dir;
    const ObjectModel& om = model.objects[static_cast<std::size_t>(
        model.instances[static_cast<std::size_t>(e.instance)].object)];
    value = detail::phong(scene.lights, scene.ambient,
                          om.parts[static_cast<std::size_t>(e.part)].material, point, normal, -dir);
    out.depth[index] = h.t;
    out.instance[index] = e.instance;
    out.part[index] = e.part;
  }
  return value;
}

// A pixel's grey level with noise, as the retina keeps it.
float withNoise(double value, double noise, Rng* rng) {
  if (rng != nullptr && noise > 0) value += noise * rng->normal();
  return static_cast<float>(std::clamp(value, 0.0, 1.0));
}

bool sameView(const RetinaImage::Clean& c, const RetinaRenderer::Scene& scene, const Iso3& eye,
              const RetinaSpec& spec, double range) {
  return c.scene == scene.id && c.range == range && c.spec.width == spec.width &&
         c.spec.height == spec.height && c.spec.fieldOfView == spec.fieldOfView &&
         c.spec.verticalFieldOfView == spec.verticalFieldOfView && c.eye.matrix() == eye.matrix();
}

}  // namespace

void RetinaRenderer::render(const Scene& scene, const Iso3& eye, const RetinaSpec& spec,
                            double range, double noise, Rng* rng, RetinaImage& out,
                            RayMode mode) const {
  renderWindow(scene, eye, spec, 0, spec.width, 0, spec.height, range, noise, rng, out, mode);
}

namespace {

/// Traces dirs from origin in packets of N rays (rtcIntersect4, 8 or 16), the last one
/// padded with invalid lanes; one hit per direction.
template <int N, class RayHitN>
void tracePackets(void (*intersect)(const int*, RTCScene, RTCIntersectContext*, RayHitN*),
                  RTCScene handle, RTCIntersectContext& context, const Vec3& origin, double range,
                  const std::vector<Vec3>& dirs, std::vector<Hit>& hits) {
  const int count = static_cast<int>(dirs.size());
  for (int base = 0; base < count; base += N) {
    RayHitN packet;
    alignas(64) int valid[N];
    for (int l = 0; l < N; ++l) {
      const int k = base + l;
      valid[l] = k < count ? -1 : 0;
      const Vec3 d = k < count ? dirs[static_cast<std::size_t>(k)] : Vec3::UnitX();
      packet.ray.org_x[l] = static_cast<float>(origin.x());
      packet.ray.org_y[l] = static_cast<float>(origin.y());
      packet.ray.org_z[l] = static_cast<float>(origin.z());
      packet.ray.dir_x[l] = static_cast<float>(d.x());
      packet.ray.dir_y[l] = static_cast<float>(d.y());
      packet.ray.dir_z[l] = static_cast<float>(d.z());
      packet.ray.tnear[l] = 0.0f;
      packet.ray.tfar[l] = static_cast<float>(range);
      packet.ray.mask[l] = 0xFFFFFFFFu;
      packet.ray.flags[l] = 0;
      packet.ray.time[l] = 0.0f;
      packet.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID;
    }
    intersect(valid, handle, &context, &packet);
    for (int l = 0; l < N && base + l < count; ++l) {
      Hit& h = hits[static_cast<std::size_t>(base + l)];
      h.hit = packet.hit.geomID[l] != RTC_INVALID_GEOMETRY_ID;
      h.t = packet.ray.tfar[l];
      h.inst = packet.hit.instID[0][l];
      h.prim = packet.hit.primID[l];
      h.u = packet.hit.u[l];
      h.v = packet.hit.v[l];
    }
  }
}

}  // namespace

void RetinaRenderer::renderWindow(const Scene& scene, const Iso3& eye, const RetinaSpec& spec,
                                  int x0, int x1, int y0, int y1, double range, double noise,
                                  Rng* rng, RetinaImage& out, RayMode mode) const {
  const auto pixels = static_cast<std::size_t>(spec.width * spec.height);
  if (out.width != spec.width || out.height != spec.height || out.intensity.size() != pixels ||
      out.depth.size() != pixels || out.instance.size() != pixels || out.part.size() != pixels)
    out.resize(spec.width, spec.height);
  RetinaImage::Clean& clean = out.clean;
  const bool whole = x0 == 0 && x1 == spec.width && y0 == 0 && y1 == spec.height;
  if (whole && sameView(clean, scene, eye, spec, range) && clean.value.size() == pixels) {
    // The same view as last time: only the noise is new (the same draws, in the same order,
    // as a render from scratch).
    for (std::size_t k = 0; k < pixels; ++k)
      out.intensity[k] = withNoise(clean.value[k], noise, rng);
    return;
  }
  clean.scene = 0;  // what follows changes the image: until it is done, nothing is kept
  clean.value.resize(pixels);
  const Vec3 origin = eye.translation();
  const Eigen::Matrix3d R = eye.linear();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  // A retina's rays leave one point in neighbouring directions: coherent.
  if (mode != RayMode::Single) context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  const int count = (x1 - x0) * (y1 - y0);
  // Buffers of this thread, kept from one render to the next: a 64 x 64 image's rays are
  // about 330 KB, which malloc would map and unmap on every render (5x slower in all).
  RenderScratch& scratch = threadScratch();
  std::vector<Vec3>& dirs = scratch.dirs;
  std::vector<std::size_t>& index = scratch.index;
  dirs.resize(static_cast<std::size_t>(count));
  index.resize(static_cast<std::size_t>(count));
  const std::vector<Vec3>& local = eyeDirections(scratch, spec, x0, x1, y0, y1);
  for (int y = y0, k = 0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++k) {
      dirs[static_cast<std::size_t>(k)] = R * local[static_cast<std::size_t>(k)];
      index[static_cast<std::size_t>(k)] = static_cast<std::size_t>(y * spec.width + x);
    }
  std::vector<Hit>& hits = scratch.hits;
  hits.assign(static_cast<std::size_t>(count), Hit{});
  auto setRay = [&](RTCRay& ray, const Vec3& d) {
    ray.org_x = static_cast<float>(origin.x());
    ray.org_y = static_cast<float>(origin.y());
    ray.org_z = static_cast<float>(origin.z());
    ray.dir_x = static_cast<float>(d.x());
    ray.dir_y = static_cast<float>(d.y());
    ray.dir_z = static_cast<float>(d.z());
    ray.tnear = 0.0f;
    ray.tfar = static_cast<float>(range);
    ray.mask = 0xFFFFFFFFu;
    ray.flags = 0;
    ray.time = 0.0f;
  };
  if (mode == RayMode::Packet4) {
    tracePackets<4, RTCRayHit4>(rtcIntersect4, scene.handle, context, origin, range, dirs, hits);
  } else if (mode == RayMode::Packet8) {
    tracePackets<8, RTCRayHit8>(rtcIntersect8, scene.handle, context, origin, range, dirs, hits);
  } else if (mode == RayMode::Packet16) {
    tracePackets<16, RTCRayHit16>(rtcIntersect16, scene.handle, context, origin, range, dirs, hits);
  } else {
    std::vector<RTCRayHit>& rays = scratch.rays;
    rays.resize(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k) {
      RTCRayHit& rh = rays[static_cast<std::size_t>(k)];
      setRay(rh.ray, dirs[static_cast<std::size_t>(k)]);
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    }
    if (mode == RayMode::Stream) {
      rtcIntersect1M(scene.handle, &context, rays.data(), static_cast<unsigned>(count),
                     sizeof(RTCRayHit));
    } else {
      for (RTCRayHit& rh : rays) rtcIntersect1(scene.handle, &context, &rh);
    }
    for (int k = 0; k < count; ++k) {
      const RTCRayHit& rh = rays[static_cast<std::size_t>(k)];
      Hit& h = hits[static_cast<std::size_t>(k)];
      h.hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      h.t = rh.ray.tfar;
      h.inst = rh.hit.instID[0];
      h.prim = rh.hit.primID;
      h.u = rh.hit.u;
      h.v = rh.hit.v;
    }
  }
  for (int k = 0; k < count; ++k) {
    const std::size_t at = index[static_cast<std::size_t>(k)];
    out.depth[at] = std::numeric_limits<float>::infinity();
    out.instance[at] = -1;
    out.part[at] = -1;
    clean.value[at] = shadePixel(model_, scene, origin, dirs[static_cast<std::size_t>(k)],
                                 hits[static_cast<std::size_t>(k)], out, at);
    out.intensity[at] = withNoise(clean.value[at], noise, rng);
  }
  if (whole) {
    clean.scene = scene.id;
    clean.eye = eye;
    clean.spec = spec;
    clean.range = range;
  }
}

}  // namespace somod::runtime
