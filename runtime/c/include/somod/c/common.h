/* somod/c/common.h: status codes, errors, memory, diagnostics and the small value types
 * of the C interface (see somod/somod_c.h for its conventions). */
#ifndef SOMOD_C_COMMON_H
#define SOMOD_C_COMMON_H

#include <stddef.h>
#include <stdint.h>

#include "somod/c_export.h"

/** The version of this interface; raised when something is added. */
#define SOMOD_C_API_VERSION 1

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------- */
/* Status, errors, memory                                                                    */

/** What a call did. */
typedef enum somod_status {
  SOMOD_OK = 0,                     /**< done */
  SOMOD_ERROR_NULL_ARGUMENT = 1,    /**< a required handle or pointer was NULL */
  SOMOD_ERROR_INVALID_ARGUMENT = 2, /**< an index out of range, a bad count or name */
  SOMOD_ERROR_IO = 3,               /**< a file could not be read or written */
  SOMOD_ERROR_INVALID_INPUT = 4,    /**< the input has errors: see the diagnostics */
  SOMOD_ERROR_UNSUPPORTED = 5,      /**< this build lacks what was asked (e.g. a perceiver) */
  SOMOD_ERROR_INTERNAL = 6,         /**< an unexpected failure (out of memory, a bug) */
  SOMOD_STATUS_RANGE_ = 0x7FFFFFFF  /**< not a status: makes the type as wide as int */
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
/* Values shared by objects, worlds and runs                                                 */

/** Which hand. */
typedef enum somod_hand {
  SOMOD_HAND_ANY = 0,
  SOMOD_HAND_LEFT = 1,
  SOMOD_HAND_RIGHT = 2
} somod_hand;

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

/** A variable's declared type. */
typedef enum somod_variable_type {
  SOMOD_VARIABLE_BOOL = 0,
  SOMOD_VARIABLE_INT = 1,
  SOMOD_VARIABLE_FLOAT = 2,
  SOMOD_VARIABLE_STRING = 3,
  SOMOD_VARIABLE_ENUM = 4
} somod_variable_type;

#ifdef __cplusplus
}
#endif

#endif /* SOMOD_C_COMMON_H */
