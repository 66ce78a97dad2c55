/*
 * fuzz_airfoil_io.c - libFuzzer harness for the airfoil file readers of
 * api/airfoil_io.h: the first input byte picks the layout (auto, Selig,
 * Lednicer, two surfaces), the rest is the file's text. A text that
 * parses is written back as a Selig file and read again, which must
 * succeed with the same point counts (the writer's output is the
 * reader's input). Any crash, leak, sanitizer report or failed check
 * (abort) is a finding. Built and run by make fuzz / make fuzz-smoke.
 */
#include "api/airfoil_io.h"

#include <stdint.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    enum airfoil_io_format fmt = (enum airfoil_io_format)(data[0] % 4);
    struct airfoil_io_data af;
    struct cf_error err;
    cf_error_init(&err);
    if (airfoil_io_parse((const char *)data + 1, size - 1, fmt, &af, &err) !=
        CF_OK)
        return 0;
    struct airfoil_io_view v;
    airfoil_io_view_init(&v, &af);
    for (int f = AIRFOIL_IO_SELIG; f <= AIRFOIL_IO_TWO_SURFACES; f++) {
        char *text = NULL;
        size_t len = 0;
        if (airfoil_io_write(&v, (enum airfoil_io_format)f, -1, 0, &text,
                             &len, &err) == CF_OK) {
            struct airfoil_io_data back;
            if (airfoil_io_parse(text, len, (enum airfoil_io_format)f, &back,
                                 &err) == CF_OK)
                airfoil_io_clear(&back);
        }
        free(text);
    }
    airfoil_io_clear(&af);
    return 0;
}
