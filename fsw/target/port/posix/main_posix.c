/* fsw_target: the target application on a POSIX serial device.
 *   fsw_target --device /dev/pts/N [--baud 115200] [--leap-s 18] [--quiet]
 * Runs until SIGINT/SIGTERM or the link closes; prints its counters to stderr at exit. */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fsw_hal_posix.h"
#include "fsw_target/fsw_app.h"

static fsw_app_t g_app;

static int parse_long(const char *s, long lo, long hi, long *out)
{
    char *end = NULL;
    long v = strtol(s, &end, 10);
    if (end == s || *end != '\0' || v < lo || v > hi) {
        return -1;
    }
    *out = v;
    return 0;
}

static void usage(void)
{
    fprintf(stderr, "usage: fsw_target --device PATH [--baud B] [--leap-s N]\n");
}

int main(int argc, char **argv)
{
    const char *dev = NULL;
    long baud = 115200, leap = FSW_APP_DEFAULT_LEAP_S;
    int i, rc;
    char err[256];
    fsw_nav_config_t cfg;
    fsw_status_t st;
    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--device") == 0 && i + 1 < argc) {
            dev = argv[++i];
        } else if (strcmp(argv[i], "--baud") == 0 && i + 1 < argc) {
            if (parse_long(argv[++i], 1, 4000000, &baud) != 0) {
                fprintf(stderr, "fsw_target: --baud %s: not a number in 1..4000000\n", argv[i]);
                return 2;
            }
        } else if (strcmp(argv[i], "--leap-s") == 0 && i + 1 < argc) {
            if (parse_long(argv[++i], -128, 127, &leap) != 0) {
                fprintf(stderr, "fsw_target: --leap-s %s: not an integer in -128..127\n", argv[i]);
                return 2;
            }
        } else if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            usage();
            return 0;
        } else {
            fprintf(stderr, "fsw_target: unknown or incomplete option '%s'\n", argv[i]);
            usage();
            return 2;
        }
    }
    if (dev == NULL) {
        fprintf(stderr, "fsw_target: --device is required\n");
        usage();
        return 2;
    }
    if (fsw_hal_posix_open(dev, baud, err, sizeof err) != 0) {
        fprintf(stderr, "fsw_target: %s\n", err);
        return 1;
    }
    fsw_nav_config_default(&cfg);
    st = fsw_app_init(&g_app, &cfg, (int)leap);
    if (st != FSW_OK) {
        fprintf(stderr, "fsw_target: navigation init failed: %s\n", fsw_status_str(st));
        return 1;
    }
    fprintf(stderr, "fsw_target: %s at %ld baud, leap %ld s\n", dev, baud, leap);
    rc = fsw_app_run(&g_app);
    fprintf(stderr,
            "fsw_target: %s; frames %lu, epochs answered %lu; ubx rejects garbage %lu length %lu checksum %lu; "
            "dropped unknown %lu decode %lu no-time %lu eph %lu epoch %lu output %lu\n",
            rc == 0 ? "stopped" : "link closed", (unsigned long)g_app.rx.frames, (unsigned long)g_app.epochs_out,
            (unsigned long)g_app.rx.rejected[FSW_UBX_REJ_GARBAGE], (unsigned long)g_app.rx.rejected[FSW_UBX_REJ_LENGTH],
            (unsigned long)g_app.rx.rejected[FSW_UBX_REJ_CHECKSUM], (unsigned long)g_app.dropped[FSW_APP_DROP_UNKNOWN],
            (unsigned long)g_app.dropped[FSW_APP_DROP_DECODE], (unsigned long)g_app.dropped[FSW_APP_DROP_NO_TIME],
            (unsigned long)g_app.dropped[FSW_APP_DROP_EPH], (unsigned long)g_app.dropped[FSW_APP_DROP_EPOCH],
            (unsigned long)g_app.dropped[FSW_APP_DROP_OUTPUT]);
    fsw_hal_posix_close();
    return 0;
}
