#include "canonical_json.h"

namespace somod::formats::detail {

namespace {

constexpr std::size_t kWidth = 100;

bool isScalar(const OJson& v) { return !v.is_object() && !v.is_array(); }

bool isScalarArray(const OJson& v) {
  if (!v.is_array()) return false;
  for (const OJson& e : v)
    if (!isScalar(e)) return false;
  return true;
}

// Whether a container may be printed on one line at all (width aside).
bool flat(const OJson& v) {
  if (v.is_array()) return isScalarArray(v);
  for (const auto& item : v.items())
    if (!isScalar(item.value()) && !isScalarArray(item.value())) return false;
  return true;
}

std::string scalar(const OJson& v) {
  return v.dump(-1, ' ', false, OJson::error_handler_t::replace);
}

std::string oneLine(const OJson& v) {
  if (isScalar(v)) return scalar(v);
  std::string out;
  if (v.is_array()) {
    out = "[";
    bool first = true;
    for (const OJson& e : v) {
      if (!first) out += ", ";
      first = false;
      out += oneLine(e);
    }
    return out + "]";
  }
  out = "{";
  bool first = true;
  for (const auto& item : v.items()) {
    if (!first) out += ", ";
    first = false;
    out += scalar(OJson(item.key())) + ": " + oneLine(item.value());
  }
  return out + "}";
}

void write(const OJson& v, std::size_t indent, std::size_t used, std::string& out) {
  if (isScalar(v)) {
    out += scalar(v);
    return;
  }
  if (v.empty()) {
    out += v.is_array() ? "[]" : "{}";
    return;
  }
  if (flat(v)) {
    const std::string line = oneLine(v);
    if (used + line.size() <= kWidth) {
      out += line;
      return;
    }
  }
  const std::string pad(indent + 2, ' ');
  out += v.is_array() ? "[\n" : "{\n";
  bool first = true;
  if (v.is_array()) {
    for (const OJson& e : v) {
      if (!first) out += ",\n";
      first = false;
      out += pad;
      write(e, indent + 2, pad.size(), out);
    }
  } else {
    for (const auto& item : v.items()) {
      if (!first) out += ",\n";
      first = false;
      const std::string key = scalar(OJson(item.key())) + ": ";
      out += pad + key;
      write(item.value(), indent + 2, pad.size() + key.size(), out);
    }
  }
  out += "\n" + std::string(indent, ' ') + (v.is_array() ? "]" : "}");
}

}  // namespace

std::string dumpCanonical(const OJson& value) {
  std::string out;
  write(value, 0, 0, out);
  out += "\n";
  return out;
}

}  // namespace somod::formats::detail
