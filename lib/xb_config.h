/* Reading a libconfig file with the one-line error every process reports
 * (DESIGN.md §7): "PATH: cannot read file" or "PATH:LINE: what". */
#ifndef XB_CONFIG_H
#define XB_CONFIG_H
#include <libconfig.h>
#include <stddef.h>

/* Initialises cfg and reads path; 0, or -1 with err set (cfg destroyed). */
int xb_config_read(config_t *cfg, const char *path, char *err, size_t errlen);
#endif
