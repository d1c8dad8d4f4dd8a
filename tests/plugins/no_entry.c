/* A shared object without the animat_plugin_register entry point. */
int not_the_entry_point(void) {
  return 1;
}
