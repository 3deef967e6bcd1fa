// Agent bodies: presets from resources/bodies, overrides from the world (merge patch).
#include "somod/formats/body.h"

#include <algorithm>
#include <filesystem>

#include "field_reader.h"
#include "json_text.h"
#include "somod/formats/io.h"
#include "somod/formats/suggest.h"

namespace somod::formats {

namespace {

using detail::Fields;
using detail::ReadContext;

void range(Fields& f, const char* key, double& lo, double& hi) {
  if (!f.has(key)) return;
  const std::vector<double> r = f.numbers(key);
  if (r.size() == 2 && r[0] <= r[1]) {
    lo = r[0];
    hi = r[1];
  } else {
    f.context().error(f.pointerOf(key), "bad-range",
                      std::string("'") + key + "' must be [min, max] with min <= max");
  }
}

void positive(Fields& f, const char* key, double& value) {
  value = f.number(key, value);
  if (!(value > 0.0))
    f.context().error(f.pointerOf(key), "out-of-range", std::string("'") + key + "' must be > 0");
}

ArmSpec readArm(const Json& json, const std::string& pointer, ReadContext& ctx) {
  ArmSpec arm;
  Fields f(json, pointer, ctx,
           {"side", "shoulder", "joints", "tool", "rest", "hand_speed", "finger_speed"});
  const std::string side = f.string("side", "", true);
  if (side == "left") {
    arm.side = Hand::Left;
  } else if (side == "right") {
    arm.side = Hand::Right;
  } else if (!side.empty()) {
    ctx.error(f.pointerOf("side"), "bad-enum",
              "an arm's side is \"left\" or \"right\", not \"" + side + "\"");
  }
  arm.shoulder = f.vec3("shoulder", arm.shoulder, true);
  if (const Json* joints = f.array("joints")) {
    for (std::size_t i = 0; i < joints->size(); ++i) {
      Fields j((*joints)[i], pointerJoin(f.pointerOf("joints"), i), ctx,
               {"name", "axis", "offset", "range", "speed"});
      JointSpec joint;
      joint.name = j.string("name", "", true);
      joint.axis = j.vec3("axis", joint.axis, true);
      if (joint.axis.norm() < 1e-9)
        ctx.error(j.pointerOf("axis"), "zero-vector", "a joint axis must not be zero");
      joint.offset = j.vec3("offset", joint.offset);
      range(j, "range", joint.min, joint.max);
      positive(j, "speed", joint.speed);
      j.extra();
      arm.joints.push_back(std::move(joint));
    }
  }
  if (arm.joints.empty()) ctx.error(pointer, "empty", "an arm needs at least one joint");
  arm.tool = f.vec3("tool", arm.tool);
  arm.rest = f.numbers("rest");
  if (arm.rest.empty()) arm.rest.assign(arm.joints.size(), 0.0);
  if (arm.rest.size() != arm.joints.size()) {
    ctx.error(f.pointerOf("rest"), "wrong-size",
              "'rest' needs one angle per joint (" + std::to_string(arm.joints.size()) + ")");
    arm.rest.resize(arm.joints.size(), 0.0);
  }
  for (std::size_t i = 0; i < arm.joints.size(); ++i)
    if (arm.rest[i] < arm.joints[i].min || arm.rest[i] > arm.joints[i].max)
      ctx.error(pointerJoin(f.pointerOf("rest"), i), "out-of-range",
                "rest angle of joint '" + arm.joints[i].name + "' is outside its range");
  positive(f, "hand_speed", arm.handSpeed);
  positive(f, "finger_speed", arm.fingerSpeed);
  f.extra();
  return arm;
}

}  // namespace

BodySpec readBody(const Json& json, const std::string& file, const std::string& pointer,
                  Diagnostics& diagnostics) {
  ReadContext ctx(file, nullptr, diagnostics);
  BodySpec b;
  Fields f(json, pointer, ctx,
           {"format", "version", "preset", "description", "kind", "radius", "height", "speed",
            "turn_speed", "mass", "head", "arms"});
  b.preset = f.string("preset");
  b.kind = f.string("kind", b.kind);
  if (b.kind != "humanoid" && b.kind != "stereo_head_robot")
    ctx.error(f.pointerOf("kind"), "bad-enum",
              "'kind' is \"humanoid\" or \"stereo_head_robot\", not \"" + b.kind + "\"",
              didYouMean(b.kind, {"humanoid", "stereo_head_robot"}));
  positive(f, "radius", b.radius);
  positive(f, "height", b.height);
  positive(f, "speed", b.speed);
  positive(f, "turn_speed", b.turnSpeed);
  positive(f, "mass", b.mass);
  if (const Json* head = f.object("head")) {
    Fields h(
        *head, f.pointerOf("head"), ctx,
        {"height", "forward", "baseline", "pan", "tilt", "vergence", "speed", "vergence_speed"});
    HeadSpec& s = b.head;
    positive(h, "height", s.height);
    s.forward = h.number("forward", s.forward);
    positive(h, "baseline", s.baseline);
    range(h, "pan", s.panMin, s.panMax);
    range(h, "tilt", s.tiltMin, s.tiltMax);
    range(h, "vergence", s.vergenceMin, s.vergenceMax);
    positive(h, "speed", s.speed);
    positive(h, "vergence_speed", s.vergenceSpeed);
    h.extra();
  }
  if (const Json* arms = f.array("arms")) {
    for (std::size_t i = 0; i < arms->size(); ++i)
      b.arms.push_back(readArm((*arms)[i], pointerJoin(f.pointerOf("arms"), i), ctx));
  }
  if (b.arms.empty()) ctx.error(pointer, "empty", "a body needs at least one arm");
  for (std::size_t i = 1; i < b.arms.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (b.arms[i].side == b.arms[k].side)
        ctx.error(pointerJoin(f.pointerOf("arms"), i), "duplicate-name",
                  "two arms on the same side");
  f.extra();
  return b;
}

std::vector<std::string> bodyPresets(const std::string& presetDir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(presetDir, ec))
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

BodySpec resolveBody(const Json& body, const std::string& presetDir, const std::string& file,
                     const std::string& pointer, Diagnostics& diagnostics) {
  ReadContext ctx(file, nullptr, diagnostics);
  std::string preset = "humanoid";
  Json overrides = Json::object();
  if (body.is_string()) {
    preset = body.get<std::string>();
  } else if (body.is_object()) {
    overrides = body;
    if (const auto it = body.find("preset"); it != body.end()) {
      if (it->is_string()) {
        preset = it->get<std::string>();
      } else {
        ctx.error(pointer + "/preset", "wrong-type", "'preset' must be a string");
      }
      overrides.erase("preset");
    }
  }
  const std::string presetFile = (std::filesystem::path(presetDir) / (preset + ".json")).string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(presetFile, ec)) {
    ctx.error(body.is_string() ? pointer : pointer + "/preset", "unknown-reference",
              "unknown body preset '" + preset + "' (looked for " + presetFile + ")",
              didYouMean(preset, bodyPresets(presetDir)));
    return {};
  }
  const ReadOptions options;
  const std::optional<std::string> text =
      readTextFile(presetFile, options.maxFileBytes, diagnostics);
  if (!text) return {};
  detail::ParsedJson parsed = detail::parseJsonText(*text, presetFile, options, diagnostics);
  if (!parsed.root) return {};
  ReadContext presetCtx(presetFile, parsed.source.get(), diagnostics);
  if (detail::checkHeader(*parsed.root, "somod-body", 1, presetCtx) == 0) return {};
  Json merged = *parsed.root;
  merged.merge_patch(overrides);
  // Findings about members the world overrides point at the world; the rest at the preset.
  Diagnostics found;
  BodySpec spec = readBody(merged, file, pointer, found);
  spec.preset = preset;
  for (Diagnostic d : found.items()) {
    const std::string relative = d.pointer.substr(std::min(d.pointer.size(), pointer.size()));
    bool fromWorld = false;
    try {
      fromWorld = !relative.empty() && overrides.contains(Json::json_pointer(relative));
    } catch (const std::exception&) {
      fromWorld = false;
    }
    if (!fromWorld) {
      d.file = presetFile;
      d.pointer = relative;
      const TextPosition p = parsed.source->index().value(relative);
      d.line = p.line;
      d.column = p.column;
    }
    diagnostics.add(std::move(d));
  }
  return spec;
}

}  // namespace somod::formats
