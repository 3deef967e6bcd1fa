#include "views/property_forms.h"

#include <QPlainTextEdit>

#include <cmath>

#include "commands/rename_item.h"
#include "views/property_forms_logic.h"

namespace somod::modeler {

namespace {

using formats::Vec3;
constexpr double kBig = 1e6;

void addTransform(PropertyForm& form) {
  using formats::Part;
  form.addVector<Part>(
      QObject::tr("Translation"), "translation", " m", 1.0,
      [](const Part& p) { return p.transform.translation; },
      [](Part& p, const Vec3& v) { p.transform.translation = v; });
  form.addVector<Part>(
      QObject::tr("Roll, pitch, yaw"), "rotation", "°", kDegrees,
      [](const Part& p) { return p.transform.rpy; },
      [](Part& p, const Vec3& v) { p.transform.rpy = v; });
}

void buildDescription(PropertyForm& form) {
  using formats::Description;
  form.addSection(QObject::tr("Description"));
  form.addText<Description>(
      QObject::tr("Name"), "name", [](const Description& d) { return d.name; },
      [](Description& d, const std::string& s) { d.name = s; });
  form.addText<Description>(
      QObject::tr("Class"), "class", [](const Description& d) { return d.className; },
      [](Description& d, const std::string& s) { d.className = s; });
  form.addText<Description>(
      QObject::tr("Purpose"), "purpose", [](const Description& d) { return d.purpose; },
      [](Description& d, const std::string& s) { d.purpose = s; });
  form.addText<Description>(
      QObject::tr("Design intent"), "design intent",
      [](const Description& d) { return d.designIntent; },
      [](Description& d, const std::string& s) { d.designIntent = s; });
  form.addText<Description>(
      QObject::tr("Text"), "text", [](const Description& d) { return d.text; },
      [](Description& d, const std::string& s) { d.text = s; });
  form.addText<Description>(
      QObject::tr("Tags"), "tags",
      [](const Description& d) { return joinList(d.tags).toStdString(); },
      [](Description& d, const std::string& s) { d.tags = splitList(s); });
  form.addFlag<Description>(
      QObject::tr("Perceptible"), "perceptible", [](const Description& d) { return d.perceptible; },
      [](Description& d, bool on) { d.perceptible = on; });
}

void buildPart(PropertyForm& form) {
  using formats::Part;
  using Kind = formats::Geometry::Kind;
  form.addSection(QObject::tr("Part"));
  form.addName<Part>();
  form.addChoice<Part>(
      QObject::tr("Parent"), "parent",
      [&form] {
        QStringList names = form.names(ItemKind::Part, true);
        names.removeAll(QString::fromStdString(form.current<Part>().name));
        return names;
      },
      [](const Part& p) { return p.parent; }, [](Part& p, const std::string& s) { p.parent = s; });
  form.addSection(QObject::tr("Geometry"));
  form.addChoice<Part>(
      QObject::tr("Kind"), "geometry kind",
      [] {
        return QStringList{"primitive", "mesh"};
      },
      [](const Part& p) {
        return std::string(p.geometry.kind == Kind::Mesh ? "mesh" : "primitive");
      },
      [](Part& p, const std::string& s) {
        p.geometry.kind = s == "mesh" ? Kind::Mesh : Kind::Primitive;
      });
  const formats::Geometry& g = form.current<Part>().geometry;
  if (g.kind == Kind::Mesh) {
    form.addText<Part>(
        QObject::tr("Mesh file"), "mesh", [](const Part& p) { return p.geometry.mesh; },
        [](Part& p, const std::string& s) { p.geometry.mesh = s; });
    form.addText<Part>(
        QObject::tr("Node"), "node", [](const Part& p) { return p.geometry.node; },
        [](Part& p, const std::string& s) { p.geometry.node = s; });
  } else {
    form.addChoice<Part>(
        QObject::tr("Primitive"), "primitive",
        [] {
          return QStringList{"box", "sphere", "cylinder", "cone", "prism"};
        },
        [](const Part& p) { return std::string(formats::primitiveName(p.geometry.primitive)); },
        [](Part& p, const std::string& s) {
          p.geometry.primitive = formats::parsePrimitive(s).value_or(p.geometry.primitive);
        });
    if (g.primitive == formats::PrimitiveKind::Box) {
      form.addVector<Part>(
          QObject::tr("Size"), "size", " m", 1.0, [](const Part& p) { return p.geometry.size; },
          [](Part& p, const Vec3& v) { p.geometry.size = v; });
    } else {
      form.addNumber<Part>(
          QObject::tr("Radius"), "radius", " m", 1.0, 0.0, kBig,
          [](const Part& p) { return p.geometry.radius; },
          [](Part& p, double v) { p.geometry.radius = v; });
    }
    if (g.primitive != formats::PrimitiveKind::Box && g.primitive != formats::PrimitiveKind::Sphere)
      form.addNumber<Part>(
          QObject::tr("Height"), "height", " m", 1.0, 0.0, kBig,
          [](const Part& p) { return p.geometry.height; },
          [](Part& p, double v) { p.geometry.height = v; });
    if (g.primitive == formats::PrimitiveKind::Prism)
      form.addInteger<Part>(
          QObject::tr("Sides"), "sides", 3, 64, [](const Part& p) { return p.geometry.sides; },
          [](Part& p, int v) { p.geometry.sides = v; });
  }
  form.addSection(QObject::tr("Placement in the parent"));
  addTransform(form);
  form.addSection(QObject::tr("Mass"));
  form.addNumber<Part>(
      QObject::tr("Mass"), "mass", " kg", 1.0, 0.0, kBig, [](const Part& p) { return p.mass; },
      [](Part& p, double v) { p.mass = v; });
  form.addFlag<Part>(
      QObject::tr("Own centre of mass"), "centre of mass",
      [](const Part& p) { return p.centerOfMass.has_value(); },
      [](Part& p, bool on) {
        p.centerOfMass = on ? std::optional<Vec3>(Vec3::Zero()) : std::nullopt;
      });
  if (form.current<Part>().centerOfMass)
    form.addVector<Part>(
        QObject::tr("Centre of mass"), "centre of mass", " m", 1.0,
        [](const Part& p) { return p.centerOfMass.value_or(Vec3::Zero()); },
        [](Part& p, const Vec3& v) { p.centerOfMass = v; });
  form.addSection(QObject::tr("Material (Phong)"));
  auto* color = new ColorButton(&form);
  QObject::connect(color, &ColorButton::edited, &form, [&form](const Vec3& c) {
    form.commit<Part>("colour", [&](Part& p) { p.material.color = c; });
  });
  form.addRow(QObject::tr("Colour"), color,
              [&form, color] { color->setColor(form.current<Part>().material.color); });
  form.addNumber<Part>(
      QObject::tr("Ambient ka"), "ambient", "", 1.0, 0.0, 1.0,
      [](const Part& p) { return p.material.ambient; },
      [](Part& p, double v) { p.material.ambient = v; });
  form.addNumber<Part>(
      QObject::tr("Diffuse kd"), "diffuse", "", 1.0, 0.0, 1.0,
      [](const Part& p) { return p.material.diffuse; },
      [](Part& p, double v) { p.material.diffuse = v; });
  form.addNumber<Part>(
      QObject::tr("Specular ks"), "specular", "", 1.0, 0.0, 1.0,
      [](const Part& p) { return p.material.specular; },
      [](Part& p, double v) { p.material.specular = v; });
  form.addNumber<Part>(
      QObject::tr("Shininess"), "shininess", "", 1.0, 1.0, 10000.0,
      [](const Part& p) { return p.material.shininess; },
      [](Part& p, double v) { p.material.shininess = v; });
}

void buildAction(PropertyForm& form) {
  using formats::Action;
  form.addSection(QObject::tr("Action"));
  form.addName<Action>();
  form.addChoice<Action>(
      QObject::tr("Part"), "part", [&form] { return form.names(ItemKind::Part, false); },
      [](const Action& a) { return a.part; }, [](Action& a, const std::string& s) { a.part = s; });
  form.addChoice<Action>(
      QObject::tr("Type"), "type",
      [] {
        return QStringList{"rotation", "translation"};
      },
      [](const Action& a) {
        return std::string(a.type == formats::ActionType::Rotation ? "rotation" : "translation");
      },
      [](Action& a, const std::string& s) {
        a.type = s == "rotation" ? formats::ActionType::Rotation : formats::ActionType::Translation;
      });
  const bool rotation = form.current<Action>().type == formats::ActionType::Rotation;
  form.addVector<Action>(
      QObject::tr("Axis (parent frame)"), "axis", "", 1.0, [](const Action& a) { return a.axis; },
      [](Action& a, const Vec3& v) { a.axis = v; });
  if (rotation)
    form.addVector<Action>(
        QObject::tr("Pivot (parent frame)"), "pivot", " m", 1.0,
        [](const Action& a) { return a.pivot; }, [](Action& a, const Vec3& v) { a.pivot = v; });
  const QString unit = rotation ? QStringLiteral("°") : QStringLiteral(" m");
  const double scale = rotation ? kDegrees : 1.0;
  form.addNumber<Action>(
      QObject::tr("Minimum"), "minimum", unit, scale, -kBig, kBig,
      [](const Action& a) { return a.min; }, [](Action& a, double v) { a.min = v; });
  form.addNumber<Action>(
      QObject::tr("Maximum"), "maximum", unit, scale, -kBig, kBig,
      [](const Action& a) { return a.max; }, [](Action& a, double v) { a.max = v; });
  form.addNumber<Action>(
      QObject::tr("Initial"), "initial", unit, scale, -kBig, kBig,
      [](const Action& a) { return a.initial; }, [](Action& a, double v) { a.initial = v; });
  form.addNumber<Action>(
      QObject::tr("Speed"), "speed", unit + "/s", scale, 0.0, kBig,
      [](const Action& a) { return a.speed; }, [](Action& a, double v) { a.speed = v; });
}

void buildPosition(PropertyForm& form) {
  using formats::Position;
  form.addSection(QObject::tr("Position"));
  form.addName<Position>();
  form.addVector<Position>(
      QObject::tr("Translation"), "translation", " m", 1.0,
      [](const Position& p) { return p.transform.translation; },
      [](Position& p, const Vec3& v) { p.transform.translation = v; });
  form.addNumber<Position>(
      QObject::tr("Facing (yaw)"), "yaw", "°", kDegrees, -360.0, 360.0,
      [](const Position& p) { return p.transform.rpy.z(); },
      [](Position& p, double v) { p.transform.rpy.z() = v; });
  form.addVector<Position>(
      QObject::tr("Approach"), "approach", "", 1.0, [](const Position& p) { return p.approach; },
      [](Position& p, const Vec3& v) { p.approach = v; });
  form.addInteger<Position>(
      QObject::tr("Capacity"), "capacity", 1, 1000, [](const Position& p) { return p.capacity; },
      [](Position& p, int v) { p.capacity = v; });
  form.addChoice<Position>(
      QObject::tr("On part"), "part", [&form] { return form.names(ItemKind::Part, true); },
      [](const Position& p) { return p.part; },
      [](Position& p, const std::string& s) { p.part = s; });
}

void buildGesture(PropertyForm& form, const formats::PostureLibrary* postures) {
  using formats::Gesture;
  form.addSection(QObject::tr("Gesture"));
  form.addName<Gesture>();
  form.addChoice<Gesture>(
      QObject::tr("Hand"), "hand",
      [] {
        return QStringList{"any", "left", "right"};
      },
      [](const Gesture& g) { return std::string(formats::handName(g.hand)); },
      [](Gesture& g, const std::string& s) { g.hand = formats::parseHand(s).value_or(g.hand); });
  const QString kExplicit = QObject::tr("(explicit joints)");
  form.addChoice<Gesture>(
      QObject::tr("Posture"), "posture",
      [postures, kExplicit] {
        QStringList names;
        if (postures != nullptr)
          for (const std::string& n : postures->names()) names << QString::fromStdString(n);
        names << kExplicit;
        return names;
      },
      [kExplicit](const Gesture& g) {
        return g.posture.joints.empty() ? g.posture.name : kExplicit.toStdString();
      },
      [postures, kExplicit](Gesture& g, const std::string& s) {
        if (s == kExplicit.toStdString()) {
          const formats::NamedPosture* p = postures ? postures->find(g.posture.name) : nullptr;
          g.posture.joints = p ? p->joints : std::vector<double>(formats::kPostureJoints, 0.0);
          g.posture.name.clear();
        } else {
          g.posture.name = s;
          g.posture.joints.clear();
        }
      });
  if (!form.current<Gesture>().posture.joints.empty()) {
    static const char* joints[formats::kPostureJoints] = {
        "thumb opposition", "thumb abduction",  "thumb mcp",      "thumb ip",
        "index abduction",  "index mcp",        "index pip",      "middle abduction",
        "middle mcp",       "middle pip",       "ring abduction", "ring mcp",
        "ring pip",         "little abduction", "little mcp",     "little pip"};
    for (int j = 0; j < formats::kPostureJoints; ++j)
      form.addNumber<Gesture>(
          QString::fromLatin1(joints[j]), "joints", "°", kDegrees, -180.0, 180.0,
          [j](const Gesture& g) {
            return std::size_t(j) < g.posture.joints.size() ? g.posture.joints[std::size_t(j)]
                                                            : 0.0;
          },
          [j](Gesture& g, double v) {
            g.posture.joints.resize(formats::kPostureJoints, 0.0);
            g.posture.joints[std::size_t(j)] = v;
          });
  }
  form.addChoice<Gesture>(
      QObject::tr("Part"), "part", [&form] { return form.names(ItemKind::Part, false); },
      [](const Gesture& g) { return g.part; },
      [](Gesture& g, const std::string& s) { g.part = s; });
  form.addVector<Gesture>(
      QObject::tr("Grasp site (part frame)"), "grasp site", " m", 1.0,
      [](const Gesture& g) { return g.site; }, [](Gesture& g, const Vec3& v) { g.site = v; });
  form.addVector<Gesture>(
      QObject::tr("Approach (part frame)"), "approach", "", 1.0,
      [](const Gesture& g) { return g.approach; },
      [](Gesture& g, const Vec3& v) { g.approach = v; });
}

}  // namespace

void buildForm(PropertyForm& form, const formats::PostureLibrary* postures) {
  switch (form.ref().kind) {
    case ItemKind::Description:
      buildDescription(form);
      break;
    case ItemKind::Part:
      buildPart(form);
      break;
    case ItemKind::Action:
      buildAction(form);
      break;
    case ItemKind::Command:
      buildCommandForm(form);
      break;
    case ItemKind::Position:
      buildPosition(form);
      break;
    case ItemKind::Gesture:
      buildGesture(form, postures);
      break;
    case ItemKind::Variable:
      buildVariableForm(form);
      break;
    case ItemKind::Behaviour:
      buildBehaviourForm(form);
      break;
  }
}

std::string formShape(const formats::SmartObject& object, ItemRef ref) {
  if (!ref.valid() || ref.kind == ItemKind::Description || ref.index >= itemCount(object, ref.kind))
    return {};
  const auto i = std::size_t(ref.index);
  switch (ref.kind) {
    case ItemKind::Part: {
      const formats::Part& p = object.parts[i];
      return std::to_string(int(p.geometry.kind)) + std::to_string(int(p.geometry.primitive)) +
             (p.centerOfMass ? "c" : "");
    }
    case ItemKind::Action:
      return std::to_string(int(object.actions[i].type));
    case ItemKind::Variable:
      return std::to_string(int(object.variables[i].type));
    case ItemKind::Gesture:
      return object.gestures[i].posture.joints.empty() ? "named" : "joints";
    default:
      return {};
  }
}

}  // namespace somod::modeler
