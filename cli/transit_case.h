/* The case of one transit (ship, channel, sea, transit, water level, criterion, RAO source). */
#ifndef FAIRWAY_CLI_TRANSIT_CASE_H
#define FAIRWAY_CLI_TRANSIT_CASE_H

#include "case.h"

#define TC_WARN_MAX 8

typedef enum { TC_RAO_CLOSED = 0, TC_RAO_TABLE = 1 } tc_rao_kind;

typedef struct transit_case {
    const char *file;
    fw_transit_case tc;
    fw_channel_segment *segs;
    char (*seg_names)[64];
    size_t nseg;
    fw_spectrum sea;
    fw_sea_params sea_params;
    double heading_deg;        /* relative wave heading used (0 following, 180 head) */
    double alpha;
    tc_rao_kind rao_kind;
    char rao_name[32];
    char rao_file[512];
    fw_rao_table *table;       /* owned, for table sources */
    fw_rao_source *src;        /* owned */
    case_grid grid;
    double table_depth_min, table_depth_max; /* depth range of a table (INFINITY = deep only) */
    int table_has_depth;
    char warnings[TC_WARN_MAX][256];
    int nwarn;
} transit_case;

/* Parse and validate everything; prints a named error and returns an exit status on failure. */
int transit_case_load(const char *file, transit_case *c);
void transit_case_free(transit_case *c);
/* Add a warning (also printed on stderr). */
void transit_case_warn(transit_case *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Only the `rao` object of a case (source, file or files, relative to `file`) into c's rao_kind, rao_name,
 * rao_file and table (c zeroed by the caller; transit_case_free releases the table). Also used by
 * fairway simulate/optimize. */
int transit_case_parse_rao(const char *file, const cJSON *root, transit_case *c);
/* A fresh RAO source for `ship` (the closed form depends on the draft; tables do not). */
fw_rao_source *transit_case_source_for(const transit_case *c, const fw_ship *ship, fw_error *err);
/* Report a core error with its field mapped to the case's JSON path. */
int transit_case_core_error(const transit_case *c, const fw_error *err);
/* Add c's warnings to a JSON array. */
void transit_case_warnings_json(const transit_case *c, cJSON *arr);

#endif
