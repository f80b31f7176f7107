/* The page sources web/index.html, web/report.css, web/report.js, web/whatif.js and wasm/api.js,
 * embedded at build time by tools/embed.sh (the Makefile generates
 * $(BUILD)/gen/web_assets.c). Each is NUL-terminated; _len excludes the NUL. */
#ifndef FAIRWAY_CLI_WEB_ASSETS_H
#define FAIRWAY_CLI_WEB_ASSETS_H

#include <stddef.h>

extern const unsigned char fw_web_index_html[];
extern const size_t fw_web_index_html_len;
extern const unsigned char fw_web_report_css[];
extern const size_t fw_web_report_css_len;
extern const unsigned char fw_web_report_js[];
extern const size_t fw_web_report_js_len;
extern const unsigned char fw_web_whatif_js[];
extern const size_t fw_web_whatif_js_len;
extern const unsigned char fw_web_api_js[];
extern const size_t fw_web_api_js_len;

#endif
