/* The C API on smart objects, from C: load, read every feature class, validate, save, and
 * to text and to files. Bad input is in c_bad_input_test.c.
 * Usage: c_objects_test SAMPLES_DIR TMP_DIR */
#include <stdlib.h>

#include "check.h"
#include "somod/c/object.h" /* on its own: the part headers stand alone */

static char path_buf[4096];

static const char* sample(const char* dir, const char* name) {
  snprintf(path_buf, sizeof path_buf, "%s/objects/%s", dir, name);
  return path_buf;
}

static void test_box(const char* samples) {
  somod_object* box = NULL;
  somod_diagnostics* diags = NULL;
  CHECK_STATUS(somod_object_load_file(sample(samples, "box.smobj"), &box, &diags), SOMOD_OK);
  CHECK(box != NULL);
  CHECK(diags != NULL);
  CHECK(somod_diagnostics_count_severity(diags, SOMOD_SEVERITY_ERROR) == 0);
  CHECK(somod_object_file_version(box) == 2);

  const somod_description* d = somod_object_description(box);
  CHECK_STR(d->name, "Box");
  CHECK_STR(d->class_name, "box");
  CHECK(d->tag_count == 2);
  CHECK_STR(d->tags[0], "primitive");
  CHECK(d->perceptible == 1);

  CHECK(somod_object_count(box, SOMOD_FEATURE_PARTS) == 1);
  const somod_part* body = somod_object_part(box, 0);
  CHECK_STR(body->name, "body");
  CHECK(body->geometry == SOMOD_GEOMETRY_PRIMITIVE);
  CHECK_STR(body->primitive, "box");
  CHECK_NEAR(body->size[2], 0.16, 1e-12);
  CHECK_NEAR(body->transform.translation[2], 0.08, 1e-12);
  CHECK_NEAR(body->mass, 0.4, 1e-12);
  CHECK_NEAR(body->color[1], 0.75, 1e-12);
  CHECK(body->has_center_of_mass == 0);

  CHECK(somod_object_find(box, SOMOD_FEATURE_POSITIONS, "front") == 0);
  CHECK(somod_object_find(box, SOMOD_FEATURE_POSITIONS, "back") == -1);
  const somod_position* front = somod_object_position(box, 0);
  CHECK(front->capacity == 1);
  CHECK_NEAR(front->transform.translation[0], -0.45, 1e-12);
  CHECK_NEAR(front->approach[0], 1.0, 1e-12);

  const somod_gesture* grasp = somod_object_gesture(box, 0);
  CHECK_STR(grasp->posture, "power_box");
  CHECK(grasp->hand == SOMOD_HAND_RIGHT);
  CHECK(grasp->joint_count == 0);
  CHECK_STR(grasp->part, "body");

  const somod_variable* held = somod_object_variable(box, 0);
  CHECK_STR(held->name, "held");
  CHECK(held->type == SOMOD_VARIABLE_BOOL);
  CHECK(held->initial.type == SOMOD_VALUE_BOOL && held->initial.boolean == 0);

  CHECK(somod_object_count(box, SOMOD_FEATURE_BEHAVIOURS) == 2);
  const somod_behaviour* b = somod_object_behaviour(box, 0);
  CHECK_STR(b->name, "grasp");
  CHECK_STR(b->precondition, "held == false");
  CHECK(b->instruction_count == 5);
  CHECK_CONTAINS(b->text, "behaviour grasp");
  CHECK_CONTAINS(b->text, "gesture grasp\n");
  const somod_instruction* go = somod_object_instruction(box, 0, 0);
  CHECK_STR(go->op, "goto");
  CHECK_STR(go->target, "front");
  CHECK(go->agent_side == 1);
  CHECK_STR(go->text, "goto front");
  const somod_instruction* set = somod_object_instruction(box, 0, 4);
  CHECK_STR(set->op, "set");
  CHECK_STR(set->mode, "=");
  CHECK(set->value.type == SOMOD_VALUE_BOOL && set->value.boolean == 1);
  CHECK(set->agent_side == 0);

  CHECK_STATUS(somod_object_validate(box, NULL), SOMOD_OK);
  somod_diagnostics_destroy(diags);
  somod_object_destroy(box);
}

static void test_commands(const char* samples) {
  somod_object* lift = NULL;
  CHECK_STATUS(somod_object_load_file(sample(samples, "lift.smobj"), &lift, NULL), SOMOD_OK);
  const int64_t go = somod_object_find(lift, SOMOD_FEATURE_COMMANDS, "go_to");
  CHECK(go >= 0);
  const somod_command* c = somod_object_command(lift, (size_t)go);
  CHECK(c->parameter_count == 1 && c->move_count == 1);
  const somod_command_parameter* p = somod_object_command_parameter(lift, (size_t)go, 0);
  CHECK_STR(p->name, "height");
  CHECK_NEAR(p->max, 3.0, 1e-12);
  const somod_command_move* m = somod_object_command_move(lift, (size_t)go, 0);
  CHECK_STR(m->action, "raise");
  CHECK(m->has_to == 0);
  CHECK_STR(m->to_parameter, "height");
  const somod_action* raise = somod_object_action(lift, 0);
  CHECK_STR(raise->type, "translation");
  CHECK(somod_object_command_move(lift, (size_t)go, 1) == NULL);
  CHECK_CONTAINS(somod_last_error(), "out of range");
  somod_object_destroy(lift);
}

static void test_round_trip(const char* samples, const char* tmp) {
  somod_object* door = NULL;
  CHECK_STATUS(somod_object_load_file(sample(samples, "door.smobj"), &door, NULL), SOMOD_OK);
  char* text = NULL;
  size_t length = 0;
  CHECK_STATUS(somod_object_write_text(door, &text, &length), SOMOD_OK);
  CHECK(text != NULL && length == strlen(text));
  somod_object* again = NULL;
  CHECK_STATUS(somod_object_load_text(text, length, "door.smobj", &again, NULL), SOMOD_OK);
  char* text2 = NULL;
  CHECK_STATUS(somod_object_write_text(again, &text2, NULL), SOMOD_OK);
  CHECK_STR(text, text2);

  char saved[4096];
  snprintf(saved, sizeof saved, "%s/door_saved.smobj", tmp);
  CHECK_STATUS(somod_object_save(again, saved, NULL), SOMOD_OK);
  somod_object* reloaded = NULL;
  CHECK_STATUS(somod_object_load_file(saved, &reloaded, NULL), SOMOD_OK);
  CHECK(somod_object_count(reloaded, SOMOD_FEATURE_PARTS) == 3);
  snprintf(saved, sizeof saved, "%s/no/such/dir/door.smobj", tmp);
  somod_diagnostics* diags = NULL;
  CHECK_STATUS(somod_object_save(again, saved, &diags), SOMOD_ERROR_IO);
  CHECK_CONTAINS(somod_last_error(), "door.smobj");
  CHECK(somod_diagnostics_count(diags) >= 1);
  CHECK_STR(somod_last_error(), ""); /* a call that succeeds clears the last error */
  somod_diagnostics_destroy(diags);
  somod_free(text);
  somod_free(text2);
  somod_object_destroy(door);
  somod_object_destroy(again);
  somod_object_destroy(reloaded);
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: %s SAMPLES_DIR TMP_DIR\n", argv[0]);
    return 2;
  }
  CHECK(somod_api_version() == SOMOD_C_API_VERSION);
  CHECK(strlen(somod_version()) > 0);
  test_box(argv[1]);
  test_commands(argv[1]);
  test_round_trip(argv[1], argv[2]);
  if (check_failures > 0)
    fprintf(stderr, "%d check(s) failed\n", check_failures);
  else
    printf("c_objects_test: all checks passed\n");
  return check_failures > 0 ? 1 : 0;
}
