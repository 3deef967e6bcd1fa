/* somod/c/object.h: smart objects in the C interface: load, validate, save, and read the
 * eight feature classes (see somod/somod_c.h for its conventions). */
#ifndef SOMOD_C_OBJECT_H
#define SOMOD_C_OBJECT_H

#include "somod/c/common.h"

#ifdef __cplusplus
extern "C" {
#endif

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
  SOMOD_FEATURE_BEHAVIOURS = 6,
  /** Not a feature: makes the type as wide as int, so that any int a caller passes is a value
      of the type (and answered with SOMOD_ERROR_INVALID_ARGUMENT when it names no feature). */
  SOMOD_FEATURE_RANGE_ = 0x7FFFFFFF
} somod_feature;

/** Number of items of a feature class (0 for NULL or an unknown class). */
SOMOD_C_EXPORT size_t somod_object_count(const somod_object* object, somod_feature feature);
/** Index of the item of that name, or -1. */
SOMOD_C_EXPORT int64_t somod_object_find(const somod_object* object, somod_feature feature,
                                         const char* name);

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
typedef enum somod_geometry_kind {
  SOMOD_GEOMETRY_PRIMITIVE = 0,
  SOMOD_GEOMETRY_MESH = 1
} somod_geometry_kind;

/** Parts: named pieces of the object. */
typedef struct somod_part {
  const char* name;
  const char* parent; /**< "" for a root part */
  somod_geometry_kind geometry;
  const char* primitive;     /**< "box", "sphere", "cylinder", "cone", "prism"; "" for mesh */
  double size[3];            /**< box: edge lengths, metres */
  double radius;             /**< metres */
  double height;             /**< metres */
  int sides;                 /**< prism */
  const char* mesh;          /**< mesh file relative to the object file; "" for primitives */
  const char* node;          /**< node in the mesh file; "" for the whole file */
  somod_transform transform; /**< in the parent's frame */
  double mass;               /**< kilograms */
  int has_center_of_mass;    /**< 0: the part origin */
  double center_of_mass[3];  /**< metres, part frame */
  double color[3];           /**< linear RGB in [0, 1] */
  double ambient, diffuse, specular, shininess; /**< Phong */
} somod_part;

/** Actions: one degree of freedom of one part. */
typedef struct somod_action {
  const char* name;
  const char* part;
  const char* type; /**< "rotation" or "translation" */
  double axis[3];   /**< parent frame */
  double pivot[3];  /**< metres, parent frame */
  double min, max;  /**< metres or radians */
  double initial;   /**< metres or radians */
  double speed;     /**< m/s or rad/s */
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
  int has_to; /**< 1: a fixed target in `to`; 0: `to_parameter` names one */
  double to;  /**< metres or radians */
  const char* to_parameter;
  int has_speed; /**< 0: the action's speed */
  double speed;  /**< m/s or rad/s */
} somod_command_move;

/** Positions: where an agent stands. */
typedef struct somod_position {
  const char* name;
  somod_transform transform; /**< object frame (or the part's); the agent faces local +x */
  double approach[3];
  int capacity;
  const char* part; /**< "" when it moves with no part */
} somod_position;

/** Gestures: how a hand takes hold. */
typedef struct somod_gesture {
  const char* name;
  somod_hand hand;
  const char* posture;  /**< a library posture name, or "" for explicit joints */
  size_t joint_count;   /**< 16 for explicit joints, else 0 */
  const double* joints; /**< radians */
  const char* part;
  double site[3];     /**< metres, part frame */
  double approach[3]; /**< part frame */
} somod_gesture;

/** Variables: typed state with an initial value. */
typedef struct somod_variable {
  const char* name;
  somod_variable_type type;
  somod_value initial;
  int has_min, has_max; /**< int and float ranges */
  double min, max;
  size_t value_count; /**< enum: its domain */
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
  const char* text; /**< the whole "behaviour ... end" block, textual syntax */
} somod_behaviour;

/** One instruction of a behaviour. */
typedef struct somod_instruction {
  const char* op;        /**< "goto", "play", ... as in the JSON "op" */
  int agent_side;        /**< 1 for instructions that move the agent */
  const char* target;    /**< the variable, command, behaviour, position, part or gesture */
  const char* condition; /**< check, wait_until: textual syntax; "" otherwise */
  int has_timeout;
  double timeout;    /**< wait_until: seconds */
  const char* mode;  /**< set: "=", "+=" or "-=" */
  somod_value value; /**< set */
  int wait;          /**< play: 0 for nowait */
  double seconds;    /**< wait */
  somod_hand hand;
  size_t argument_count; /**< play */
  const char* const* argument_names;
  const double* argument_values; /**< unit of each parameter */
  const char* text;              /**< the instruction in the textual syntax, one line */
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

#ifdef __cplusplus
}
#endif

#endif /* SOMOD_C_OBJECT_H */
