/* Private to core/guidelines.c and core/guideline_tables.c. */
#ifndef FAIRWAY_GUIDELINES_INTERNAL_H
#define FAIRWAY_GUIDELINES_INTERNAL_H

#include "fairway/guidelines.h"

/* Number of default tables (checked against the data at compile time). */
#define FW_GL_NTABLES 28

extern const fw_gl_table_info fw_gl_default_tables[FW_GL_NTABLES];

#endif
