/* somod/c/run.h: runs in the C interface: compile a world, step it, read agent and object
 * state. */
#ifndef SOMOD_C_RUN_H
#define SOMOD_C_RUN_H

#include "somod/c/common.h"
#include "somod/c/world.h"

#ifdef __cplusplus
extern "C" {
#endif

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
  const char* mission;   /**< the mission's name; "" for none */
  int64_t task;          /**< index of the current task, -1 when none */
  const char* task_name; /**< "" when none */
  int64_t step;          /**< index of the current step of the task */
  const char* failure;   /**< why the mission failed; "" otherwise */
  const char* instance;  /**< instance whose behaviour it runs; "" when none */
  const char* behaviour; /**< the behaviour it runs; "" when none */
  int contact;           /**< 1 when a hand touches or holds something */
  double held_mass;      /**< kilograms */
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
  const double* joints;          /**< radians */
  size_t finger_count;           /**< 16 */
  const double* fingers;         /**< radians */
  double palm[3];                /**< palm centre, world, metres */
  const char* attached_instance; /**< instance of the part that follows the hand; "" none */
  const char* attached_part;
} somod_arm_state;

/** What an agent perceives of one object. */
typedef struct somod_percept {
  const char* class_name; /**< "" when unknown */
  const char* instance;   /**< "" when it maps to none */
  const char* part;       /**< the part seen; "" for the whole object */
  int whole;
  double position[3]; /**< world, metres */
  double distance;    /**< from the eyes, metres */
  double confidence;  /**< in [0, 1] */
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
  const char* file; /**< the object file */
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
  double value; /**< metres or radians */
  int playing;  /**< 1 while a command drives it */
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
SOMOD_C_EXPORT const somod_part_pose* somod_run_instance_part(const somod_run* run, size_t instance,
                                                              size_t index);

/** Something that happened during the last somod_run_step. */
typedef struct somod_event {
  int64_t tick;
  double time;       /**< seconds */
  const char* agent; /**< "" for the world */
  const char* kind;  /**< e.g. "task-started", "object-found", "claim-refused" */
  const char* message;
} somod_event;

/** Number of events of the last somod_run_step (all its ticks). */
SOMOD_C_EXPORT size_t somod_run_event_count(const somod_run* run);
/** Event `index` of the last somod_run_step, or NULL. */
SOMOD_C_EXPORT const somod_event* somod_run_event(const somod_run* run, size_t index);

#ifdef __cplusplus
}
#endif

#endif /* SOMOD_C_RUN_H */
