/* fairway report: the static HTML report of a project (docs/report.md). */
#ifndef FAIRWAY_CLI_REPORT_CMDS_H
#define FAIRWAY_CLI_REPORT_CMDS_H

int cmd_report(int argc, char **argv);

#endif
