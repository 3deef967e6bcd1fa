/* somod_c.h: the stable C interface of somod, for programs that bind C (game engines, other
 * languages' foreign-function interfaces). It covers the format library (objects, worlds,
 * diagnostics, the eight feature classes, saving) and the essentials of the runtime (runs:
 * create, step, read agent and object state).
 *
 * Conventions:
 * - Handles are opaque. Every handle a function gives you is yours: destroy it with the
 *   matching somod_*_destroy (they accept NULL). Strings the library allocates for you
 *   (somod_*_write_text) are freed with somod_free.
 * - Functions that do something return a somod_status; on failure somod_last_error()
 *   says why, in one sentence. Getters return a value, or NULL / 0 / -1 on a NULL handle
 *   or an index out of range (and set the last error).
 * - Info structs (somod_part, somod_agent_state, ...) are owned by the handle they came
 *   from. Object and world infos live as long as their handle; run infos until the next
 *   somod_run_step or somod_run_destroy. Later versions only append fields at the end, and
 *   callers never allocate these structs, so old programs keep working.
 * - Strings are UTF-8 and never NULL in infos ("" when absent). Units: metres, radians,
 *   seconds, kilograms. Rotations are roll, pitch, yaw about fixed x, y, z (docs/format.md).
 * - No exception or C++ type crosses this boundary. A handle must not be used from two
 *   threads at once; different handles may.
 */
#ifndef SOMOD_SOMOD_C_H
#define SOMOD_SOMOD_C_H

#include <stddef.h>
#include <stdint.h>

#include "somod/c_export.h"

#ifdef __cplusplus
extern "C" {
#endif

/** The version of this interface; raised when something is added. */
#define SOMOD_C_API_VERSION 1

/* ---------------------------------------------------------------------------------------- */
/* Status, errors, memory                                                                    */

/** What a call did. */
typedef enum somod_status {
  SOMOD_OK = 0,                    /**< done */
  SOMOD_ERROR_NULL_ARGUMENT = 1,   /**< a required handle or pointer was NULL */
  SOMOD_ERROR_INVALID_ARGUMENT = 2,/**< an index out of range, a bad count or name */
  SOMOD_ERROR_IO = 3,              /**< a file could not be read or written */
  SOMOD_ERROR_INVALID_INPUT = 4,   /**< the input has errors: see the diagnostics */
  SOMOD_ERROR_UNSUPPORTED = 5,     /**< this build lacks what was asked (e.g. a perceiver) */
  SOMOD_ERROR_INTERNAL = 6         /**< an unexpected failure (out of memory, a bug) */
} somod_status;

/** The interface version the library was built with (SOMOD_C_API_VERSION). */
SOMOD_C_EXPORT int somod_api_version(void);
/** The somod release, e.g. "0.1.0". */
SOMOD_C_EXPORT const char* somod_version(void);
/** A status's name, e.g. "SOMOD_ERROR_IO". */
SOMOD_C_EXPORT const char* somod_status_name(somod_status status);
/** Why the last failed call of this thread failed; "" after a success. */
SOMOD_C_EXPORT const char* somod_last_error(void);
/** Frees memory the library allocated for the caller (accepts NULL). */
SOMOD_C_EXPORT void somod_free(void* memory);
/** The resource folder in use (schema, gesture library, bodies). */
SOMOD_C_EXPORT const char* somod_resource_dir(void);

/* ---------------------------------------------------------------------------------------- */
/* Diagnostics                                                                               */

/** A list of findings about files: what readers, the validator and runs report. */
typedef struct somod_diagnostics somod_diagnostics;

/** How serious a diagnostic is; only errors make a file invalid. */
typedef enum somod_severity {
  SOMOD_SEVERITY_ERROR = 0,
  SOMOD_SEVERITY_WARNING = 1,
  SOMOD_SEVERITY_NOTE = 2
} somod_severity;

/** One finding about one place in one file. */
typedef struct somod_diagnostic {
  somod_severity severity;
  const char* code;       /**< stable identifier, e.g. "unknown-reference" */
  const char* file;       /**< as given by the caller; "" for in-memory text */
  const char* pointer;    /**< RFC 6901 JSON pointer; "" for non-JSON text */
  int line;               /**< 1-based; 0 when unknown */
  int column;             /**< 1-based, in code points; 0 when unknown */
  const char* message;    /**< what is wrong, one sentence */
  const char* suggestion; /**< an obvious fix ("did you mean 'front'?"); may be "" */
  const char* formatted;  /**< "file:line:col: error: message (suggestion) [pointer]" */
} somod_diagnostic;

/** Number of diagnostics (0 for NULL). */
SOMOD_C_EXPORT size_t somod_diagnostics_count(const somod_diagnostics* diagnostics);
/** Number of diagnostics of one severity. */
SOMOD_C_EXPORT size_t somod_diagnostics_count_severity(const somod_diagnostics* diagnostics,
                                                       somod_severity severity);
/** The diagnostic at index, or NULL. */
SOMOD_C_EXPORT const somod_diagnostic* somod_diagnostics_get(const somod_diagnostics* diagnostics,
                                                             size_t index);
/** Destroys a diagnostics list (NULL is fine). */
SOMOD_C_EXPORT void somod_diagnostics_destroy(somod_diagnostics* diagnostics);

/* ---------------------------------------------------------------------------------------- */
/* Smart objects                                                                             */

/** A smart object definition: what a .smobj file says. */
typedef struct somod_object somod_object;

/** Reads an object file. *object is set whenever the text could be read as an object, even
 * with errors (SOMOD_ERROR_INVALID_INPUT), so a tool can show it; destroy it when not NULL.
 * diagnostics (may be NULL) receives every finding; destroy it too. */
SOMOD_C_EXPORT somod_status somod_object_load_file(const char* path, somod_object** object,
                                                   somod_diagnostics** diagnostics);
/** Reads an object from length bytes of text; path (may be NULL) names it in diagnostics
 * and anchors relative mesh paths. Same conventions as somod_object_load_file. */
SOMOD_C_EXPORT somod_status somod_object_load_text(const char* text, size_t length,
                                                   const char* path, somod_object** object,
                                                   somod_diagnostics** diagnostics);
/** Validates references, names, domains, ranges and files (with the default gesture
 * library). SOMOD_OK when there is no error, SOMOD_ERROR_INVALID_INPUT otherwise. */
SOMOD_C_EXPORT somod_status somod_object_validate(const somod_object* object,
                                                  somod_diagnostics** diagnostics);
/** Saves the object canonically and atomically (the old file stays on failure). */
SOMOD_C_EXPORT somod_status somod_object_save(const somod_object* object, const char* path,
                                              somod_diagnostics** diagnostics);
/** The canonical text of the object, NUL-terminated, in *text (free with somod_free);
 * length (may be NULL) receives its size in bytes. */
SOMOD_C_EXPORT somod_status somod_object_write_text(const somod_object* object, char** text,
                                                    size_t* length);
/** Destroys an object (NULL is fine). */
SOMOD_C_EXPORT void somod_object_destroy(somod_object* object);
/** The format version the file had before migration (0 for NULL). */
SOMOD_C_EXPORT int somod_object_file_version(const somod_object* object);

/** The feature classes of the paper's Table 1 that are lists. */
typedef enum somod_feature {
  SOMOD_FEATURE_PARTS = 0,
  SOMOD_FEATURE_ACTIONS = 1,
  SOMOD_FEATURE_COMMANDS = 2,
  SOMOD_FEATURE_POSITIONS = 3,
  SOMOD_FEATURE_GESTURES = 4,
  SOMOD_FEATURE_VARIABLES = 5,
  SOMOD_FEATURE_BEHAVIOURS = 6
} somod_feature;

/** Number of items of a feature class (0 for NULL or an unknown class). */
SOMOD_C_EXPORT size_t somod_object_count(const somod_object* object, somod_feature feature);
/** Index of the item of that name, or -1. */
SOMOD_C_EXPORT int64_t somod_object_find(const somod_object* object, somod_feature feature,
                                         const char* name);

/** Which hand. */
typedef enum somod_hand { SOMOD_HAND_ANY = 0, SOMOD_HAND_LEFT = 1, SOMOD_HAND_RIGHT = 2 } somod_hand;

/** A placement: translation (m), then rotation roll, pitch, yaw (rad, fixed x, y, z). */
typedef struct somod_transform {
  double translation[3]; /**< metres */
  double rpy[3];         /**< radians */
} somod_transform;

/** The type of a literal value. */
typedef enum somod_value_type {
  SOMOD_VALUE_BOOL = 0,
  SOMOD_VALUE_INT = 1,
  SOMOD_VALUE_FLOAT = 2,
  SOMOD_VALUE_STRING = 3 /**< strings and enum values */
} somod_value_type;

/** A literal value: read the member its type names. */
typedef struct somod_value {
  somod_value_type type;
  int boolean;        /**< SOMOD_VALUE_BOOL: 0 or 1 */
  int64_t integer;    /**< SOMOD_VALUE_INT */
  double real;        /**< SOMOD_VALUE_FLOAT (also set for INT, as a double) */
  const char* string; /**< SOMOD_VALUE_STRING; "" otherwise */
} somod_value;

/** Descriptions: what the object is. */
typedef struct somod_description {
  const char* name;
  const char* class_name; /**< semantic class; perception classifies to it */
  const char* purpose;
  const char* design_intent;
  const char* text;
  size_t tag_count;
  const char* const* tags; /**< tag_count strings */
  int perceptible;         /**< 0 or 1 */
} somod_description;

/** The object's descriptions, or NULL. */
SOMOD_C_EXPORT const somod_description* somod_object_description(const somod_object* object);

/** A part's geometry kind. */
typedef enum somod_geometry_kind { SOMOD_GEOMETRY_PRIMITIVE = 0, SOMOD_GEOMETRY_MESH = 1 } somod_geometry_kind;

/** Parts: named pieces of the object. */
typedef struct somod_part {
  const char* name;
  const char* parent;            /**< "" for a root part */
  somod_geometry_kind geometry;
  const char* primitive;         /**< "box", "sphere", "cylinder", "cone", "prism"; "" for mesh */
  double size[3];                /**< box: edge lengths, metres */
  double radius;                 /**< metres */
  double height;                 /**< metres */
  int sides;                     /**< prism */
  const char* mesh;              /**< mesh file relative to the object file; "" for primitives */
  const char* node;              /**< node in the mesh file; "" for the whole file */
  somod_transform transform;     /**< in the parent's frame */
  double mass;                   /**< kilograms */
  int has_center_of_mass;        /**< 0: the part origin */
  double center_of_mass[3];      /**< metres, part frame */
  double color[3];               /**< linear RGB in [0, 1] */
  double ambient, diffuse, specular, shininess; /**< Phong */
} somod_part;

/** Actions: one degree of freedom of one part. */
typedef struct somod_action {
  const char* name;
  const char* part;
  const char* type;   /**< "rotation" or "translation" */
  double axis[3];     /**< parent frame */
  double pivot[3];    /**< metres, parent frame */
  double min, max;    /**< metres or radians */
  double initial;     /**< metres or radians */
  double speed;       /**< m/s or rad/s */
} somod_action;

/** Commands: named, parameterised uses of actions. */
typedef struct somod_command {
  const char* name;
  const char* description;
  size_t parameter_count;
  size_t move_count;
} somod_command;

/** A command parameter. */
typedef struct somod_command_parameter {
  const char* name;
  double min, max;      /**< unit of the moved action */
  double default_value; /**< unit of the moved action */
} somod_command_parameter;

/** One action moved by a command. */
typedef struct somod_command_move {
  const char* action;
  int has_to;               /**< 1: a fixed target in `to`; 0: `to_parameter` names one */
  double to;                /**< metres or radians */
  const char* to_parameter;
  int has_speed;            /**< 0: the action's speed */
  double speed;             /**< m/s or rad/s */
} somod_command_move;

/** Positions: where an agent stands. */
typedef struct somod_position {
  const char* name;
  somod_transform transform; /**< object frame (or the part's); the agent faces local +x */
  double approach[3];
  int capacity;
  const char* part;          /**< "" when it moves with no part */
} somod_position;

/** Gestures: how a hand takes hold. */
typedef struct somod_gesture {
  const char* name;
  somod_hand hand;
  const char* posture;       /**< a library posture name, or "" for explicit joints */
  size_t joint_count;        /**< 16 for explicit joints, else 0 */
  const double* joints;      /**< radians */
  const char* part;
  double site[3];            /**< metres, part frame */
  double approach[3];        /**< part frame */
} somod_gesture;

/** A variable's declared type. */
typedef enum somod_variable_type {
  SOMOD_VARIABLE_BOOL = 0,
  SOMOD_VARIABLE_INT = 1,
  SOMOD_VARIABLE_FLOAT = 2,
  SOMOD_VARIABLE_STRING = 3,
  SOMOD_VARIABLE_ENUM = 4
} somod_variable_type;

/** Variables: typed state with an initial value. */
typedef struct somod_variable {
  const char* name;
  somod_variable_type type;
  somod_value initial;
  int has_min, has_max; /**< int and float ranges */
  double min, max;
  size_t value_count;   /**< enum: its domain */
  const char* const* values;
  const char* description;
} somod_variable;

/** Behaviours: interaction plans. */
typedef struct somod_behaviour {
  const char* name;
  const char* description;
  int capacity;
  const char* precondition; /**< in the textual syntax; "" when always available */
  size_t instruction_count;
  const char* text;         /**< the whole "behaviour ... end" block, textual syntax */
} somod_behaviour;

/** One instruction of a behaviour. */
typedef struct somod_instruction {
  const char* op;        /**< "goto", "play", ... as in the JSON "op" */
  int agent_side;        /**< 1 for instructions that move the agent */
  const char* target;    /**< the variable, command, behaviour, position, part or gesture */
  const char* condition; /**< check, wait_until: textual syntax; "" otherwise */
  int has_timeout;
  double timeout;        /**< wait_until: seconds */
  const char* mode;      /**< set: "=", "+=" or "-=" */
  somod_value value;     /**< set */
  int wait;              /**< play: 0 for nowait */
  double seconds;        /**< wait */
  somod_hand hand;
  size_t argument_count; /**< play */
  const char* const* argument_names;
  const double* argument_values; /**< unit of each parameter */
  const char* text;      /**< the instruction in the textual syntax, one line */
} somod_instruction;

/** The part at index, or NULL. */
SOMOD_C_EXPORT const somod_part* somod_object_part(const somod_object* object, size_t index);
/** The action at index, or NULL. */
SOMOD_C_EXPORT const somod_action* somod_object_action(const somod_object* object, size_t index);
/** The command at index, or NULL. */
SOMOD_C_EXPORT const somod_command* somod_object_command(const somod_object* object, size_t index);
/** Parameter `index` of command `command`, or NULL. */
SOMOD_C_EXPORT const somod_command_parameter* somod_object_command_parameter(
    const somod_object* object, size_t command, size_t index);
/** Move `index` of command `command`, or NULL. */
SOMOD_C_EXPORT const somod_command_move* somod_object_command_move(const somod_object* object,
                                                                   size_t command, size_t index);
/** The position at index, or NULL. */
SOMOD_C_EXPORT const somod_position* somod_object_position(const somod_object* object,
                                                           size_t index);
/** The gesture at index, or NULL. */
SOMOD_C_EXPORT const somod_gesture* somod_object_gesture(const somod_object* object, size_t index);
/** The variable at index, or NULL. */
SOMOD_C_EXPORT const somod_variable* somod_object_variable(const somod_object* object,
                                                           size_t index);
/** The behaviour at index, or NULL. */
SOMOD_C_EXPORT const somod_behaviour* somod_object_behaviour(const somod_object* object,
                                                             size_t index);
/** Instruction `index` of behaviour `behaviour`, or NULL. */
SOMOD_C_EXPORT const somod_instruction* somod_object_instruction(const somod_object* object,
                                                                 size_t behaviour, size_t index);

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
  const char* body;      /**< the body as JSON text: a preset name or an object */
  somod_transform pose;
  const char* perceiver; /**< "retina" or "oracle" */
  const char* mission;   /**< .mission, relative to the world file; "" for none */
} somod_world_agent;

/** Reads a world file; same conventions as somod_object_load_file. */
SOMOD_C_EXPORT somod_status somod_world_load_file(const char* path, somod_world** world,
                                                  somod_diagnostics** diagnostics);
/** Reads a world from text; path anchors the relative paths of the files it names. */
SOMOD_C_EXPORT somod_status somod_world_load_text(const char* text, size_t length,
                                                  const char* path, somod_world** world,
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

/* ---------------------------------------------------------------------------------------- */
/* Runs                                                                                      */

/** A world being run: compiled model, run state and perceiver. */
typedef struct somod_run somod_run;

/** Compiles a world (its objects, meshes, bodies, missions) and starts a run. seed 0 takes
 * the world's; perceiver NULL or "" lets the agents use the one their world names ("oracle"
 * is always available). A world with errors gives SOMOD_ERROR_INVALID_INPUT and no run; an
 * unknown perceiver SOMOD_ERROR_UNSUPPORTED. */
SOMOD_C_EXPORT somod_status somod_run_create(const somod_world* world, uint64_t seed,
                                             const char* perceiver, somod_run** run,
                                             somod_diagnostics** diagnostics);
/** Reads, compiles and starts a world file; as somod_run_create. */
SOMOD_C_EXPORT somod_status somod_run_create_file(const char* path, uint64_t seed,
                                                  const char* perceiver, somod_run** run,
                                                  somod_diagnostics** diagnostics);
/** Destroys a run (NULL is fine). */
SOMOD_C_EXPORT void somod_run_destroy(somod_run* run);
/** Advances the run by ticks (>= 1) ticks of the world's time step. */
SOMOD_C_EXPORT somod_status somod_run_step(somod_run* run, int64_t ticks);
/** Ticks done so far (-1 for NULL). */
SOMOD_C_EXPORT int64_t somod_run_tick(const somod_run* run);
/** Simulated seconds so far (-1 for NULL). */
SOMOD_C_EXPORT double somod_run_time(const somod_run* run);
/** 1 when every agent's mission has ended (completed, failed or none), 0 otherwise. */
SOMOD_C_EXPORT int somod_run_missions_ended(const somod_run* run);

/** Where a mission is. */
typedef enum somod_mission_status {
  SOMOD_MISSION_IDLE = 0, /**< no mission */
  SOMOD_MISSION_RUNNING = 1,
  SOMOD_MISSION_COMPLETED = 2,
  SOMOD_MISSION_FAILED = 3
} somod_mission_status;

/** One agent now. */
typedef struct somod_agent_state {
  const char* name;
  double x, y, z;             /**< base position, metres */
  double yaw;                 /**< radians */
  double pan, tilt, vergence; /**< head and eyes, radians */
  somod_mission_status mission_status;
  const char* mission;        /**< the mission's name; "" for none */
  int64_t task;               /**< index of the current task, -1 when none */
  const char* task_name;      /**< "" when none */
  int64_t step;               /**< index of the current step of the task */
  const char* failure;        /**< why the mission failed; "" otherwise */
  const char* instance;       /**< instance whose behaviour it runs; "" when none */
  const char* behaviour;      /**< the behaviour it runs; "" when none */
  int contact;                /**< 1 when a hand touches or holds something */
  double held_mass;           /**< kilograms */
  size_t arm_count;
  size_t percept_count;
} somod_agent_state;

/** What an arm does. */
typedef enum somod_arm_mode {
  SOMOD_ARM_IDLE = 0,
  SOMOD_ARM_RESTING = 1,
  SOMOD_ARM_REACHING = 2,
  SOMOD_ARM_HOLDING = 3
} somod_arm_mode;

/** One arm of an agent now. */
typedef struct somod_arm_state {
  somod_hand side;
  somod_arm_mode mode;
  size_t joint_count;
  const double* joints;        /**< radians */
  size_t finger_count;         /**< 16 */
  const double* fingers;       /**< radians */
  double palm[3];              /**< palm centre, world, metres */
  const char* attached_instance; /**< instance of the part that follows the hand; "" none */
  const char* attached_part;
} somod_arm_state;

/** What an agent perceives of one object. */
typedef struct somod_percept {
  const char* class_name; /**< "" when unknown */
  const char* instance;   /**< "" when it maps to none */
  const char* part;       /**< the part seen; "" for the whole object */
  int whole;
  double position[3];     /**< world, metres */
  double distance;        /**< from the eyes, metres */
  double confidence;      /**< in [0, 1] */
} somod_percept;

/** Number of agents (0 for NULL). */
SOMOD_C_EXPORT size_t somod_run_agent_count(const somod_run* run);
/** Index of the agent of that name, or -1. */
SOMOD_C_EXPORT int64_t somod_run_find_agent(const somod_run* run, const char* name);
/** Agent `index` now, or NULL. */
SOMOD_C_EXPORT const somod_agent_state* somod_run_agent(const somod_run* run, size_t index);
/** Arm `arm` of agent `agent` now, or NULL. */
SOMOD_C_EXPORT const somod_arm_state* somod_run_agent_arm(const somod_run* run, size_t agent,
                                                          size_t arm);
/** Percept `index` of agent `agent` now, or NULL. */
SOMOD_C_EXPORT const somod_percept* somod_run_agent_percept(const somod_run* run, size_t agent,
                                                            size_t index);

/** One object instance now. */
typedef struct somod_instance_state {
  const char* name;
  const char* class_name;
  const char* file;       /**< the object file */
  size_t variable_count;
  size_t action_count;
  size_t part_count;
} somod_instance_state;

/** A variable of an instance now. */
typedef struct somod_variable_state {
  const char* name;
  somod_variable_type type;
  somod_value value;
} somod_variable_state;

/** An action of an instance now. */
typedef struct somod_action_state {
  const char* name;
  double value;  /**< metres or radians */
  int playing;   /**< 1 while a command drives it */
} somod_action_state;

/** A part of an instance now. */
typedef struct somod_part_pose {
  const char* name;
  double translation[3]; /**< world, metres */
  double rotation[9];    /**< world, row-major 3 x 3 */
  double rpy[3];         /**< the same rotation as roll, pitch, yaw, radians */
} somod_part_pose;

/** Number of object instances (0 for NULL). */
SOMOD_C_EXPORT size_t somod_run_instance_count(const somod_run* run);
/** Index of the instance of that name, or -1. */
SOMOD_C_EXPORT int64_t somod_run_find_instance(const somod_run* run, const char* name);
/** Instance `index` now, or NULL. */
SOMOD_C_EXPORT const somod_instance_state* somod_run_instance(const somod_run* run, size_t index);
/** Variable `index` of instance `instance` now, or NULL. */
SOMOD_C_EXPORT const somod_variable_state* somod_run_instance_variable(const somod_run* run,
                                                                       size_t instance,
                                                                       size_t index);
/** Action `index` of instance `instance` now, or NULL. */
SOMOD_C_EXPORT const somod_action_state* somod_run_instance_action(const somod_run* run,
                                                                   size_t instance, size_t index);
/** Part `index` of instance `instance` now, or NULL. */
SOMOD_C_EXPORT const somod_part_pose* somod_run_instance_part(const somod_run* run,
                                                              size_t instance, size_t index);

/** Something that happened during the last somod_run_step. */
typedef struct somod_event {
  int64_t tick;
  double time;         /**< seconds */
  const char* agent;   /**< "" for the world */
  const char* kind;    /**< e.g. "task-started", "object-found", "claim-refused" */
  const char* message;
} somod_event;

/** Number of events of the last somod_run_step (all its ticks). */
SOMOD_C_EXPORT size_t somod_run_event_count(const somod_run* run);
/** Event `index` of the last somod_run_step, or NULL. */
SOMOD_C_EXPORT const somod_event* somod_run_event(const somod_run* run, size_t index);

#ifdef __cplusplus
}
#endif

#endif /* SOMOD_SOMOD_C_H */
