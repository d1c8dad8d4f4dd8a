/* Not a plugin: a library whose constructor writes "loaded" to the file named by
   ANIMAT_TEST_LOADED_MARKER. Its marker proves that a folder was loaded, its absence that it
   was not. */
#include <stdio.h>
#include <stdlib.h>

__attribute__((constructor)) static void leave_marker(void) {
  const char* path = getenv("ANIMAT_TEST_LOADED_MARKER");
  if (!path) return;
  FILE* f = fopen(path, "w");
  if (!f) return;
  fputs("loaded\n", f);
  fclose(f);
}
