/* somod/c/world.h: worlds in the C interface: load, save, read their objects and agents. */
#ifndef SOMOD_C_WORLD_H
#define SOMOD_C_WORLD_H

#include "somod/c/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------- */
/* Worlds                                                                                    */

/** A world definition: what a .world.json file says. */
typedef struct somod_world somod_world;

/** One placed object of a world. */
typedef struct somod_world_object {
  const char* name;
  const char* file;     /**< .smobj, relative to the world file */
  somod_transform pose; /**< object frame in the world */
} somod_world_object;

/** One agent of a world. */
typedef struct somod_world_agent {
  const char* name;
  const char* body; /**< the body as JSON text: a preset name or an object */
  somod_transform pose;
  const char* perceiver; /**< "retina" or "oracle" */
  const char* mission;   /**< .mission, relative to the world file; "" for none */
} somod_world_agent;

/** Reads a world file; same conventions as somod_object_load_file. */
SOMOD_C_EXPORT somod_status somod_world_load_file(const char* path, somod_world** world,
                                                  somod_diagnostics** diagnostics);
/** Reads a world from text; path anchors the relative paths of the files it names. */
SOMOD_C_EXPORT somod_status somod_world_load_text(const char* text, size_t length, const char* path,
                                                  somod_world** world,
                                                  somod_diagnostics** diagnostics);
/** Saves the world canonically and atomically. */
SOMOD_C_EXPORT somod_status somod_world_save(const somod_world* world, const char* path,
                                             somod_diagnostics** diagnostics);
/** The canonical text of the world (free with somod_free). */
SOMOD_C_EXPORT somod_status somod_world_write_text(const somod_world* world, char** text,
                                                   size_t* length);
/** Destroys a world (NULL is fine). */
SOMOD_C_EXPORT void somod_world_destroy(somod_world* world);
/** The world's name ("" for none, NULL for a NULL handle). */
SOMOD_C_EXPORT const char* somod_world_name(const somod_world* world);
/** Seconds per tick (0 for NULL). */
SOMOD_C_EXPORT double somod_world_time_step(const somod_world* world);
/** Number of placed objects. */
SOMOD_C_EXPORT size_t somod_world_object_count(const somod_world* world);
/** The placed object at index, or NULL. */
SOMOD_C_EXPORT const somod_world_object* somod_world_object_at(const somod_world* world,
                                                               size_t index);
/** Number of agents. */
SOMOD_C_EXPORT size_t somod_world_agent_count(const somod_world* world);
/** The agent at index, or NULL. */
SOMOD_C_EXPORT const somod_world_agent* somod_world_agent_at(const somod_world* world,
                                                             size_t index);

#ifdef __cplusplus
}
#endif

#endif /* SOMOD_C_WORLD_H */
