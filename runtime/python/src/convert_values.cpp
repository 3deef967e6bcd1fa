// Conversions of the small value types: values, vectors, JSON members, transforms,
// diagnostics; and the field reader every conversion from Python uses.
#include "convert.h"

#include <pybind11/stl.h>

namespace somod::python {

namespace f = somod::formats;

py::object pyClass(const char* module, const char* name) {
  return py::module_::import((std::string("somod.") + module).c_str()).attr(name);
}

void typeError(const std::string& where, const char* expected, py::handle got) {
  const std::string type = py::str(got.get_type().attr("__name__"));
  throw py::type_error(where + ": expected " + expected + ", got " + type);
}

py::object Fields::get(const char* name) const {
  if (!py::hasattr(object_, name))
    throw py::type_error(where_ + ": " + std::string(py::str(object_.get_type().attr("__name__"))) +
                         " has no field '" + name + "'");
  return object_.attr(name);
}

template <>
std::string Fields::as<std::string>(const char* name) const {
  py::object v = get(name);
  if (!py::isinstance<py::str>(v)) typeError(at(name), "a str", v);
  return v.cast<std::string>();
}

template <>
double Fields::as<double>(const char* name) const {
  return numberFromPy(get(name), at(name));
}

template <>
int Fields::as<int>(const char* name) const {
  py::object v = get(name);
  if (py::isinstance<py::bool_>(v) || !py::hasattr(v, "__index__"))
    typeError(at(name), "an int", v);
  const long long n = py::int_(v).cast<long long>();
  if (n < INT32_MIN || n > INT32_MAX) throw py::value_error(at(name) + ": out of range");
  return static_cast<int>(n);
}

template <>
std::int64_t Fields::as<std::int64_t>(const char* name) const {
  py::object v = get(name);
  if (py::isinstance<py::bool_>(v) || !py::hasattr(v, "__index__"))
    typeError(at(name), "an int", v);
  return py::int_(v).cast<std::int64_t>();
}

template <>
bool Fields::as<bool>(const char* name) const {
  py::object v = get(name);
  if (!py::isinstance<py::bool_>(v)) typeError(at(name), "a bool", v);
  return v.cast<bool>();
}

std::optional<double> Fields::optionalNumber(const char* name) const {
  if (get(name).is_none()) return std::nullopt;
  return as<double>(name);
}

std::vector<std::string> Fields::strings(const char* name) const {
  return listFromPy<std::string>(get(name), at(name), [](py::handle item, const std::string& w) {
    if (!py::isinstance<py::str>(item)) typeError(w, "a str", item);
    return item.cast<std::string>();
  });
}

double numberFromPy(py::handle v, const std::string& where) {
  if (py::isinstance<py::bool_>(v) || !py::hasattr(v, "__float__")) typeError(where, "a number", v);
  return py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>();
}

py::object valueToPy(const f::Value& value) {
  return std::visit([](const auto& v) -> py::object { return py::cast(v); }, value);
}

f::Value valueFromPy(py::handle v, const std::string& where) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::float_>(v)) return v.cast<double>();
  if (py::isinstance<py::int_>(v) || py::hasattr(v, "__index__"))
    return py::int_(py::reinterpret_borrow<py::object>(v)).cast<std::int64_t>();
  if (py::hasattr(v, "__float__")) return numberFromPy(v, where);
  typeError(where, "a bool, int, float or str", v);
}

py::tuple vec3ToPy(const Eigen::Vector3d& v) {
  return py::make_tuple(v.x(), v.y(), v.z());
}

Eigen::Vector3d vec3FromPy(py::handle v, const std::string& where) {
  if (!py::isinstance<py::sequence>(v) || py::isinstance<py::str>(v) || py::len(v) != 3)
    typeError(where, "3 numbers", v);
  Eigen::Vector3d out;
  py::sequence s = py::reinterpret_borrow<py::sequence>(v);
  for (int i = 0; i < 3; ++i) {
    out[i] = numberFromPy(s[static_cast<std::size_t>(i)], where + "[" + std::to_string(i) + "]");
  }
  return out;
}

py::object jsonToPy(const f::Json& json) {
  return py::module_::import("json").attr("loads")(json.dump());
}

f::Json jsonFromPy(py::handle value, const std::string& where) {
  try {
    const std::string text = py::str(py::module_::import("json").attr("dumps")(value));
    return f::Json::parse(text);
  } catch (py::error_already_set& e) {
    throw py::type_error(where + ": not JSON-serialisable: " + std::string(e.what()));
  } catch (const f::Json::exception& e) {
    throw py::value_error(where + ": " + e.what());  // NaN or infinity
  }
}

f::Hand handFromPy(const Fields& in, const char* name) {
  const std::string text = in.as<std::string>(name);
  const std::optional<f::Hand> hand = f::parseHand(text);
  if (!hand) throw py::value_error(in.at(name) + ": '" + text + "' is not left, right or any");
  return *hand;
}

f::Json extraFromPy(const Fields& in) {
  py::object extra = in.get("extra");
  if (!py::isinstance<py::dict>(extra)) typeError(in.at("extra"), "a dict", extra);
  return jsonFromPy(extra, in.at("extra"));
}

py::object transformToPy(const f::Transform& t) {
  return pyClass("objects", "Transform")(vec3ToPy(t.translation), vec3ToPy(t.rpy),
                                         jsonToPy(t.extra));
}

f::Transform transformFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::Transform t;
  t.translation = vec3FromPy(in.get("translation"), in.at("translation"));
  t.rpy = vec3FromPy(in.get("rpy"), in.at("rpy"));
  t.extra = extraFromPy(in);
  return t;
}

py::list diagnosticsToPy(const f::Diagnostics& diagnostics) {
  const py::object type = pyClass("diagnostics", "Diagnostic");
  py::list out;
  for (const f::Diagnostic& d : diagnostics.items())
    out.append(type(f::severityName(d.severity), d.code, d.file, d.pointer, d.line, d.column,
                    d.message, d.suggestion, f::formatDiagnostic(d)));
  return out;
}

}  // namespace somod::python
