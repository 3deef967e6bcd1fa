/* The C API given bad input, from C: missing and corrupt files, objects with errors, NULL
 * handles and arguments, indices out of range. Each gives a status, a last error and (for
 * files) diagnostics; none crashes.
 * Usage: c_bad_input_test SAMPLES_DIR TMP_DIR */
#include <stdlib.h>

#include "check.h"
#include "somod/somod_c.h"

static void test_missing_file(const char* tmp) {
  char path[4096];
  snprintf(path, sizeof path, "%s/does_not_exist.smobj", tmp);
  somod_object* object = (somod_object*)&path; /* must be reset to NULL */
  somod_diagnostics* diags = NULL;
  CHECK_STATUS(somod_object_load_file(path, &object, &diags), SOMOD_ERROR_IO);
  CHECK(object == NULL);
  CHECK_CONTAINS(somod_last_error(), "does_not_exist.smobj");
  CHECK(somod_diagnostics_count(diags) == 1);
  const somod_diagnostic* d = somod_diagnostics_get(diags, 0);
  CHECK(d->severity == SOMOD_SEVERITY_ERROR);
  CHECK_STR(d->code, "unreadable");
  CHECK_CONTAINS(d->formatted, "does_not_exist.smobj");
  somod_diagnostics_destroy(diags);
}

static void test_corrupt_text(void) {
  const char* text = "{\n  \"format\": \"somod-object\",\n  \"version\": 2,\n  \"parts\": [,]\n}\n";
  somod_object* object = NULL;
  somod_diagnostics* diags = NULL;
  CHECK_STATUS(somod_object_load_text(text, strlen(text), "corrupt.smobj", &object, &diags),
               SOMOD_ERROR_INVALID_INPUT);
  CHECK(object == NULL);
  CHECK(somod_diagnostics_count(diags) >= 1);
  const somod_diagnostic* d = somod_diagnostics_get(diags, 0);
  CHECK_STR(d->code, "syntax");
  CHECK_STR(d->file, "corrupt.smobj");
  CHECK(d->line == 4);
  CHECK(d->column > 0);
  somod_diagnostics_destroy(diags);

  /* Bytes that are not UTF-8, and a buffer cut in the middle of the text. */
  const char bad[] = {'{', '"', (char)0xff, '"', ':', '1', '}'};
  CHECK_STATUS(somod_object_load_text(bad, sizeof bad, NULL, &object, NULL),
               SOMOD_ERROR_INVALID_INPUT);
  CHECK(object == NULL);
  CHECK_STATUS(somod_object_load_text(text, 20, NULL, &object, NULL), SOMOD_ERROR_INVALID_INPUT);
  CHECK(object == NULL);
  CHECK_STATUS(somod_object_load_text("", 0, NULL, &object, NULL), SOMOD_ERROR_INVALID_INPUT);
}

/* An object with a member of the wrong type: the member is skipped, the object still
 * comes back (for tools that show broken files) with SOMOD_ERROR_INVALID_INPUT. */
static void test_object_with_member_errors(void) {
  const char* text =
      "{\"format\": \"somod-object\", \"version\": 2,\n"
      " \"description\": {\"name\": \"T\", \"class\": \"t\"},\n"
      " \"parts\": [{\"name\": \"body\", \"mass\": \"heavy\",\n"
      "   \"geometry\": {\"primitive\": \"sphere\", \"radius\": 0.1}}]}\n";
  somod_object* object = NULL;
  somod_diagnostics* diags = NULL;
  CHECK_STATUS(somod_object_load_text(text, strlen(text), "t.smobj", &object, &diags),
               SOMOD_ERROR_INVALID_INPUT);
  CHECK(object != NULL);
  CHECK_CONTAINS(somod_last_error(), "t.smobj:3:");
  const somod_diagnostic* d = somod_diagnostics_get(diags, 0);
  CHECK(d != NULL && strcmp(d->code, "wrong-type") == 0);
  CHECK(d != NULL && strcmp(d->pointer, "/parts/0/mass") == 0);
  CHECK(somod_object_count(object, SOMOD_FEATURE_PARTS) == 1);
  somod_diagnostics_destroy(diags);
  somod_object_destroy(object);
}

/* An object that reads but does not validate: a misspelt position in a behaviour. */
static void test_invalid_object(const char* samples) {
  char path[4096];
  snprintf(path, sizeof path, "%s/objects/box.smobj", samples);
  FILE* f = fopen(path, "rb");
  CHECK(f != NULL);
  if (f == NULL) return;
  static char text[1 << 16];
  const size_t n = fread(text, 1, sizeof text - 1, f);
  fclose(f);
  text[n] = '\0';
  char* at = strstr(text, "\"position\": \"front\"");
  CHECK(at != NULL);
  if (at == NULL) return;
  memcpy(at, "\"position\": \"frunt\"", strlen("\"position\": \"frunt\""));
  somod_object* object = NULL;
  somod_diagnostics* diags = NULL;
  CHECK_STATUS(somod_object_load_text(text, n, path, &object, &diags), SOMOD_OK);
  somod_diagnostics_destroy(diags);
  CHECK_STATUS(somod_object_validate(object, &diags), SOMOD_ERROR_INVALID_INPUT);
  CHECK_CONTAINS(somod_last_error(), "frunt");
  CHECK(somod_diagnostics_count_severity(diags, SOMOD_SEVERITY_ERROR) == 1);
  const somod_diagnostic* d = NULL;
  for (size_t i = 0; i < somod_diagnostics_count(diags); ++i)
    if (somod_diagnostics_get(diags, i)->severity == SOMOD_SEVERITY_ERROR)
      d = somod_diagnostics_get(diags, i);
  CHECK(d != NULL);
  if (d != NULL) {
    CHECK_STR(d->code, "unknown-reference");
    CHECK_STR(d->pointer, "/behaviours/0/instructions/0/position");
    CHECK_CONTAINS(d->suggestion, "front");
    CHECK(d->line > 0);
  }
  somod_diagnostics_destroy(diags);
  somod_object_destroy(object);
}

static void test_null_handles(void) {
  somod_object* object = NULL;
  CHECK_STATUS(somod_object_load_file(NULL, &object, NULL), SOMOD_ERROR_NULL_ARGUMENT);
  CHECK_CONTAINS(somod_last_error(), "path is NULL");
  CHECK_STATUS(somod_object_load_file("x.smobj", NULL, NULL), SOMOD_ERROR_NULL_ARGUMENT);
  CHECK_STATUS(somod_object_load_text(NULL, 3, NULL, &object, NULL), SOMOD_ERROR_NULL_ARGUMENT);
  CHECK_STATUS(somod_object_validate(NULL, NULL), SOMOD_ERROR_NULL_ARGUMENT);
  CHECK_STATUS(somod_object_save(NULL, "x.smobj", NULL), SOMOD_ERROR_NULL_ARGUMENT);
  CHECK_STATUS(somod_object_write_text(NULL, NULL, NULL), SOMOD_ERROR_NULL_ARGUMENT);
  CHECK(somod_object_count(NULL, SOMOD_FEATURE_PARTS) == 0);
  CHECK_CONTAINS(somod_last_error(), "object is NULL");
  CHECK(somod_object_find(NULL, SOMOD_FEATURE_PARTS, "body") == -1);
  CHECK(somod_object_description(NULL) == NULL);
  CHECK(somod_object_part(NULL, 0) == NULL);
  CHECK(somod_object_instruction(NULL, 0, 0) == NULL);
  CHECK(somod_object_command_parameter(NULL, 0, 0) == NULL);
  CHECK(somod_object_file_version(NULL) == 0);
  CHECK(somod_diagnostics_count(NULL) == 0);
  CHECK(somod_diagnostics_get(NULL, 0) == NULL);
  CHECK(somod_world_name(NULL) == NULL);
  CHECK(somod_world_agent_at(NULL, 0) == NULL);
  CHECK(somod_run_agent(NULL, 0) == NULL);
  CHECK(somod_run_tick(NULL) == -1);
  CHECK_STATUS(somod_run_step(NULL, 1), SOMOD_ERROR_NULL_ARGUMENT);
  CHECK_STATUS(somod_run_create(NULL, 0, NULL, NULL, NULL), SOMOD_ERROR_NULL_ARGUMENT);
  CHECK(somod_run_find_instance(NULL, "cone") == -1);
  /* Destroying NULL is allowed. */
  somod_object_destroy(NULL);
  somod_world_destroy(NULL);
  somod_run_destroy(NULL);
  somod_diagnostics_destroy(NULL);
  somod_free(NULL);
}

static void test_out_of_range(const char* samples) {
  char path[4096];
  snprintf(path, sizeof path, "%s/objects/box.smobj", samples);
  somod_object* box = NULL;
  CHECK_STATUS(somod_object_load_file(path, &box, NULL), SOMOD_OK);
  CHECK(somod_object_part(box, 1) == NULL);
  CHECK_CONTAINS(somod_last_error(), "part index 1 is out of range (1 in all)");
  CHECK(somod_object_instruction(box, 7, 0) == NULL);
  CHECK(somod_object_instruction(box, 0, 99) == NULL);
  CHECK(somod_object_command(box, 0) == NULL);
  CHECK(somod_object_count(box, (somod_feature)42) == 0);
  CHECK_CONTAINS(somod_last_error(), "unknown feature class");
  CHECK(somod_object_find(box, SOMOD_FEATURE_PARTS, NULL) == -1);
  /* A success clears the last error. */
  CHECK(somod_object_part(box, 0) != NULL);
  CHECK_STR(somod_last_error(), "");
  somod_object_destroy(box);
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: %s SAMPLES_DIR TMP_DIR\n", argv[0]);
    return 2;
  }
  test_missing_file(argv[2]);
  test_corrupt_text();
  test_object_with_member_errors();
  test_invalid_object(argv[1]);
  test_null_handles();
  test_out_of_range(argv[1]);
  CHECK_STR(somod_status_name(SOMOD_ERROR_IO), "SOMOD_ERROR_IO");
  if (check_failures > 0)
    fprintf(stderr, "%d check(s) failed\n", check_failures);
  else
    printf("c_bad_input_test: all checks passed\n");
  return check_failures > 0 ? 1 : 0;
}
