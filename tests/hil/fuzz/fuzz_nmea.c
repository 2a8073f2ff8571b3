/* Fuzz target: arbitrary bytes through the NMEA sentence reader and parser, and the input itself parsed as a
 * sentence body; written sentences from the parsed fields must fit, and a GSV that parses must be written back to
 * the same sentence (write, read, parse: identical fields). libFuzzer entry point (see fuzz_ubx.c). */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "fsw_target/fsw_nmea.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int gsv_same(const fsw_nmea_gsv_t *a, const fsw_nmea_gsv_t *b)
{
    unsigned i;
    int same = a->talker[0] == b->talker[0] && a->talker[1] == b->talker[1] && a->total == b->total &&
               a->num == b->num && a->in_view == b->in_view && a->n == b->n;
    for (i = 0; same && i < a->n; ++i) {
        same = a->sat[i].id == b->sat[i].id && a->sat[i].elev_deg == b->sat[i].elev_deg &&
               a->sat[i].azim_deg == b->sat[i].azim_deg && a->sat[i].snr_dbhz == b->sat[i].snr_dbhz;
    }
    return same;
}

static void gsv_round_trip(const char *body)
{
    fsw_nmea_gsv_t g, h;
    char out[FSW_NMEA_MAX_LEN + 1];
    fsw_nmea_reader_t r;
    const char *b = NULL;
    size_t i, n;
    int got = 0;
    if (fsw_nmea_parse_gsv(body, &g) != FSW_NMEA_GSV) {
        return;
    }
    n = fsw_nmea_write_gsv(&g, out, sizeof out);
    if (n == 0u || n > FSW_NMEA_MAX_LEN) {
        __builtin_trap(); /* a GSV the parser accepts is one the writer can write */
    }
    fsw_nmea_reader_init(&r);
    for (i = 0; i < n; ++i) {
        got += fsw_nmea_reader_push(&r, out[i], &b);
    }
    if (got != 1 || fsw_nmea_parse_gsv(b, &h) != FSW_NMEA_GSV || !gsv_same(&g, &h)) {
        __builtin_trap();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static char body[512];
    fsw_nmea_reader_t r;
    fsw_nmea_fix_t f;
    size_t i, n = size < sizeof body - 1 ? size : sizeof body - 1;
    memset(&f, 0, sizeof f);
    fsw_nmea_reader_init(&r);
    for (i = 0; i < size; ++i) {
        const char *s;
        if (fsw_nmea_reader_push(&r, (char)data[i], &s)) {
            if (strlen(s) > FSW_NMEA_MAX_LEN) {
                __builtin_trap();
            }
            (void)fsw_nmea_parse(s, &f);
            gsv_round_trip(s);
        }
    }
    if (n > 0) {
        memcpy(body, data, n);
    }
    body[n] = '\0';
    (void)fsw_nmea_parse(body, &f);
    gsv_round_trip(body);
    /* whatever was parsed can be written again (or is refused), never overflowing */
    {
        char out[FSW_NMEA_MAX_LEN + 1];
        size_t k = fsw_nmea_write_gga(&f, out, sizeof out);
        if (k > FSW_NMEA_MAX_LEN) {
            __builtin_trap();
        }
        k = fsw_nmea_write_rmc(&f, out, sizeof out);
        if (k > FSW_NMEA_MAX_LEN) {
            __builtin_trap();
        }
        k = fsw_nmea_write_gsa(&f, out, sizeof out);
        if (k > FSW_NMEA_MAX_LEN) {
            __builtin_trap();
        }
    }
    return 0;
}
