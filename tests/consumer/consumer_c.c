/* Downstream use of the C API: load and validate a sample object, run a world. */
#include <stdio.h>

#include "somod/somod_c.h"

int main(int argc, char** argv) {
  char path[4096];
  somod_object* object = NULL;
  somod_run* run = NULL;
  if (argc != 2) {
    fprintf(stderr, "usage: consumer_c SAMPLES_DIR\n");
    return 2;
  }
  snprintf(path, sizeof path, "%s/objects/lift.smobj", argv[1]);
  if (somod_object_load_file(path, &object, NULL) != SOMOD_OK ||
      somod_object_validate(object, NULL) != SOMOD_OK) {
    fprintf(stderr, "%s\n", somod_last_error());
    return 1;
  }
  printf("consumer_c: %s has %zu behaviours\n", somod_object_description(object)->name,
         somod_object_count(object, SOMOD_FEATURE_BEHAVIOURS));
  somod_object_destroy(object);
  snprintf(path, sizeof path, "%s/worlds/door.world.json", argv[1]);
  if (somod_run_create_file(path, 0, NULL, &run, NULL) != SOMOD_OK) {
    fprintf(stderr, "%s\n", somod_last_error());
    return 1;
  }
  while (!somod_run_missions_ended(run) && somod_run_tick(run) < 20000) somod_run_step(run, 10);
  printf("consumer_c: mission status %d after %lld ticks\n",
         (int)somod_run_agent(run, 0)->mission_status, (long long)somod_run_tick(run));
  const int ok = somod_run_agent(run, 0)->mission_status == SOMOD_MISSION_COMPLETED;
  somod_run_destroy(run);
  return ok ? 0 : 1;
}
