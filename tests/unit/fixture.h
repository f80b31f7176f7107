/* Reading fixture files in the unit tests (defined in tests/unit/main.c). */
#ifndef FW_TEST_FIXTURE_H
#define FW_TEST_FIXTURE_H
#include <stddef.h>

/* The text of fixtures/REL (the folder is $FW_FIXTURES if set), NUL-terminated, length in *len;
 * free() it. A missing file fails the test when `required`, else prints a skip line and returns
 * NULL. A read error always fails the test. */
char *fw_test_read_fixture(const char *rel, size_t *len, int required);

#endif
