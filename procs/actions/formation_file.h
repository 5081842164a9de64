/* Formation files (config/formations/NAME.cfg, libconfig; docs/formations.md):
 * the structure, the virtual object (id, pivot), the base constellation
 * (a template with ids and spacing, or each member's place) and, if given,
 * each member's bond (else the structure's bonds of Tab. 4.3), plus the
 * structure parameters.  Every value is checked (type, range, finite, an
 * unknown name is an error) and the result validated (fm_validate).
 * fm_file_save writes members and bonds explicitly, so a loaded file
 * gives the same formation. */
#ifndef FORMATION_FILE_H
#define FORMATION_FILE_H
#include "formation_model.h"

int fm_file_load(const char *path, fm_formation_t *f, char *why, size_t whylen);
int fm_file_save(const char *path, const fm_formation_t *f, char *why, size_t whylen);
#endif
