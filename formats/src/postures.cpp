#include "somod/formats/postures.h"

#include <algorithm>

#include "field_reader.h"
#include "json_text.h"
#include "somod/formats/io.h"

namespace somod::formats {

Diagnostics PostureLibrary::load(const std::string& path) {
  Diagnostics diagnostics;
  const ReadOptions options;
  const std::optional<std::string> text = readTextFile(path, options.maxFileBytes, diagnostics);
  if (!text) return diagnostics;
  detail::ParsedJson parsed = detail::parseJsonText(*text, path, options, diagnostics);
  if (!parsed.root) return diagnostics;
  detail::ReadContext ctx(path, parsed.source.get(), diagnostics);
  if (detail::checkHeader(*parsed.root, "somod-postures", 1, ctx) == 0) return diagnostics;
  detail::Fields root(*parsed.root, "", ctx, {"format", "version", "joint_order", "postures"});
  const Json* list = root.array("postures");
  if (list == nullptr) {
    ctx.error("", "missing-field", "missing required field 'postures'");
    return diagnostics;
  }
  for (std::size_t i = 0; i < list->size(); ++i) {
    detail::Fields f((*list)[i], pointerJoin("/postures", i), ctx,
                     {"name", "description", "joints"});
    NamedPosture p;
    p.name = f.string("name", "", true);
    p.description = f.string("description");
    p.joints = f.numbers("joints");
    f.extra();
    if (p.joints.size() != static_cast<std::size_t>(kPostureJoints)) {
      ctx.error(f.pointerOf("joints"), "wrong-size",
                "a posture has " + std::to_string(kPostureJoints) + " joint angles, not " +
                    std::to_string(p.joints.size()));
      continue;
    }
    if (!p.name.empty()) add(std::move(p));
  }
  root.extra();
  return diagnostics;
}

void PostureLibrary::add(NamedPosture posture) {
  const auto it = std::find_if(postures_.begin(), postures_.end(),
                               [&](const NamedPosture& p) { return p.name == posture.name; });
  if (it != postures_.end()) {
    *it = std::move(posture);
  } else {
    postures_.push_back(std::move(posture));
  }
}

const NamedPosture* PostureLibrary::find(std::string_view name) const {
  const auto it = std::find_if(postures_.begin(), postures_.end(),
                               [&](const NamedPosture& p) { return p.name == name; });
  return it == postures_.end() ? nullptr : &*it;
}

std::vector<std::string> PostureLibrary::names() const {
  std::vector<std::string> out;
  for (const NamedPosture& p : postures_) out.push_back(p.name);
  return out;
}

}  // namespace somod::formats
