// Worlds in the C API: load, save, and read their objects and agents.
#include "guard.h"
#include "handles.h"
#include "somod/formats/io.h"

namespace somod::c {

namespace {

somod_status giveWorld(formats::WorldRead read, somod_world** world,
                       somod_diagnostics** diagnostics) {
  giveDiagnostics(diagnostics, read.diagnostics);
  const bool produced = read.world.has_value();
  if (produced) {
    auto handle = std::make_unique<somod_world>();
    handle->world = std::move(*read.world);
    handle->fileVersion = read.fileVersion;
    for (const formats::ObjectInstance& o : handle->world.objects)
      handle->objects.push_back({o.name.c_str(), o.file.c_str(), toC(o.pose)});
    for (const formats::AgentSpec& a : handle->world.agents)
      handle->agents.push_back({a.name.c_str(), handle->texts.keep(a.body.dump()), toC(a.pose),
                                a.perception.perceiver.c_str(), a.mission.c_str()});
    *world = handle.release();
  }
  return readStatus(produced, read.diagnostics, "the world");
}

}  // namespace

}  // namespace somod::c

using namespace somod::c;  // NOLINT: the entry points below are thin
namespace f = somod::formats;

extern "C" {

somod_status somod_world_load_file(const char* path, somod_world** world,
                                   somod_diagnostics** diagnostics) {
  if (diagnostics != nullptr) *diagnostics = nullptr;
  if (world != nullptr) *world = nullptr;
  return guard(__func__, [&](const char* fn) {
    if (path == nullptr) return failNull(fn, "path");
    if (world == nullptr) return failNull(fn, "world");
    return giveWorld(f::readWorldFile(path), world, diagnostics);
  });
}

somod_status somod_world_load_text(const char* text, size_t length, const char* path,
                                   somod_world** world, somod_diagnostics** diagnostics) {
  if (diagnostics != nullptr) *diagnostics = nullptr;
  if (world != nullptr) *world = nullptr;
  return guard(__func__, [&](const char* fn) {
    if (text == nullptr) return failNull(fn, "text");
    if (world == nullptr) return failNull(fn, "world");
    return giveWorld(f::readWorldText(std::string_view(text, length), path ? path : ""), world,
                     diagnostics);
  });
}

somod_status somod_world_save(const somod_world* world, const char* path,
                              somod_diagnostics** diagnostics) {
  if (diagnostics != nullptr) *diagnostics = nullptr;
  return guard(__func__, [&](const char* fn) {
    if (world == nullptr) return failNull(fn, "world");
    if (path == nullptr) return failNull(fn, "path");
    const f::Diagnostics found = f::saveWorld(world->world, path);
    giveDiagnostics(diagnostics, found);
    return found.hasErrors() ? fail(SOMOD_ERROR_IO, firstError(found)) : SOMOD_OK;
  });
}

somod_status somod_world_write_text(const somod_world* world, char** text, size_t* length) {
  if (text != nullptr) *text = nullptr;
  return guard(__func__, [&](const char* fn) {
    if (world == nullptr) return failNull(fn, "world");
    if (text == nullptr) return failNull(fn, "text");
    return giveText(f::writeWorld(world->world), text, length);
  });
}

void somod_world_destroy(somod_world* world) {
  delete world;
}

const char* somod_world_name(const somod_world* world) {
  return guardValue<const char*>(__func__, nullptr, [&](const char* fn) {
    return world == nullptr ? missing<const char*>(fn, "world") : world->world.name.c_str();
  });
}

double somod_world_time_step(const somod_world* world) {
  return guardValue<double>(__func__, 0.0, [&](const char* fn) {
    return world == nullptr ? missing<double>(fn, "world") : world->world.timeStep;
  });
}

size_t somod_world_object_count(const somod_world* world) {
  return guardValue<size_t>(__func__, 0, [&](const char* fn) {
    return world == nullptr ? missing<size_t>(fn, "world") : world->objects.size();
  });
}

const somod_world_object* somod_world_object_at(const somod_world* world, size_t index) {
  return guardValue<const somod_world_object*>(__func__, nullptr, [&](const char* fn) {
    if (world == nullptr) return missing<const somod_world_object*>(fn, "world");
    return itemAt(fn, "object", world->objects, index);
  });
}

size_t somod_world_agent_count(const somod_world* world) {
  return guardValue<size_t>(__func__, 0, [&](const char* fn) {
    return world == nullptr ? missing<size_t>(fn, "world") : world->agents.size();
  });
}

const somod_world_agent* somod_world_agent_at(const somod_world* world, size_t index) {
  return guardValue<const somod_world_agent*>(__func__, nullptr, [&](const char* fn) {
    if (world == nullptr) return missing<const somod_world_agent*>(fn, "world");
    return itemAt(fn, "agent", world->agents, index);
  });
}

}  // extern "C"
