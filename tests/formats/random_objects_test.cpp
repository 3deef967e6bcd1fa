// Property test of the object format: 10,000 random valid objects from a seeded generator
// (every feature class, parts in a hierarchy, behaviours written in the behaviour language)
// validate cleanly, round-trip through the writer and reader unchanged, and write the same
// bytes the second time.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>

#include "somod/formats/behaviour_text.h"
#include "somod/formats/io.h"
#include "somod/formats/validator.h"

namespace somod::formats {
namespace {

std::string lines(const Diagnostics& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics.items()) out += formatDiagnostic(d) + "\n";
  return out;
}

class Generator {
 public:
  explicit Generator(std::uint64_t seed) : rng_(seed) {}

  SmartObject object() {
    SmartObject o;
    o.description.name = text();
    o.description.className = "class_" + std::to_string(below(20));
    o.description.purpose = text();
    o.description.text = text();
    for (int i = below(3); i > 0; --i) o.description.tags.push_back(text());
    o.description.perceptible = coin();
    const int parts = 1 + below(6);
    for (int i = 0; i < parts; ++i) o.parts.push_back(part(i));
    for (int i = below(4); i > 0; --i)
      o.actions.push_back(action(o, static_cast<int>(o.actions.size())));
    for (int i = below(5); i > 0; --i)
      o.variables.push_back(variable(static_cast<int>(o.variables.size())));
    if (!o.actions.empty())
      for (int i = below(3); i > 0; --i)
        o.commands.push_back(command(o, static_cast<int>(o.commands.size())));
    for (int i = 1 + below(3); i > 0; --i)
      o.positions.push_back(position(o, static_cast<int>(o.positions.size())));
    for (int i = below(3); i > 0; --i)
      o.gestures.push_back(gesture(o, static_cast<int>(o.gestures.size())));
    const BehavioursParse b = parseBehaviours(behaviours(o));
    EXPECT_TRUE(b.ok()) << lines(b.diagnostics) << behaviours(o);
    o.behaviours = b.behaviours;
    return o;
  }

 private:
  int below(int n) { return static_cast<int>(rng_() % static_cast<std::uint64_t>(n)); }
  bool coin() { return (rng_() & 1) != 0; }
  double real(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  }
  /// Any double in range, or one a user would type (both must survive the writer).
  double value(double lo, double hi) {
    const double v = real(lo, hi);
    return coin() ? v : std::round(v * 1000.0) / 1000.0;
  }
  Vec3 vec(double lo, double hi) { return Vec3(value(lo, hi), value(lo, hi), value(lo, hi)); }
  Vec3 unit() {
    Vec3 v = Vec3(real(-1, 1), real(-1, 1), real(-1, 1));
    if (v.norm() < 0.1) v = Vec3::UnitZ();
    return v.normalized();
  }
  std::string text() {
    static const char* const pieces[] = {"door",       " ",           "handle", "ä",
                                         "\"quoted\"", "back\\slash", "tab\t",  "new\nline",
                                         "日本",       "😀",           "<&>",    "0.5"};
    std::string s;
    for (int i = below(4); i > 0; --i) s += pieces[below(12)];
    return s;
  }
  Transform transform(double reach) {
    Transform t;
    t.translation = vec(-reach, reach);
    if (coin()) t.rpy = vec(-3.0, 3.0);  // radians
    return t;
  }

  Part part(int i) {
    Part p;
    p.name = "part_" + std::to_string(i);
    if (i > 0) p.parent = "part_" + std::to_string(below(i));
    p.transform = transform(1.0);  // metres
    p.geometry.primitive = static_cast<PrimitiveKind>(below(5));
    p.geometry.size = vec(0.01, 1.0);
    p.geometry.radius = value(0.01, 0.5);
    p.geometry.height = value(0.01, 1.0);
    p.geometry.sides = 3 + below(6);
    p.mass = value(0.0, 50.0);  // kilograms
    if (coin()) p.centerOfMass = vec(-0.1, 0.1);
    p.material.color = vec(0.0, 1.0);
    p.material.shininess = value(1.0, 100.0);
    return p;
  }
  Action action(const SmartObject& o, int i) {
    Action a;
    a.name = "action_" + std::to_string(i);
    a.part = o.parts[static_cast<std::size_t>(below(static_cast<int>(o.parts.size())))].name;
    a.type = coin() ? ActionType::Rotation : ActionType::Translation;
    a.axis = unit();
    a.pivot = vec(-0.5, 0.5);
    a.min = value(-1.5, 0.0);
    a.max = value(0.0, 1.5) + 0.01;
    a.initial = std::max(a.min, std::min(a.max, value(a.min, a.max)));
    a.speed = value(0.05, 3.0);  // m/s or rad/s
    return a;
  }
  Variable variable(int i) {
    Variable v;
    v.name = "var_" + std::to_string(i);
    v.description = text();
    switch (below(5)) {
      case 0:
        v.type = VarType::Bool;
        v.initial = coin();
        break;
      case 1:
        v.type = VarType::Int;
        v.min = -10;
        v.max = 10;
        v.initial = static_cast<std::int64_t>(below(21) - 10);
        break;
      case 2:
        v.type = VarType::Float;
        v.initial = value(-5.0, 5.0);
        break;
      case 3:
        v.type = VarType::String;
        v.initial = text();
        break;
      default:
        v.type = VarType::Enum;
        v.values = {"closed", "ajar", "open"};
        v.initial = v.values[static_cast<std::size_t>(below(3))];
    }
    return v;
  }
  Command command(const SmartObject& o, int i) {
    Command c;
    c.name = "command_" + std::to_string(i);
    c.description = text();
    const Action& a =
        o.actions[static_cast<std::size_t>(below(static_cast<int>(o.actions.size())))];
    CommandMove m;
    m.action = a.name;
    if (coin()) {
      CommandParameter p;
      p.name = "to";
      p.min = a.min;
      p.max = a.max;
      p.defaultValue = a.initial;
      c.parameters.push_back(p);
      m.toParameter = "to";
    } else {
      m.to = std::max(a.min, std::min(a.max, value(a.min, a.max)));
    }
    if (coin()) m.speed = value(0.1, 2.0);
    c.moves.push_back(m);
    return c;
  }
  Position position(const SmartObject& o, int i) {
    Position p;
    p.name = "position_" + std::to_string(i);
    p.transform.translation = Vec3(value(-2, 2), value(-2, 2), 0.0);
    p.transform.rpy = Vec3(0.0, 0.0, value(-3.0, 3.0));
    p.approach = Vec3(real(0.2, 1.0), real(-1, 1), 0.0).normalized();
    p.capacity = 1 + below(3);
    if (coin()) p.part = o.parts.front().name;
    return p;
  }
  Gesture gesture(const SmartObject& o, int i) {
    static const char* const postures[] = {"power_sphere", "power_cylinder", "precision_pinch",
                                           "hook", "tripod"};
    Gesture g;
    g.name = "gesture_" + std::to_string(i);
    g.hand = static_cast<Hand>(below(3));
    g.posture.name = postures[below(5)];
    g.part = o.parts[static_cast<std::size_t>(below(static_cast<int>(o.parts.size())))].name;
    g.site = vec(-0.1, 0.1);
    g.approach = unit();
    return g;
  }
  std::string behaviours(const SmartObject& o) {
    std::string s;
    for (int b = below(3); b > 0; --b) {
      s += "behaviour behaviour_" + std::to_string(b);
      for (const Variable& v : o.variables)
        if (v.type == VarType::Bool && coin()) {
          s += " when " + v.name + " == " + (coin() ? "true" : "false");
          break;
        }
      s += "\n  goto " + o.positions.front().name + "\n  look " + o.parts.back().name + "\n";
      if (!o.gestures.empty()) s += "  gesture " + o.gestures.front().name + "\n";
      if (!o.commands.empty()) s += "  play " + o.commands.front().name + "\n";
      s += "  wait 0.5\n  rest\n";
      for (const Variable& v : o.variables)
        if (v.type == VarType::Int) s += "  set " + v.name + " += 1\n";
      s += "end\n";
    }
    return s;
  }

  std::mt19937_64 rng_;
};

TEST(RandomObjects, TenThousandValidObjectsRoundTripLosslessly) {
  Generator generate(20261212);
  ValidateOptions options;
  options.checkFiles = false;
  std::array<int, 7> having{};  // objects with actions, commands, ..., behaviours, hierarchy
  for (int n = 0; n < 10000; ++n) {
    const SmartObject object = generate.object();
    having[0] += !object.actions.empty();
    having[1] += !object.commands.empty();
    having[2] += !object.positions.empty();
    having[3] += !object.gestures.empty();
    having[4] += !object.variables.empty();
    having[5] += !object.behaviours.empty();
    having[6] += object.parts.size() > 2 && !object.parts.back().parent.empty();
    const Diagnostics problems = validateObject(object, options);
    ASSERT_FALSE(problems.hasErrors()) << "object " << n << ":\n"
                                       << lines(problems) << writeObject(object);
    const std::string text = writeObject(object);
    const ObjectRead read = readObjectText(text, "random.smobj");
    ASSERT_TRUE(read.ok()) << "object " << n << ":\n" << lines(read.diagnostics) << text;
    ASSERT_TRUE(*read.object == object) << "object " << n << " changed:\n"
                                        << text << "\nread back as\n"
                                        << writeObject(*read.object);
    ASSERT_EQ(writeObject(*read.object), text) << "object " << n;
  }
  // Every feature class is exercised by a good share of the objects.
  for (std::size_t k = 0; k < having.size(); ++k) EXPECT_GT(having[k], 2000) << "class " << k;
}

}  // namespace
}  // namespace somod::formats
