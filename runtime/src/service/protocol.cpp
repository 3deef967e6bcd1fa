// JSON encodings of the protocol's looks and answers (docs/protocol.md). Doubles are written
// with round-trip precision, so a remote answer is bit for bit the in-process one.
#include "somod/runtime/service/protocol.h"

#include <cmath>
#include <limits>

namespace somod::runtime::service {

namespace {

[[noreturn]] void bad(const std::string& field, const std::string& what) {
  throw ServiceError("bad-message", "'" + field + "' " + what);
}

const Json& member(const Json& j, const char* name, const std::string& where) {
  const auto it = j.find(name);
  if (it == j.end()) bad(where + name, "is missing");
  return *it;
}

Json vec3(const Vec3& v) {
  return Json::array({number(v.x()), number(v.y()), number(v.z())});
}

Vec3 vec3(const Json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 3) bad(field, "must be an array of 3 numbers");
  return Vec3(number(j[0], field), number(j[1], field), number(j[2], field));
}

std::int64_t integer(const Json& j, const std::string& field, std::int64_t lo, std::int64_t hi) {
  if (!j.is_number_integer()) bad(field, "must be an integer");
  if (j.is_number_unsigned() &&
      j.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    bad(field, "is out of range");
  const std::int64_t v = j.get<std::int64_t>();
  if (v < lo || v > hi) bad(field, "is out of range");
  return v;
}

constexpr std::int64_t kMaxId = 1 << 30;

Json poseMatrix(const Iso3& t) {
  Json m = Json::array();
  for (int k = 0; k < 16; ++k) m.push_back(number(t.matrix().data()[k]));
  return m;
}

Iso3 poseMatrix(const Json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 16) bad(field, "must be 16 numbers (4 x 4, column-major)");
  Iso3 t = Iso3::Identity();
  for (int k = 0; k < 16; ++k) t.matrix().data()[k] = number(j[static_cast<std::size_t>(k)], field);
  return t;
}

Json image(const RetinaImage& r) {
  Json intensity = Json::array(), depth = Json::array();
  for (float v : r.intensity) intensity.push_back(number(v));
  for (float v : r.depth) depth.push_back(number(v));
  return {{"width", r.width}, {"height", r.height}, {"intensity", intensity}, {"depth", depth}};
}

RetinaImage image(const Json& j, const std::string& field) {
  if (!j.is_object()) bad(field, "must be an object");
  RetinaImage r;
  const auto w = integer(member(j, "width", field + "/"), field + "/width", 0, 1 << 16);
  const auto h = integer(member(j, "height", field + "/"), field + "/height", 0, 1 << 16);
  r.resize(static_cast<int>(w), static_cast<int>(h));
  const Json& in = member(j, "intensity", field + "/");
  const Json& de = member(j, "depth", field + "/");
  if (!in.is_array() || in.size() != r.intensity.size() || !de.is_array() ||
      de.size() != r.depth.size())
    bad(field, "must hold width x height intensities and depths");
  for (std::size_t k = 0; k < r.intensity.size(); ++k) {
    r.intensity[k] = static_cast<float>(number(in[k], field + "/intensity"));
    r.depth[k] = static_cast<float>(number(de[k], field + "/depth"));
  }
  return r;
}

}  // namespace

Json number(double v) {
  if (std::isfinite(v)) return v;
  if (std::isnan(v)) return "nan";
  return v > 0 ? "inf" : "-inf";
}

double number(const Json& j, const std::string& field) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const std::string& s = j.get_ref<const std::string&>();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  }
  bad(field, "must be a number");
}

// A position's covariance as its six distinct entries: xx, xy, xz, yy, yz, zz (m²).
Json covarianceJson(const Eigen::Matrix3d& c) {
  return Json::array({number(c(0, 0)), number(c(0, 1)), number(c(0, 2)), number(c(1, 1)),
                      number(c(1, 2)), number(c(2, 2))});
}

// A percept's class evidence (natural logs relative to the best class, by class index):
// finite numbers, none above 0.
std::vector<double> evidence(const Json& j, const std::string& field) {
  const char* expected = "must be an array of finite numbers, none above 0, one per class index";
  if (!j.is_array() || j.size() > static_cast<std::size_t>(kMaxId)) bad(field, expected);
  std::vector<double> e;
  e.reserve(j.size());
  for (const Json& x : j) {
    if (!x.is_number()) bad(field, expected);  // "nan" and "inf" are not finite
    const double v = x.get<double>();
    if (!std::isfinite(v) || v > 0.0) bad(field, expected);
    e.push_back(v);
  }
  return e;
}

Eigen::Matrix3d covariance(const Json& j, const std::string& field) {
  const char* expected =
      "must be an array of 6 finite numbers, xx xy xz yy yz zz, with xx, yy "
      "and zz not negative";
  if (!j.is_array() || j.size() != 6) bad(field, expected);
  double v[6];
  for (std::size_t i = 0; i < 6; ++i) {
    v[i] = number(j[i], field);
    if (!std::isfinite(v[i])) bad(field, expected);
  }
  if (v[0] < 0.0 || v[3] < 0.0 || v[5] < 0.0) bad(field, expected);
  Eigen::Matrix3d c;
  c << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  return c;
}

Json perceptJson(const Percept& p, const std::vector<std::string>& classes) {
  const bool known = p.classIndex >= 0 && p.classIndex < static_cast<int>(classes.size());
  Json j = {
      {"object", p.instance},
      {"class", known ? Json(classes[static_cast<std::size_t>(p.classIndex)]) : Json(nullptr)},
      {"class_index", p.classIndex},
      {"part", p.part},
      {"whole", p.whole},
      {"position", vec3(p.position)},
      {"error", number(p.error)},
      {"covariance", covarianceJson(p.covariance)},
      {"distance", number(p.distance)},
      {"confidence", number(p.confidence)},
      {"seen_at", number(p.seenAt)},
      {"classified_at", number(p.classifiedAt)}};
  if (!p.evidence.empty()) {
    Json e = Json::array();
    for (double v : p.evidence) e.push_back(number(v));
    j["evidence"] = e;
  }
  return j;
}

Percept perceptFromJson(const Json& j) {
  const std::string w = "percept/";
  if (!j.is_object()) bad("percept", "must be an object");
  Percept p;
  p.instance = static_cast<int>(integer(member(j, "object", w), w + "object", -1, kMaxId));
  p.classIndex =
      static_cast<int>(integer(member(j, "class_index", w), w + "class_index", -1, kMaxId));
  p.part = static_cast<int>(integer(member(j, "part", w), w + "part", -1, kMaxId));
  const Json& whole = member(j, "whole", w);
  if (!whole.is_boolean()) bad(w + "whole", "must be true or false");
  p.whole = whole.get<bool>();
  p.position = vec3(member(j, "position", w), w + "position");
  p.error = number(member(j, "error", w), w + "error");
  // Optional (peers older than the fused memory send none): error² on the diagonal.
  p.covariance = j.contains("covariance")
                     ? covariance(j["covariance"], w + "covariance")
                     : Eigen::Matrix3d(Eigen::Matrix3d::Identity() * p.error * p.error);
  p.distance = number(member(j, "distance", w), w + "distance");
  p.confidence = number(member(j, "confidence", w), w + "confidence");
  p.seenAt = number(member(j, "seen_at", w), w + "seen_at");
  p.classifiedAt = number(member(j, "classified_at", w), w + "classified_at");
  if (j.contains("evidence")) p.evidence = evidence(j["evidence"], w + "evidence");  // optional
  return p;
}

Json queryJson(const Query& q) {
  Json j = {{"type", "query"}, {"agent", q.agent}, {"tick", q.tick}, {"time", number(q.time)}};
  if (q.seed) j["seed"] = *q.seed;
  j["pose"] = {{"x", number(q.pose.x)},
               {"y", number(q.pose.y)},
               {"z", number(q.pose.z)},
               {"yaw", number(q.pose.yaw)},
               {"pan", number(q.pose.pan)},
               {"tilt", number(q.pose.tilt)},
               {"vergence", number(q.pose.vergence)}};
  if (q.near) j["near"] = *q.near;
  if (!q.instances.empty()) {
    Json list = Json::array();
    for (const InstanceUpdate& u : q.instances) {
      Json actions = Json::array(), placed = Json::array();
      for (double v : u.actions) actions.push_back(number(v));
      for (const auto& p : u.placed) placed.push_back(p ? poseMatrix(*p) : Json(nullptr));
      list.push_back({{"id", u.id}, {"actions", actions}, {"placed", placed}});
    }
    j["instances"] = list;
  }
  if (q.memory) {
    Json memory = Json::array();
    for (const Percept& p : *q.memory) memory.push_back(perceptJson(p, {}));
    j["memory"] = memory;
  }
  if (q.fieldOfView) j["field_of_view"] = number(*q.fieldOfView);
  if (q.retina) j["retina"] = true;
  return j;
}

Query queryFromJson(const Json& j) {
  Query q;
  q.agent = static_cast<int>(integer(member(j, "agent", ""), "agent", 0, kMaxId));
  q.tick = integer(member(j, "tick", ""), "tick", 0, std::numeric_limits<std::int64_t>::max());
  q.time = number(member(j, "time", ""), "time");
  if (j.contains("seed")) {
    if (!j["seed"].is_number_unsigned()) bad("seed", "must be an unsigned integer");
    q.seed = j["seed"].get<std::uint64_t>();
  }
  // Pose fields left out are marked NaN here; the session keeps their last values.
  const double keep = std::numeric_limits<double>::quiet_NaN();
  q.pose = {keep, keep, keep, keep, keep, keep, keep};
  if (j.contains("pose")) {
    const Json& pose = j["pose"];
    if (!pose.is_object()) bad("pose", "must be an object");
    double* fields[] = {&q.pose.x,   &q.pose.y,    &q.pose.z,       &q.pose.yaw,
                        &q.pose.pan, &q.pose.tilt, &q.pose.vergence};
    const char* names[] = {"x", "y", "z", "yaw", "pan", "tilt", "vergence"};
    for (int k = 0; k < 7; ++k)
      if (pose.contains(names[k])) {
        *fields[k] = number(pose[names[k]], std::string("pose/") + names[k]);
        if (!std::isfinite(*fields[k])) bad(std::string("pose/") + names[k], "must be finite");
      }
  }
  if (j.contains("near")) {
    if (!j["near"].is_array()) bad("near", "must be an array of object ids");
    q.near.emplace();
    for (const Json& id : j["near"])
      q.near->push_back(static_cast<int>(integer(id, "near", 0, kMaxId)));
  }
  if (j.contains("instances")) {
    if (!j["instances"].is_array()) bad("instances", "must be an array");
    for (const Json& u : j["instances"]) {
      if (!u.is_object()) bad("instances", "must hold objects");
      InstanceUpdate x;
      x.id = static_cast<int>(integer(member(u, "id", "instances/"), "instances/id", 0, kMaxId));
      if (u.contains("actions")) {
        if (!u["actions"].is_array()) bad("instances/actions", "must be an array of numbers");
        for (const Json& v : u["actions"]) x.actions.push_back(number(v, "instances/actions"));
      }
      if (u.contains("placed")) {
        if (!u["placed"].is_array()) bad("instances/placed", "must be an array");
        for (const Json& p : u["placed"])
          x.placed.push_back(p.is_null() ? std::nullopt
                                         : std::optional<Iso3>(poseMatrix(p, "instances/placed")));
      }
      q.instances.push_back(std::move(x));
    }
  }
  if (j.contains("memory")) {
    if (!j["memory"].is_array()) bad("memory", "must be an array of percepts");
    q.memory.emplace();
    for (const Json& p : j["memory"]) q.memory->push_back(perceptFromJson(p));
  }
  if (j.contains("field_of_view")) q.fieldOfView = number(j["field_of_view"], "field_of_view");
  if (j.contains("retina")) {
    if (!j["retina"].is_boolean()) bad("retina", "must be true or false");
    q.retina = j["retina"].get<bool>();
  }
  return q;
}

Json answerJson(const Answer& a, const std::vector<std::string>& classes) {
  Json percepts = Json::array();
  for (const Percept& p : a.percepts) percepts.push_back(perceptJson(p, classes));
  Json j = {{"type", "perceived"},
            {"agent", a.agent},
            {"tick", a.tick},
            {"eyes", {{"position", vec3(a.eyePosition)}, {"direction", vec3(a.eyeDirection)}}},
            {"percepts", percepts}};
  if (a.left && a.right) j["retina"] = {{"left", image(*a.left)}, {"right", image(*a.right)}};
  return j;
}

Answer answerFromJson(const Json& j) {
  Answer a;
  a.agent = static_cast<int>(integer(member(j, "agent", ""), "agent", 0, kMaxId));
  a.tick = integer(member(j, "tick", ""), "tick", 0, std::numeric_limits<std::int64_t>::max());
  const Json& eyes = member(j, "eyes", "");
  a.eyePosition = vec3(member(eyes, "position", "eyes/"), "eyes/position");
  a.eyeDirection = vec3(member(eyes, "direction", "eyes/"), "eyes/direction");
  const Json& percepts = member(j, "percepts", "");
  if (!percepts.is_array()) bad("percepts", "must be an array");
  for (const Json& p : percepts) a.percepts.push_back(perceptFromJson(p));
  if (j.contains("retina")) {
    a.left = image(member(j["retina"], "left", "retina/"), "retina/left");
    a.right = image(member(j["retina"], "right", "retina/"), "retina/right");
  }
  return a;
}

Json errorJson(const std::string& code, const std::string& message, bool fatal, const Json& seq) {
  Json j = {{"type", "error"}, {"code", code}, {"message", message}, {"fatal", fatal}};
  if (!seq.is_null()) j["seq"] = seq;
  return j;
}

}  // namespace somod::runtime::service
