#include "field_reader.h"

#include <algorithm>
#include <cmath>

#include "somod/formats/suggest.h"

namespace somod::formats::detail {

void ReadContext::report(Severity severity, const std::string& pointer, std::string code,
                         std::string message, std::string suggestion, bool atKey) {
  Diagnostic d;
  d.severity = severity;
  d.code = std::move(code);
  d.file = file_;
  d.pointer = pointer;
  d.message = std::move(message);
  d.suggestion = std::move(suggestion);
  if (source_ != nullptr) {
    const PositionIndex& index = source_->index();
    const TextPosition p = atKey ? index.key(pointer) : index.value(pointer);
    d.line = p.line;
    d.column = p.column;
  }
  diagnostics_.add(std::move(d));
}

std::string jsonKindName(const Json& json) {
  switch (json.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned: return "an integer";
    case Json::value_t::number_float: return "a number";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    default: return "a value of another kind";
  }
}

Fields::Fields(const Json& json, std::string pointer, ReadContext& context,
               std::initializer_list<const char*> known)
    : pointer_(std::move(pointer)), context_(context), known_(known.begin(), known.end()) {
  if (json.is_object()) {
    object_ = &json;
  } else {
    context_.error(pointer_, "wrong-type", "expected an object, found " + jsonKindName(json));
  }
}

Fields::Fields(const Json& json, std::string pointer, ReadContext& context,
               std::vector<std::string> known)
    : pointer_(std::move(pointer)), context_(context), known_(std::move(known)) {
  if (json.is_object()) {
    object_ = &json;
  } else {
    context_.error(pointer_, "wrong-type", "expected an object, found " + jsonKindName(json));
  }
}

bool Fields::has(const char* key) const { return object_ != nullptr && object_->contains(key); }

void Fields::typeError(const char* key, const char* expected, const Json& got) {
  context_.error(pointerOf(key), "wrong-type",
                 std::string("'") + key + "' must be " + expected + ", not " + jsonKindName(got));
}

const Json* Fields::member(const char* key) {
  if (object_ == nullptr) return nullptr;
  const auto it = object_->find(key);
  return it == object_->end() ? nullptr : &*it;
}

const Json* Fields::array(const char* key) {
  const Json* j = member(key);
  if (j != nullptr && !j->is_array()) {
    typeError(key, "an array", *j);
    return nullptr;
  }
  return j;
}

const Json* Fields::object(const char* key) {
  const Json* j = member(key);
  if (j != nullptr && !j->is_object()) {
    typeError(key, "an object", *j);
    return nullptr;
  }
  return j;
}

std::string Fields::string(const char* key, const std::string& fallback, bool required) {
  const Json* j = member(key);
  if (j == nullptr) {
    if (required && object_ != nullptr)
      context_.error(pointer_, "missing-field", std::string("missing required field '") + key + "'");
    return fallback;
  }
  if (!j->is_string()) {
    typeError(key, "a string", *j);
    return fallback;
  }
  return j->get<std::string>();
}

std::optional<double> Fields::optionalNumber(const char* key) {
  const Json* j = member(key);
  if (j == nullptr) return std::nullopt;
  if (!j->is_number()) {
    typeError(key, "a number", *j);
    return std::nullopt;
  }
  const double d = j->get<double>();
  if (!std::isfinite(d)) {
    context_.error(pointerOf(key), "out-of-range",
                   std::string("'") + key + "' is too large to be represented");
    return std::nullopt;
  }
  return d;
}

double Fields::number(const char* key, double fallback, bool required) {
  if (required && object_ != nullptr && !has(key)) {
    context_.error(pointer_, "missing-field", std::string("missing required field '") + key + "'");
    return fallback;
  }
  return optionalNumber(key).value_or(fallback);
}

std::optional<std::int64_t> Fields::optionalInteger(const char* key) {
  const Json* j = member(key);
  if (j == nullptr) return std::nullopt;
  if (!j->is_number_integer()) {
    typeError(key, "an integer", *j);
    return std::nullopt;
  }
  if (j->is_number_unsigned() && j->get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX)) {
    context_.error(pointerOf(key), "out-of-range", std::string("'") + key + "' is too large");
    return std::nullopt;
  }
  return j->get<std::int64_t>();
}

int Fields::integer(const char* key, int fallback, bool required) {
  if (required && object_ != nullptr && !has(key)) {
    context_.error(pointer_, "missing-field", std::string("missing required field '") + key + "'");
    return fallback;
  }
  const std::optional<std::int64_t> v = optionalInteger(key);
  if (!v) return fallback;
  if (*v < INT32_MIN || *v > INT32_MAX) {
    context_.error(pointerOf(key), "out-of-range", std::string("'") + key + "' is out of range");
    return fallback;
  }
  return static_cast<int>(*v);
}

bool Fields::boolean(const char* key, bool fallback) {
  const Json* j = member(key);
  if (j == nullptr) return fallback;
  if (!j->is_boolean()) {
    typeError(key, "true or false", *j);
    return fallback;
  }
  return j->get<bool>();
}

std::optional<Vec3> Fields::optionalVec3(const char* key) {
  const Json* j = member(key);
  if (j == nullptr) return std::nullopt;
  const bool shaped = j->is_array() && j->size() == 3 &&
                      std::all_of(j->begin(), j->end(), [](const Json& e) { return e.is_number(); });
  if (!shaped) {
    typeError(key, "an array of 3 numbers", *j);
    return std::nullopt;
  }
  Vec3 v((*j)[0].get<double>(), (*j)[1].get<double>(), (*j)[2].get<double>());
  if (!v.allFinite()) {
    context_.error(pointerOf(key), "out-of-range", std::string("'") + key + "' has a number too large to be represented");
    return std::nullopt;
  }
  return v;
}

Vec3 Fields::vec3(const char* key, const Vec3& fallback, bool required) {
  if (required && object_ != nullptr && !has(key)) {
    context_.error(pointer_, "missing-field", std::string("missing required field '") + key + "'");
    return fallback;
  }
  return optionalVec3(key).value_or(fallback);
}

std::vector<std::string> Fields::strings(const char* key) {
  std::vector<std::string> out;
  const Json* j = array(key);
  if (j == nullptr) return out;
  for (std::size_t i = 0; i < j->size(); ++i) {
    const Json& e = (*j)[i];
    if (e.is_string()) {
      out.push_back(e.get<std::string>());
    } else {
      context_.error(pointerJoin(pointerOf(key), i), "wrong-type",
                     "expected a string, found " + jsonKindName(e));
    }
  }
  return out;
}

std::vector<double> Fields::numbers(const char* key) {
  std::vector<double> out;
  const Json* j = array(key);
  if (j == nullptr) return out;
  for (std::size_t i = 0; i < j->size(); ++i) {
    const Json& e = (*j)[i];
    if (e.is_number() && std::isfinite(e.get<double>())) {
      out.push_back(e.get<double>());
    } else {
      context_.error(pointerJoin(pointerOf(key), i), "wrong-type",
                     "expected a finite number, found " + jsonKindName(e));
    }
  }
  return out;
}

Transform Fields::transform(const char* key) {
  Transform t;
  const Json* j = object(key);
  if (j == nullptr) return t;
  Fields f(*j, pointerOf(key), context_, {"translation", "rpy"});
  t.translation = f.vec3("translation", Vec3::Zero());
  t.rpy = f.vec3("rpy", Vec3::Zero());
  t.extra = f.extra();
  return t;
}

Json Fields::extra() {
  Json out = Json::object();
  if (object_ == nullptr) return out;
  for (auto it = object_->begin(); it != object_->end(); ++it) {
    const std::string& key = it.key();
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    out[key] = it.value();
    if (key.rfind("x-", 0) == 0 || key.rfind("x_", 0) == 0) continue;
    context_.report(Severity::Warning, pointerJoin(pointer_, key), "unknown-field",
                    "unknown field '" + key + "' is kept as it is", didYouMean(key, known_), true);
  }
  return out;
}

Material readMaterial(const Json& json, const std::string& pointer, ReadContext& context) {
  Material m;
  Fields f(json, pointer, context, {"color", "ambient", "diffuse", "specular", "shininess"});
  m.color = f.vec3("color", m.color);
  m.ambient = f.number("ambient", m.ambient);
  m.diffuse = f.number("diffuse", m.diffuse);
  m.specular = f.number("specular", m.specular);
  m.shininess = f.number("shininess", m.shininess);
  m.extra = f.extra();
  return m;
}

}  // namespace somod::formats::detail
