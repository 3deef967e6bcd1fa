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

#include "somod/c/common.h" /* status, errors, memory, diagnostics, values */
#include "somod/c/object.h" /* smart objects and their feature classes */
#include "somod/c/run.h"    /* runs of worlds: agent and object state */
#include "somod/c/world.h"  /* worlds */

#endif /* SOMOD_SOMOD_C_H */
