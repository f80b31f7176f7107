/* The report page (docs/report.md): escaping for HTML, <script> and inline JSON, the figures of the charts, and
 * the template web/index.html (embedded by tools/embed.sh) filled in. */
#include "report/page.h"

#include <stdio.h>
#include <string.h>

#include "report/web_assets.h"

void page_html(cli_text *b, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '<': cli_text_str(b, "&lt;"); break;
        case '>': cli_text_str(b, "&gt;"); break;
        case '&': cli_text_str(b, "&amp;"); break;
        case '"': cli_text_str(b, "&quot;"); break;
        case '\'': cli_text_str(b, "&#39;"); break;
        default: cli_text_put(b, s, 1);
        }
    }
}

/* Text safe inside a <script> element: no "</" (so no "</script>") and no "<!--". */
static void page_script(cli_text *b, const char *s, size_t n)
{
    size_t from = 0;
    for (size_t i = 0; i + 1 < n; i++)
        if (s[i] == '<' && (s[i + 1] == '/' || s[i + 1] == '!')) {
            cli_text_put(b, s + from, i - from);
            cli_text_str(b, "<\\");
            from = i + 1;
        }
    cli_text_put(b, s + from, n - from);
}

/* Append text with every occurrence of `from` replaced by `to`. */
static void page_replace(cli_text *b, const char *text, const char *from, const char *to)
{
    size_t n = strlen(from);
    const char *s = text, *q;
    while ((q = strstr(s, from))) {
        cli_text_put(b, s, (size_t)(q - s));
        cli_text_str(b, to);
        s = q + n;
    }
    cli_text_str(b, s);
}

/* JSON safe inside a <script> element: '<' (only ever inside strings) as \u003c. */
static void page_json(cli_text *b, const char *s)
{
    const char *from = s;
    for (; *s; s++)
        if (*s == '<') {
            cli_text_put(b, from, (size_t)(s - from));
            cli_text_str(b, "\\u003c");
            from = s + 1;
        }
    cli_text_put(b, from, (size_t)(s - from));
}

void page_figure(cli_text *figs, const char *section, const char *name, const char *svg, const char *caption)
{
    cli_text_str(figs, "<figure class=\"chart\" data-section=\"");
    page_html(figs, section);
    cli_text_str(figs, "\" id=\"chart-");
    page_html(figs, name);
    cli_text_str(figs, "\">");
    /* ids are per document: the clip path of each inline chart gets its own */
    char clip[96];
    snprintf(clip, sizeof clip, "fw-plot-%s", name);
    page_replace(figs, svg, "fw-plot", clip);
    cli_text_str(figs, "<figcaption>");
    page_html(figs, caption);
    cli_text_str(figs, " <a href=\"charts/");
    page_html(figs, name);
    cli_text_str(figs, ".png\">PNG</a> <a href=\"charts/");
    page_html(figs, name);
    cli_text_str(figs, ".svg\">SVG</a></figcaption></figure>\n");
}

/* Substitute the placeholders {{NAME}} of the template. */
int page_build(cli_text *b, const char *title, const char *results_json, const cli_text *figures, const char *wasm,
               size_t wasm_n)
{
    const char *t = (const char *)fw_web_index_html;
    size_t n = fw_web_index_html_len;
    size_t i = 0;
    while (i < n) {
        const char *o = strstr(t + i, "{{");
        if (!o || (size_t)(o - t) >= n) { cli_text_put(b, t + i, n - i); break; }
        cli_text_put(b, t + i, (size_t)(o - t) - i);
        const char *c = strstr(o, "}}");
        if (!c) { cli_error("web/index.html: unterminated placeholder"); return EXIT_COMPUTE; }
        size_t k = (size_t)(c - o - 2);
        const char *name = o + 2;
        if (k == 5 && !strncmp(name, "TITLE", 5)) page_html(b, title);
        else if (k == 3 && !strncmp(name, "CSS", 3)) cli_text_put(b, (const char *)fw_web_report_css, fw_web_report_css_len);
        else if (k == 7 && !strncmp(name, "RESULTS", 7)) page_json(b, results_json);
        else if (k == 6 && !strncmp(name, "CHARTS", 6)) cli_text_put(b, figures->s ? figures->s : "", figures->n);
        else if (k == 4 && !strncmp(name, "WASM", 4)) page_script(b, wasm, wasm_n);
        else if (k == 3 && !strncmp(name, "API", 3)) page_script(b, (const char *)fw_web_api_js, fw_web_api_js_len);
        else if (k == 2 && !strncmp(name, "JS", 2)) page_script(b, (const char *)fw_web_report_js, fw_web_report_js_len);
        else if (k == 6 && !strncmp(name, "WHATIF", 6)) page_script(b, (const char *)fw_web_whatif_js, fw_web_whatif_js_len);
        else { cli_error("web/index.html: unknown placeholder {{%.*s}}", (int)k, name); return EXIT_COMPUTE; }
        i = (size_t)(c - t) + 2;
    }
    if (b->oom) { cli_error("out of memory"); return EXIT_COMPUTE; }
    return 0;
}
