/* The C API on worlds and runs, from C: load a world, run the paper's grasp experiment to
 * the end and read agent and object state; runs that cannot start.
 * Usage: c_runs_test SAMPLES_DIR TMP_DIR */
#include <stdlib.h>

#include "check.h"
#include "somod/c/run.h" /* on its own: brings world.h and common.h */

static char path_buf[4096];

static const char* world_path(const char* dir, const char* name) {
  snprintf(path_buf, sizeof path_buf, "%s/worlds/%s", dir, name);
  return path_buf;
}

static void test_world(const char* samples) {
  somod_world* world = NULL;
  CHECK_STATUS(somod_world_load_file(world_path(samples, "grasp.world.json"), &world, NULL),
               SOMOD_OK);
  CHECK_STR(somod_world_name(world), "grasp");
  CHECK_NEAR(somod_world_time_step(world), 0.02, 1e-12);
  CHECK(somod_world_object_count(world) == 4);
  const somod_world_object* cone = somod_world_object_at(world, 1);
  CHECK_STR(cone->name, "cone");
  CHECK_STR(cone->file, "../objects/cone.smobj");
  CHECK_NEAR(cone->pose.translation[2], 1.0, 1e-12);
  CHECK(somod_world_agent_count(world) == 1);
  const somod_world_agent* ana = somod_world_agent_at(world, 0);
  CHECK_STR(ana->name, "ana");
  CHECK_STR(ana->body, "\"humanoid\"");
  CHECK_STR(ana->perceiver, "retina");
  CHECK(somod_world_agent_at(world, 1) == NULL);
  char* text = NULL;
  CHECK_STATUS(somod_world_write_text(world, &text, NULL), SOMOD_OK);
  CHECK_CONTAINS(text, "\"somod-world\"");
  somod_free(text);
  somod_world_destroy(world);
}

static void test_grasp_run(const char* samples) {
  somod_world* world = NULL;
  CHECK_STATUS(somod_world_load_file(world_path(samples, "grasp.world.json"), &world, NULL),
               SOMOD_OK);
  somod_run* run = NULL;
  somod_diagnostics* diags = NULL;
  CHECK_STATUS(somod_run_create(world, 0, NULL, &run, &diags), SOMOD_OK);
  somod_diagnostics_destroy(diags);
  somod_world_destroy(world); /* the run does not need the world any more */
  if (run == NULL) return;
  CHECK(somod_run_tick(run) == 0);
  CHECK(somod_run_agent_count(run) == 1);
  const int64_t cone = somod_run_find_instance(run, "cone");
  CHECK(cone >= 0);
  CHECK(somod_run_find_instance(run, "pyramid") == -1);
  const somod_instance_state* info = somod_run_instance(run, (size_t)cone);
  CHECK_STR(info->class_name, "cone");
  CHECK(info->variable_count == 1);
  const somod_part_pose* start = somod_run_instance_part(run, (size_t)cone, 0);
  const double start_z = start->translation[2];
  CHECK(start->rotation[0] > 0.99); /* unrotated */

  int held_seen = 0, events = 0;
  while (!somod_run_missions_ended(run) && somod_run_tick(run) < 20000) {
    CHECK_STATUS(somod_run_step(run, 10), SOMOD_OK);
    events += (int)somod_run_event_count(run);
    const somod_variable_state* held = somod_run_instance_variable(run, (size_t)cone, 0);
    if (held->value.type == SOMOD_VALUE_BOOL && held->value.boolean) held_seen = 1;
    const somod_agent_state* a = somod_run_agent(run, 0);
    if (held_seen && a->held_mass > 0.0) {
      CHECK(a->contact == 1);
      const somod_arm_state* right = NULL;
      for (size_t k = 0; k < a->arm_count; ++k) {
        const somod_arm_state* arm = somod_run_agent_arm(run, 0, k);
        if (arm->side == SOMOD_HAND_RIGHT) right = arm;
      }
      CHECK(right != NULL && right->joint_count > 0 && right->finger_count == 16);
    }
  }
  CHECK(held_seen);
  CHECK(events > 0);
  const somod_agent_state* ana = somod_run_agent(run, 0);
  CHECK_STR(ana->name, "ana");
  CHECK(ana->mission_status == SOMOD_MISSION_COMPLETED);
  CHECK_STR(ana->mission, "grasp_primitives");
  CHECK_STR(ana->failure, "");
  CHECK_NEAR(ana->x, -1.0, 0.1); /* the last task walks home */
  CHECK(somod_run_time(run) > 1.0);
  /* The cone was grasped, lifted and put down again: it is no longer where it stood. */
  const somod_part_pose* end = somod_run_instance_part(run, (size_t)cone, 0);
  CHECK_STR(end->name, "body");
  CHECK(end->translation[2] > 0.0 && fabs(end->translation[2] - start_z) < 0.5);
  CHECK(somod_run_instance_part(run, (size_t)cone, 1) == NULL);
  CHECK(somod_run_agent(run, 1) == NULL);
  CHECK_CONTAINS(somod_last_error(), "agent index 1");
  CHECK_STATUS(somod_run_step(run, 0), SOMOD_ERROR_INVALID_ARGUMENT);
  somod_run_destroy(run);
}

static void test_door_state(const char* samples) {
  somod_run* run = NULL;
  CHECK_STATUS(
      somod_run_create_file(world_path(samples, "door.world.json"), 7, "oracle", &run, NULL),
      SOMOD_OK);
  if (run == NULL) return;
  const int64_t door = somod_run_find_instance(run, "door");
  double widest = 0.0;
  int open_seen = 0;
  while (!somod_run_missions_ended(run) && somod_run_tick(run) < 20000) {
    somod_run_step(run, 5);
    const somod_action_state* swing = somod_run_instance_action(run, (size_t)door, 0);
    if (swing->value > widest) widest = swing->value;
    const somod_variable_state* state = somod_run_instance_variable(run, (size_t)door, 0);
    CHECK(state->type == SOMOD_VARIABLE_ENUM && state->value.type == SOMOD_VALUE_STRING);
    if (strcmp(state->value.string, "open") == 0) open_seen = 1;
  }
  CHECK(open_seen);
  CHECK_NEAR(widest, 1.570796, 1e-3);
  CHECK(somod_run_agent(run, 0)->mission_status == SOMOD_MISSION_COMPLETED);
  somod_run_destroy(run);
}

static void test_runs_that_cannot_start(const char* samples, const char* tmp) {
  /* A world naming an object file that does not exist. */
  const char* text =
      "{\"format\": \"somod-world\", \"version\": 1, \"objects\": [{\"name\": \"ghost\", "
      "\"file\": \"../objects/ghost.smobj\"}]}";
  somod_world* world = NULL;
  CHECK_STATUS(somod_world_load_text(text, strlen(text), world_path(samples, "ghost.world.json"),
                                     &world, NULL),
               SOMOD_OK);
  somod_run* run = (somod_run*)&text;
  somod_diagnostics* diags = NULL;
  CHECK_STATUS(somod_run_create(world, 0, NULL, &run, &diags), SOMOD_ERROR_INVALID_INPUT);
  CHECK(run == NULL);
  CHECK_CONTAINS(somod_last_error(), "cannot run");
  CHECK_CONTAINS(somod_last_error(), "ghost.smobj");
  CHECK(somod_diagnostics_count_severity(diags, SOMOD_SEVERITY_ERROR) >= 1);
  somod_diagnostics_destroy(diags);
  /* Stepping the run that was not made is a NULL handle, not a crash. */
  CHECK_STATUS(somod_run_step(run, 1), SOMOD_ERROR_NULL_ARGUMENT);
  somod_world_destroy(world);

  /* A perceiver this build does not have. */
  CHECK_STATUS(
      somod_run_create_file(world_path(samples, "grasp.world.json"), 0, "sonar", &run, &diags),
      SOMOD_ERROR_UNSUPPORTED);
  CHECK(run == NULL);
  CHECK_CONTAINS(somod_last_error(), "'sonar'");
  somod_diagnostics_destroy(diags);

  /* A world file that does not exist. */
  char missing[4096];
  snprintf(missing, sizeof missing, "%s/nowhere.world.json", tmp);
  CHECK_STATUS(somod_run_create_file(missing, 0, NULL, &run, NULL), SOMOD_ERROR_IO);
  CHECK(run == NULL);
  CHECK_CONTAINS(somod_last_error(), "nowhere.world.json");
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: %s SAMPLES_DIR TMP_DIR\n", argv[0]);
    return 2;
  }
  test_world(argv[1]);
  test_grasp_run(argv[1]);
  test_door_state(argv[1]);
  test_runs_that_cannot_start(argv[1], argv[2]);
  if (check_failures > 0)
    fprintf(stderr, "%d check(s) failed\n", check_failures);
  else
    printf("c_runs_test: all checks passed\n");
  return check_failures > 0 ? 1 : 0;
}
