// Conversions between somod's C++ definitions and the Python dataclasses of the somod
// package (somod/objects.py, behaviours.py, worlds.py, diagnostics.py, state.py). Python
// objects are plain values, so lists and fields change the way Python users expect; the
// C++ side is rebuilt from them whenever somod reads, validates, prints or saves.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "somod/formats/behaviour.h"
#include "somod/formats/diagnostics.h"
#include "somod/formats/object.h"
#include "somod/formats/world.h"

namespace somod::python {

namespace py = pybind11;

/// The text an object or world was read from, kept beside its Python definition so that
/// diagnostics found later (by the validator) still say line and column.
struct SourceRef {
  std::shared_ptr<const formats::SourceText> text;
};

/// A class of the somod package, e.g. pyClass("objects", "Part").
py::object pyClass(const char* module, const char* name);

/// Reads the fields of a Python object, naming the field in every type error
/// ("parts[2].mass: expected a number, got str").
class Fields {
 public:
  Fields(py::handle object, std::string where) : object_(object), where_(std::move(where)) {}
  /// The field's value.
  py::object get(const char* name) const;
  /// Where the field is, for messages and nested readers.
  std::string at(const char* name) const { return where_ + "." + name; }
  /// The field as a C++ value (str, float, int, bool).
  template <typename T>
  T as(const char* name) const;
  /// The field as an optional number (None is nullopt).
  std::optional<double> optionalNumber(const char* name) const;
  /// The field as a list of strings.
  std::vector<std::string> strings(const char* name) const;

 private:
  py::handle object_;
  std::string where_;
};

/// Raises TypeError naming where: "where: expected WHAT, got TYPE".
[[noreturn]] void typeError(const std::string& where, const char* expected, py::handle got);

/// A number (int or float, not bool).
double numberFromPy(py::handle value, const std::string& where);
py::object valueToPy(const formats::Value& value);
formats::Value valueFromPy(py::handle value, const std::string& where);
py::tuple vec3ToPy(const Eigen::Vector3d& v);
Eigen::Vector3d vec3FromPy(py::handle value, const std::string& where);
py::object jsonToPy(const formats::Json& json);
formats::Json jsonFromPy(py::handle value, const std::string& where);
/// A hand field ("left", "right", "any").
formats::Hand handFromPy(const Fields& in, const char* name);
/// The "extra" field of a dataclass (a dict of unknown members) as a JSON object.
formats::Json extraFromPy(const Fields& in);
py::object transformToPy(const formats::Transform& t);
formats::Transform transformFromPy(py::handle value, const std::string& where);
py::list diagnosticsToPy(const formats::Diagnostics& diagnostics);

py::object conditionToPy(const formats::Condition& c);
formats::Condition conditionFromPy(py::handle value, const std::string& where);
py::object instructionToPy(const formats::Instruction& in);
formats::Instruction instructionFromPy(py::handle value, const std::string& where);
py::object behaviourToPy(const formats::Behaviour& b);
formats::Behaviour behaviourFromPy(py::handle value, const std::string& where);

py::object objectToPy(const formats::SmartObject& object);
formats::SmartObject objectFromPy(py::handle value);
py::object worldToPy(const formats::WorldSpec& world);
formats::WorldSpec worldFromPy(py::handle value);

/// A list of Python items converted one by one (where[i] names each).
template <typename T, typename F>
std::vector<T> listFromPy(py::handle list, const std::string& where, F&& one) {
  if (!py::isinstance<py::sequence>(list) || py::isinstance<py::str>(list))
    typeError(where, "a list", list);
  std::vector<T> out;
  std::size_t i = 0;
  for (py::handle item : list) {
    out.push_back(one(item, where + "[" + std::to_string(i) + "]"));
    ++i;
  }
  return out;
}

/// A Python list of converted C++ items.
template <typename T, typename F>
py::list listToPy(const std::vector<T>& items, F&& one) {
  py::list out;
  for (const T& item : items) out.append(one(item));
  return out;
}

}  // namespace somod::python
