/* The ship and the channel of a case (docs/formats.md, "Transit case"): one reader for every command
 * that reads them (ukc, motion, policy, chart, report, simulate, optimize). */
#ifndef FAIRWAY_CLI_SHIP_CHANNEL_H
#define FAIRWAY_CLI_SHIP_CHANNEL_H

#include "util.h"

/* Room for a segment name: up to 63 characters are kept, a longer name is cut there. */
#define CASE_SEG_NAME_MAX 64

typedef struct case_channel {
    fw_channel_segment *segs;          /* n segments (owned) */
    char (*names)[CASE_SEG_NAME_MAX];  /* n names (owned); segs[i].name points here when the case names it */
    size_t n;
} case_channel;

/* root.ship into *s (fw_ship_init defaults, then validated). A non-NULL tonnes_per_cm also accepts the
 * optional field ship.tonnes_per_cm (> 0; left unchanged when absent), which only the simulation uses.
 * 0, or an exit status with the message printed. */
int case_parse_ship(const char *file, const cJSON *root, fw_ship *s, double *tonnes_per_cm);

/* root.channel.segments (1..1000 objects: name, length_m, depth_below_datum_m, bottom_width_m, side_slope,
 * trench_height_m, kind) into *ch, each validated. 0, or an exit status with the message printed (then
 * *ch is left empty). Free with case_channel_free. */
int case_parse_channel(const char *file, const cJSON *root, case_channel *ch);
void case_channel_free(case_channel *ch);

#endif
