// Reads .smobj files into SmartObject definitions: header, migration, then each of the
// eight feature classes. Bad members are reported and skipped; the rest still loads.
#include <functional>

#include "behaviour_json.h"
#include "field_reader.h"
#include "json_text.h"
#include "somod/formats/io.h"
#include "somod/formats/migrate.h"
#include "somod/formats/suggest.h"

namespace somod::formats {

namespace {

using detail::Fields;
using detail::ReadContext;

template <typename T>
void readList(Fields& root, const char* key,
              const std::function<std::optional<T>(const Json&, const std::string&)>& readOne,
              std::vector<T>& out) {
  const Json* list = root.array(key);
  if (list == nullptr) return;
  for (std::size_t i = 0; i < list->size(); ++i) {
    std::optional<T> item = readOne((*list)[i], pointerJoin(root.pointerOf(key), i));
    if (item) out.push_back(std::move(*item));
  }
}

Description readDescription(const Json& json, const std::string& pointer, ReadContext& ctx) {
  Description d;
  Fields f(json, pointer, ctx,
           {"name", "class", "purpose", "design_intent", "text", "tags", "perceptible"});
  d.name = f.string("name", "", true);
  d.className = f.string("class", "", true);
  d.purpose = f.string("purpose");
  d.designIntent = f.string("design_intent");
  d.text = f.string("text");
  d.tags = f.strings("tags");
  d.perceptible = f.boolean("perceptible", true);
  d.extra = f.extra();
  return d;
}

// The members a geometry may have depend on its kind; anything else is unknown (kept).
std::vector<std::string> geometryKeys(const Json& json) {
  if (json.is_object() && json.contains("mesh")) return {"mesh", "node"};
  const auto kind = json.is_object() && json.contains("primitive") && json["primitive"].is_string()
                        ? parsePrimitive(json["primitive"].get<std::string>())
                        : std::nullopt;
  if (!kind) return {"primitive"};
  switch (*kind) {
    case PrimitiveKind::Box: return {"primitive", "size"};
    case PrimitiveKind::Sphere: return {"primitive", "radius"};
    case PrimitiveKind::Prism: return {"primitive", "sides", "radius", "height"};
    default: return {"primitive", "radius", "height"};
  }
}

Geometry readGeometry(const Json& json, const std::string& pointer, ReadContext& ctx) {
  Geometry g;
  Fields f(json, pointer, ctx, geometryKeys(json));
  if (f.has("mesh")) {
    g.kind = Geometry::Kind::Mesh;
    g.mesh = f.string("mesh", "", true);
    g.node = f.string("node");
    if (f.has("primitive"))
      ctx.error(f.pointerOf("primitive"), "conflict", "geometry has both 'mesh' and 'primitive'");
  } else {
    g.kind = Geometry::Kind::Primitive;
    const std::string name = f.string("primitive", "", true);
    const std::optional<PrimitiveKind> kind = parsePrimitive(name);
    if (!kind && !name.empty()) {
      ctx.error(f.pointerOf("primitive"), "bad-enum",
                "unknown primitive '" + name + "'; expected box, sphere, cylinder, cone or prism",
                didYouMean(name, {"box", "sphere", "cylinder", "cone", "prism"}));
    }
    if (kind) {
      g.primitive = *kind;
      switch (g.primitive) {
        case PrimitiveKind::Box: g.size = f.vec3("size", g.size, true); break;
        case PrimitiveKind::Sphere: g.radius = f.number("radius", g.radius, true); break;
        case PrimitiveKind::Prism: g.sides = f.integer("sides", 3); [[fallthrough]];
        case PrimitiveKind::Cylinder:
        case PrimitiveKind::Cone:
          g.radius = f.number("radius", g.radius, true);
          g.height = f.number("height", g.height, true);
          break;
      }
    }
  }
  g.extra = f.extra();
  return g;
}

std::optional<Part> readPart(const Json& json, const std::string& pointer, ReadContext& ctx) {
  Fields f(json, pointer, ctx,
           {"name", "geometry", "transform", "parent", "mass", "center_of_mass", "material"});
  if (!f.valid()) return std::nullopt;
  Part p;
  p.name = f.string("name", "", true);
  if (const Json* g = f.object("geometry")) {
    p.geometry = readGeometry(*g, f.pointerOf("geometry"), ctx);
  } else if (!f.has("geometry")) {
    ctx.error(pointer, "missing-field", "missing required field 'geometry'");
  }
  p.transform = f.transform("transform");
  p.parent = f.string("parent");
  p.mass = f.number("mass", 0.0);
  p.centerOfMass = f.optionalVec3("center_of_mass");
  if (const Json* m = f.object("material")) p.material = detail::readMaterial(*m, f.pointerOf("material"), ctx);
  p.extra = f.extra();
  return p;
}

std::optional<Action> readAction(const Json& json, const std::string& pointer, ReadContext& ctx) {
  Fields f(json, pointer, ctx,
           {"name", "part", "type", "axis", "pivot", "range", "initial", "speed"});
  if (!f.valid()) return std::nullopt;
  Action a;
  a.name = f.string("name", "", true);
  a.part = f.string("part", "", true);
  const std::string type = f.string("type", "rotation");
  if (type == "rotation") {
    a.type = ActionType::Rotation;
  } else if (type == "translation") {
    a.type = ActionType::Translation;
  } else {
    ctx.error(f.pointerOf("type"), "bad-enum",
              "'type' must be \"rotation\" or \"translation\", not \"" + type + "\"",
              didYouMean(type, {"rotation", "translation"}));
  }
  a.axis = f.vec3("axis", a.axis, true);
  a.pivot = f.vec3("pivot", Vec3::Zero());
  const std::vector<double> range = f.numbers("range");
  if (range.size() == 2) {
    a.min = range[0];
    a.max = range[1];
  } else {
    ctx.error(f.has("range") ? f.pointerOf("range") : pointer, "wrong-type",
              "'range' must be [min, max] (metres or radians)");
  }
  a.initial = f.number("initial", a.min);
  a.speed = f.number("speed", a.speed);
  a.extra = f.extra();
  return a;
}

std::optional<Command> readCommand(const Json& json, const std::string& pointer, ReadContext& ctx) {
  Fields f(json, pointer, ctx, {"name", "description", "parameters", "moves"});
  if (!f.valid()) return std::nullopt;
  Command c;
  c.name = f.string("name", "", true);
  c.description = f.string("description");
  if (const Json* params = f.array("parameters")) {
    for (std::size_t i = 0; i < params->size(); ++i) {
      Fields p((*params)[i], pointerJoin(f.pointerOf("parameters"), i), ctx,
               {"name", "range", "default"});
      CommandParameter cp;
      cp.name = p.string("name", "", true);
      const std::vector<double> range = p.numbers("range");
      if (range.size() == 2) {
        cp.min = range[0];
        cp.max = range[1];
      } else {
        ctx.error(p.pointer(), "wrong-type", "a parameter needs 'range': [min, max]");
      }
      cp.defaultValue = p.number("default", cp.min);
      cp.extra = p.extra();
      c.parameters.push_back(std::move(cp));
    }
  }
  if (const Json* moves = f.array("moves")) {
    for (std::size_t i = 0; i < moves->size(); ++i) {
      Fields m((*moves)[i], pointerJoin(f.pointerOf("moves"), i), ctx, {"action", "to", "speed"});
      CommandMove mv;
      mv.action = m.string("action", "", true);
      if (const Json* to = m.member("to"); to != nullptr && to->is_string()) {
        mv.toParameter = to->get<std::string>();
      } else if (m.has("to")) {
        mv.to = m.optionalNumber("to");
      } else {
        ctx.error(m.pointer(), "missing-field",
                  "a move needs 'to': a target value or the name of a parameter");
      }
      mv.speed = m.optionalNumber("speed");
      mv.extra = m.extra();
      c.moves.push_back(std::move(mv));
    }
  } else if (!f.has("moves")) {
    ctx.error(pointer, "missing-field", "missing required field 'moves'");
  }
  c.extra = f.extra();
  return c;
}

std::optional<Position> readPosition(const Json& json, const std::string& pointer,
                                     ReadContext& ctx) {
  Fields f(json, pointer, ctx, {"name", "transform", "approach", "capacity", "part"});
  if (!f.valid()) return std::nullopt;
  Position p;
  p.name = f.string("name", "", true);
  p.transform = f.transform("transform");
  p.approach = f.vec3("approach", p.approach);
  p.capacity = f.integer("capacity", 1);
  p.part = f.string("part");
  p.extra = f.extra();
  return p;
}

std::optional<Gesture> readGesture(const Json& json, const std::string& pointer, ReadContext& ctx) {
  Fields f(json, pointer, ctx, {"name", "hand", "posture", "part", "site", "approach"});
  if (!f.valid()) return std::nullopt;
  Gesture g;
  g.name = f.string("name", "", true);
  const std::string hand = f.string("hand", "any");
  if (const std::optional<Hand> h = parseHand(hand)) {
    g.hand = *h;
  } else {
    ctx.error(f.pointerOf("hand"), "bad-enum",
              "'hand' must be \"left\", \"right\" or \"any\", not \"" + hand + "\"",
              didYouMean(hand, {"left", "right", "any"}));
  }
  if (const Json* posture = f.member("posture"); posture != nullptr && posture->is_string()) {
    g.posture.name = posture->get<std::string>();
  } else if (posture != nullptr) {
    g.posture.joints = f.numbers("posture");
  } else {
    ctx.error(pointer, "missing-field",
              "missing required field 'posture' (a library posture name or joint angles)");
  }
  g.part = f.string("part", "", true);
  g.site = f.vec3("site", g.site);
  g.approach = f.vec3("approach", g.approach);
  g.extra = f.extra();
  return g;
}

std::optional<Variable> readVariable(const Json& json, const std::string& pointer,
                                     ReadContext& ctx) {
  Fields f(json, pointer, ctx, {"name", "type", "initial", "range", "values", "description"});
  if (!f.valid()) return std::nullopt;
  Variable v;
  v.name = f.string("name", "", true);
  const std::string type = f.string("type", "", true);
  if (const std::optional<VarType> t = parseVarType(type)) {
    v.type = *t;
  } else if (!type.empty()) {
    ctx.error(f.pointerOf("type"), "bad-enum",
              "unknown variable type '" + type + "'; expected bool, int, float, string or enum",
              didYouMean(type, {"bool", "int", "float", "string", "enum"}));
  }
  if (const Json* initial = f.member("initial")) {
    if (std::optional<Value> value = valueFromJson(*initial)) {
      v.initial = *value;
    } else {
      ctx.error(f.pointerOf("initial"), "wrong-type",
                "'initial' must be a boolean, number or string, not " + detail::jsonKindName(*initial));
    }
  } else {
    ctx.error(pointer, "missing-field", "missing required field 'initial'");
  }
  if (f.has("range")) {
    const std::vector<double> range = f.numbers("range");
    if (range.size() == 2) {
      v.min = range[0];
      v.max = range[1];
    } else {
      ctx.error(f.pointerOf("range"), "wrong-type", "'range' must be [min, max]");
    }
  }
  v.values = f.strings("values");
  v.description = f.string("description");
  v.extra = f.extra();
  return v;
}

}  // namespace

ObjectRead readObjectText(std::string_view text, const std::string& path,
                          const ReadOptions& options) {
  ObjectRead result;
  detail::ParsedJson parsed = detail::parseJsonText(text, path, options, result.diagnostics);
  if (!parsed.root) return result;
  ReadContext ctx(path, parsed.source.get(), result.diagnostics);
  Json& root = *parsed.root;
  result.fileVersion = detail::checkHeader(root, kObjectFormatName, kObjectFormatVersion, ctx);
  if (result.fileVersion == 0) return result;
  if (result.fileVersion < kObjectFormatVersion) {
    // Positions describe the old layout; migrated members report at their nearest ancestor.
    Diagnostics migration;
    const bool migrated = migrateObjectJson(root, result.fileVersion, migration);
    for (const Diagnostic& d : migration.items())
      ctx.report(d.severity, d.pointer, d.code, d.message, d.suggestion);
    if (!migrated) return result;
  }

  SmartObject object;
  object.source.path = path;
  object.source.text = parsed.source;
  Fields f(root, "", ctx,
           {"format", "version", "description", "parts", "actions", "commands", "positions",
            "gestures", "variables", "behaviours"});
  f.member("format");
  f.member("version");
  if (const Json* d = f.object("description")) {
    object.description = readDescription(*d, "/description", ctx);
  } else if (!f.has("description")) {
    ctx.error("", "missing-field", "missing required field 'description'");
  }
  auto bind = [&ctx](auto reader) {
    return [&ctx, reader](const Json& j, const std::string& p) { return reader(j, p, ctx); };
  };
  readList<Part>(f, "parts", bind(readPart), object.parts);
  readList<Action>(f, "actions", bind(readAction), object.actions);
  readList<Command>(f, "commands", bind(readCommand), object.commands);
  readList<Position>(f, "positions", bind(readPosition), object.positions);
  readList<Gesture>(f, "gestures", bind(readGesture), object.gestures);
  readList<Variable>(f, "variables", bind(readVariable), object.variables);
  readList<Behaviour>(f, "behaviours", bind(detail::readBehaviour), object.behaviours);
  object.extra = f.extra();
  result.object = std::move(object);
  return result;
}

ObjectRead readObjectFile(const std::string& path, const ReadOptions& options) {
  ObjectRead result;
  const std::optional<std::string> text = readTextFile(path, options.maxFileBytes, result.diagnostics);
  if (!text) return result;
  return readObjectText(*text, path, options);
}

}  // namespace somod::formats
