#include "somod/formats/common.h"

#include <charconv>
#include <cmath>

namespace somod::formats {

Eigen::Isometry3d Transform::isometry() const {
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.translate(translation);
  result.rotate(Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()));
  return result;
}

const char* handName(Hand hand) {
  switch (hand) {
    case Hand::Any: return "any";
    case Hand::Left: return "left";
    case Hand::Right: return "right";
  }
  return "any";
}

std::optional<Hand> parseHand(std::string_view text) {
  if (text == "any") return Hand::Any;
  if (text == "left") return Hand::Left;
  if (text == "right") return Hand::Right;
  return std::nullopt;
}

const char* varTypeName(VarType type) {
  switch (type) {
    case VarType::Bool: return "bool";
    case VarType::Int: return "int";
    case VarType::Float: return "float";
    case VarType::String: return "string";
    case VarType::Enum: return "enum";
  }
  return "bool";
}

std::optional<VarType> parseVarType(std::string_view text) {
  if (text == "bool") return VarType::Bool;
  if (text == "int") return VarType::Int;
  if (text == "float") return VarType::Float;
  if (text == "string") return VarType::String;
  if (text == "enum") return VarType::Enum;
  return std::nullopt;
}

std::string formatReal(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string text(buffer, result.ptr);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

namespace {
std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default: out += c;
    }
  }
  return out + "\"";
}
}  // namespace

std::string valueToText(const Value& value) {
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const std::int64_t* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const double* d = std::get_if<double>(&value)) return formatReal(*d);
  return quote(std::get<std::string>(value));
}

Json valueToJson(const Value& value) {
  return std::visit([](const auto& v) { return Json(v); }, value);
}

std::optional<Value> valueFromJson(const Json& json) {
  if (json.is_boolean()) return Value(json.get<bool>());
  if (json.is_number_integer()) {
    if (json.is_number_unsigned() && json.get<std::uint64_t>() > INT64_MAX) return std::nullopt;
    return Value(json.get<std::int64_t>());
  }
  if (json.is_number_float()) {
    const double d = json.get<double>();
    if (!std::isfinite(d)) return std::nullopt;
    return Value(d);
  }
  if (json.is_string()) return Value(json.get<std::string>());
  return std::nullopt;
}

const char* valueKindName(const Value& value) {
  switch (value.index()) {
    case 0: return "bool";
    case 1: return "integer";
    case 2: return "number";
    default: return "string";
  }
}

bool isIdentifier(std::string_view name) {
  if (name.empty()) return false;
  auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!alpha(name[0])) return false;
  for (char c : name)
    if (!alpha(c) && !(c >= '0' && c <= '9')) return false;
  return true;
}

}  // namespace somod::formats
