// Smart objects in the C API: load, validate, save, and read every feature class.
#include <cstdlib>
#include <cstring>

#include "guard.h"
#include "handles.h"
#include "somod/formats/io.h"
#include "somod/formats/validator.h"
#include "somod/runtime/compile.h"

namespace somod::c {

namespace {

somod_status giveObject(formats::ObjectRead read, somod_object** object,
                        somod_diagnostics** diagnostics) {
  giveDiagnostics(diagnostics, read.diagnostics);
  const bool produced = read.object.has_value();
  if (produced) {
    auto handle = std::make_unique<somod_object>();
    handle->object = std::move(*read.object);
    handle->fileVersion = read.fileVersion;
    buildObjectInfos(handle->object, handle->infos);  // after the object is in its place
    *object = handle.release();
  }
  return readStatus(produced, read.diagnostics, "the object");
}

}  // namespace

somod_status giveText(const std::string& text, char** out, size_t* length) {
  char* copy = static_cast<char*>(std::malloc(text.size() + 1));
  if (copy == nullptr) return fail(SOMOD_ERROR_INTERNAL, "out of memory");
  std::memcpy(copy, text.c_str(), text.size() + 1);
  *out = copy;
  if (length != nullptr) *length = text.size();
  return SOMOD_OK;
}

}  // namespace somod::c

using namespace somod::c;  // NOLINT: the entry points below are thin
namespace f = somod::formats;

extern "C" {

somod_status somod_object_load_file(const char* path, somod_object** object,
                                    somod_diagnostics** diagnostics) {
  if (diagnostics != nullptr) *diagnostics = nullptr;
  if (object != nullptr) *object = nullptr;
  return guard(__func__, [&](const char* fn) {
    if (path == nullptr) return failNull(fn, "path");
    if (object == nullptr) return failNull(fn, "object");
    return giveObject(f::readObjectFile(path), object, diagnostics);
  });
}

somod_status somod_object_load_text(const char* text, size_t length, const char* path,
                                    somod_object** object, somod_diagnostics** diagnostics) {
  if (diagnostics != nullptr) *diagnostics = nullptr;
  if (object != nullptr) *object = nullptr;
  return guard(__func__, [&](const char* fn) {
    if (text == nullptr) return failNull(fn, "text");
    if (object == nullptr) return failNull(fn, "object");
    return giveObject(f::readObjectText(std::string_view(text, length), path ? path : ""), object,
                      diagnostics);
  });
}

somod_status somod_object_validate(const somod_object* object, somod_diagnostics** diagnostics) {
  if (diagnostics != nullptr) *diagnostics = nullptr;
  return guard(__func__, [&](const char* fn) {
    if (object == nullptr) return failNull(fn, "object");
    f::ValidateOptions options;
    options.postures = &somod::runtime::defaultPostures();
    const f::Diagnostics found = f::validateObject(object->object, options);
    giveDiagnostics(diagnostics, found);
    if (!found.hasErrors()) return SOMOD_OK;
    return fail(SOMOD_ERROR_INVALID_INPUT, firstError(found));
  });
}

somod_status somod_object_save(const somod_object* object, const char* path,
                               somod_diagnostics** diagnostics) {
  if (diagnostics != nullptr) *diagnostics = nullptr;
  return guard(__func__, [&](const char* fn) {
    if (object == nullptr) return failNull(fn, "object");
    if (path == nullptr) return failNull(fn, "path");
    const f::Diagnostics found = f::saveObject(object->object, path);
    giveDiagnostics(diagnostics, found);
    return found.hasErrors() ? fail(SOMOD_ERROR_IO, firstError(found)) : SOMOD_OK;
  });
}

somod_status somod_object_write_text(const somod_object* object, char** text, size_t* length) {
  if (text != nullptr) *text = nullptr;
  return guard(__func__, [&](const char* fn) {
    if (object == nullptr) return failNull(fn, "object");
    if (text == nullptr) return failNull(fn, "text");
    return giveText(f::writeObject(object->object), text, length);
  });
}

void somod_object_destroy(somod_object* object) {
  delete object;
}

int somod_object_file_version(const somod_object* object) {
  return guardValue<int>(__func__, 0, [&](const char* fn) {
    return object == nullptr ? missing<int>(fn, "object") : object->fileVersion;
  });
}

const somod_description* somod_object_description(const somod_object* object) {
  return guardValue<const somod_description*>(__func__, nullptr, [&](const char* fn) {
    return object == nullptr ? missing<const somod_description*>(fn, "object")
                             : &object->infos.description;
  });
}

}  // extern "C"
