/* Strict libconfig files: libconfig reads any setting name, so a typo
 * ("comand_timeout") would silently leave the default in force.  A loader
 * lists the settings it knows and xb_cfg_check_known rejects every other
 * one, naming the file, the line and the setting.  Host only, C11. */
#ifndef XB_CFG_H
#define XB_CFG_H
#include <libconfig.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* known: NULL-terminated paths of every allowed setting ("radio.cycle",
 * "radio.channels.[].team" — "[]" stands for any element of a list); the
 * groups and lists above a known setting need no entry of their own;
 * "robot.*" allows everything below robot.  The elements of arrays
 * ([1, 2, 3]) are not names and need no entry.  Returns 0, or -1 with
 * "FILE:LINE: unknown setting 'radio.comand_timeout'" in err. */
int xb_cfg_check_known(const config_t *cfg, const char *path, const char *const known[], char *err,
                       size_t errlen);

/* The same below one group of the file (its members' paths start at
 * prefix, e.g. "scenario"). */
int xb_cfg_check_group(const config_setting_t *group, const char *prefix, const char *path,
                       const char *const known[], char *err, size_t errlen);

/* A number setting (integer or float) of group g: 1 found, 0 absent, -1
 * present but not a number (err names file, line and setting). */
int xb_cfg_number(const config_setting_t *g, const char *name, double *out, const char *path, char *err,
                  size_t errlen);

#ifdef __cplusplus
}
#endif
#endif
