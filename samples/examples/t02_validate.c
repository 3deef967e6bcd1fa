/* t02: validate object files from C, with the C API, and print what is wrong the way a
 * compiler does (file:line:col: error: message). Exits 1 when a file has errors.
 *
 *   t02_validate samples/objects/box.smobj samples/objects/door.smobj
 *
 * Links somod::c (or: cc t02_validate.c $(pkg-config --cflags --libs somod-c)). */
#include <stdio.h>

#include "somod/somod_c.h"

static int validate(const char* path) {
  somod_object* object = NULL;
  somod_diagnostics* found = NULL;
  /* An object that reads but has errors still comes back, so its problems can be listed. */
  somod_status status = somod_object_load_file(path, &object, &found);
  if (status == SOMOD_OK) {
    somod_diagnostics_destroy(found);
    status = somod_object_validate(object, &found);
  }
  for (size_t i = 0; i < somod_diagnostics_count(found); ++i)
    fprintf(stderr, "%s\n", somod_diagnostics_get(found, i)->formatted);
  if (status == SOMOD_OK)
    printf("%s: valid (%zu parts, %zu behaviours)\n", path,
           somod_object_count(object, SOMOD_FEATURE_PARTS),
           somod_object_count(object, SOMOD_FEATURE_BEHAVIOURS));
  else
    printf("%s: %s\n", path, somod_status_name(status));
  somod_diagnostics_destroy(found);
  somod_object_destroy(object);
  return status == SOMOD_OK ? 0 : 1;
}

int main(int argc, char** argv) {
  int failed = 0;
  if (argc < 2) {
    fprintf(stderr, "usage: t02_validate FILE.smobj...\n");
    return 2;
  }
  for (int i = 1; i < argc; ++i) failed |= validate(argv[i]);
  return failed;
}
