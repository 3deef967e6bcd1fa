#include "writer_common.h"

namespace somod::formats::detail {

OJson toJson(const Vec3& v) { return OJson::array({v.x(), v.y(), v.z()}); }

OJson toJson(const Transform& t) {
  OJson out = OJson::object();
  out["translation"] = toJson(t.translation);
  out["rpy"] = toJson(t.rpy);
  appendExtra(out, t.extra);
  return out;
}

OJson toJson(const Material& m) {
  OJson out = OJson::object();
  out["color"] = toJson(m.color);
  out["ambient"] = m.ambient;
  out["diffuse"] = m.diffuse;
  out["specular"] = m.specular;
  out["shininess"] = m.shininess;
  appendExtra(out, m.extra);
  return out;
}

}  // namespace somod::formats::detail
