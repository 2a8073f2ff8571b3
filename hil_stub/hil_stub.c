/* hil_stub: the receiver's serial side of the HIL loop (docs/hil.md).
 *   hil_stub [--lcm URL] [--device /dev/ttyX] [--baud 115200] [--leap-s 18] [--max-meas N] [--pty-path-file FILE]
 *            [--tap-out FILE] [--tap-in FILE] [--counters FILE] [--pil-log FILE]
 *            [--pil-json FILE] [--verbose]
 * The main loop: options, the serial side (a pseudo-terminal it creates, its path printed on stdout, or a serial
 * device in raw 8N1), LCM, then poll: LCM messages -> UBX frames (hil_lcm_in.c, hil_uplink.c) into the transmit
 * queue (hil_txq.c), paced out at the baud rate; bytes read back -> nav_solution_t and channel_status_t
 * (hil_downlink.c). On SIGINT/SIGTERM it prints its counters as one JSON object on stderr (and to --counters
 * FILE). --tap-out / --tap-in record the bytes written to / read from the serial side. */
#define _XOPEN_SOURCE 700

#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lcm/lcm.h>

#include "fsw_hal_posix.h"
#include "fsw_target/fsw_app.h"
#include "fsw_target/fsw_hal.h"
#include "hil_counters.h"
#include "hil_downlink.h"
#include "hil_lcm_in.h"
#include "hil_pending.h"
#include "hil_txq.h"
#include "hil_uplink.h"
#include "lcmtypes/sepnav_channels.h"

#define TXQ_BYTES (1u << 20) /* transmit queue: seconds of output even at 921600 baud */

typedef struct options {
    const char *url, *device, *path_file, *tap_out, *tap_in, *counters;
    long baud, leap_s, max_meas;
    int verbose;
} options_t;

static volatile sig_atomic_t g_stop = 0;

static void on_signal(int sig)
{
    (void)sig;
    g_stop = 1;
}

static void usage(void)
{
    fprintf(stderr, "usage: hil_stub [--lcm URL] [--device PATH] [--baud B] [--leap-s N] [--max-meas N] "
                    "[--pty-path-file FILE] [--tap-out FILE] [--tap-in FILE] [--counters FILE] [--pil-log FILE] "
                    "[--pil-json FILE] [--verbose]\n");
}

/* An integer option in [lo, hi]; 0 after an error message. */
static int int_option(const char *name, const char *text, long lo, long hi, const char *what, long *v)
{
    char *end = NULL;
    errno = 0;
    *v = strtol(text, &end, 10);
    if (end == text || *end != '\0' || errno != 0 || *v < lo || *v > hi) {
        fprintf(stderr, "hil_stub: %s %s: not an integer in %ld..%ld%s\n", name, text, lo, hi, what);
        return 0;
    }
    return 1;
}

/* 0 to run, 1 to exit 0 (help), 2 on a usage error. */
static int parse_options(int argc, char **argv, options_t *o, hil_pil_t *pil)
{
    int i, pil_opt;
    memset(o, 0, sizeof *o);
    o->baud = 115200;
    o->max_meas = (long)FSW_APP_MAX_MEAS;
    o->leap_s = FSW_APP_DEFAULT_LEAP_S;
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        const char **text = strcmp(a, "--lcm") == 0               ? &o->url
                            : strcmp(a, "--device") == 0          ? &o->device
                            : strcmp(a, "--pty-path-file") == 0   ? &o->path_file
                            : strcmp(a, "--tap-out") == 0         ? &o->tap_out
                            : strcmp(a, "--tap-in") == 0          ? &o->tap_in
                            : strcmp(a, "--counters") == 0        ? &o->counters
                                                                  : NULL;
        if (text != NULL && v != NULL) {
            *text = v;
            ++i;
        } else if (strcmp(a, "--baud") == 0 && v != NULL) {
            if (!int_option(a, v, 1200, 4000000, "", &o->baud)) {
                return 2;
            }
            ++i;
        } else if (strcmp(a, "--leap-s") == 0 && v != NULL) {
            if (!int_option(a, v, -128, 127, "", &o->leap_s)) {
                return 2;
            }
            ++i;
        } else if (strcmp(a, "--max-meas") == 0 && v != NULL) {
            if (!int_option(a, v, 1, (long)FSW_APP_MAX_MEAS, " (the target's RAWX capacity)", &o->max_meas)) {
                return 2;
            }
            ++i;
        } else if ((pil_opt = hil_pil_option(pil, argc, argv, &i)) != 0) {
            if (pil_opt < 0) {
                return 2;
            }
        } else if (strcmp(a, "--verbose") == 0) {
            o->verbose = 1;
        } else if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage();
            return 1;
        } else {
            fprintf(stderr, "hil_stub: unknown or incomplete option '%s'\n", a);
            usage();
            return 2;
        }
    }
    return 0;
}

static FILE *open_output(const char *path)
{
    FILE *fp = path != NULL ? fopen(path, "wb") : NULL;
    if (path != NULL && fp == NULL) {
        fprintf(stderr, "hil_stub: cannot write %s: %s\n", path, strerror(errno));
    }
    return fp;
}

/* Writes the serial path to FILE atomically (FILE.tmp, then rename), for a launcher waiting on it. */
static int write_path_file(const char *file, const char *path)
{
    char tmp[512];
    FILE *fp;
    snprintf(tmp, sizeof tmp, "%s.tmp", file);
    fp = fopen(tmp, "w");
    if (fp == NULL || fprintf(fp, "%s\n", path) < 0 || fclose(fp) != 0 || rename(tmp, file) != 0) {
        fprintf(stderr, "hil_stub: cannot write %s: %s\n", file, strerror(errno));
        return -1;
    }
    return 0;
}

/* The downlink's publish callback: channel status first, then the solution (which releases a lockstep host). */
static void publish(void *ctx, const sepnav_nav_solution_t *sol, const sepnav_channel_status_t *cs)
{
    lcm_t *lcm = ctx;
    if (cs != NULL) {
        sepnav_channel_status_t_publish(lcm, SEPNAV_CH_CHANNELS, cs);
    }
    sepnav_nav_solution_t_publish(lcm, SEPNAV_CH_NAV_SOLUTION, sol);
}

typedef struct stub {
    options_t opt;
    lcm_t *lcm;
    FILE *tap_out, *tap_in, *counters_fp; /* opened at start, so a path that cannot be written fails at once */
    hil_counters_t counters;
    hil_txq_t txq;
    hil_pending_set_t pending;
    hil_uplink_t up;
    hil_downlink_t down;
    hil_lcm_in_t in;
    hil_pil_t pil; /* the bare-metal images' reports (docs/pil.md) */
} stub_t;

/* Writes what the baud rate allows now. -1 when the serial side failed. */
static int pump(stub_t *s)
{
    const uint8_t *p;
    const size_t n = hil_txq_ready(&s->txq, fsw_hal_time_us(), &p);
    if (n == 0u) {
        return 0;
    }
    if (fsw_hal_uart_write(p, n) < 0) {
        fprintf(stderr, "hil_stub: serial write failed: %s\n", strerror(errno));
        return -1;
    }
    if (s->tap_out != NULL) {
        (void)fwrite(p, 1, n, s->tap_out);
    }
    hil_txq_consume(&s->txq, n);
    return 0;
}

static void run(stub_t *s)
{
    while (!g_stop) {
        struct pollfd pf[2];
        pf[0].fd = lcm_get_fileno(s->lcm);
        pf[0].events = POLLIN;
        pf[0].revents = 0;
        pf[1].fd = fsw_hal_posix_fd();
        pf[1].events = POLLIN;
        pf[1].revents = 0;
        if (poll(pf, 2, s->txq.len > 0u ? 1 : 20) < 0 && errno != EINTR) {
            fprintf(stderr, "hil_stub: poll: %s\n", strerror(errno));
            return;
        }
        if ((pf[0].revents & POLLIN) != 0 && lcm_handle(s->lcm) != 0) {
            fprintf(stderr, "hil_stub: lcm_handle failed\n");
            return;
        }
        if ((pf[1].revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
            uint8_t b[512];
            const long n = fsw_hal_uart_read(b, sizeof b);
            if (n > 0) {
                if (s->tap_in != NULL) {
                    (void)fwrite(b, 1, (size_t)n, s->tap_in);
                }
                hil_downlink_feed(&s->down, b, (size_t)n, fsw_hal_time_us());
            }
        }
        if (pump(s) != 0) {
            return;
        }
    }
}

static void write_counters(stub_t *s)
{
    hil_counters_write_json(stderr, &s->counters, &s->txq, &s->down.rx, &s->down.nmea, s->opt.baud,
                            (int)s->opt.max_meas);
    if (s->counters_fp != NULL) {
        hil_counters_write_json(s->counters_fp, &s->counters, &s->txq, &s->down.rx, &s->down.nmea, s->opt.baud,
                                (int)s->opt.max_meas);
        if (fclose(s->counters_fp) != 0) {
            fprintf(stderr, "hil_stub: cannot write %s: %s\n", s->opt.counters, strerror(errno));
        }
        s->counters_fp = NULL;
    }
}

int main(int argc, char **argv)
{
    static stub_t s; /* about 1 MiB with the pending table and buffers: not on the stack */
    char err[256], path[256];
    uint8_t *qbuf;
    int rc = parse_options(argc, argv, &s.opt, &s.pil);
    if (rc != 0) {
        return rc == 1 ? 0 : 2;
    }
    s.tap_out = open_output(s.opt.tap_out);
    s.tap_in = open_output(s.opt.tap_in);
    s.counters_fp = open_output(s.opt.counters);
    qbuf = malloc(TXQ_BYTES);
    if ((s.opt.tap_out != NULL && s.tap_out == NULL) || (s.opt.tap_in != NULL && s.tap_in == NULL) ||
        (s.opt.counters != NULL && s.counters_fp == NULL) || qbuf == NULL) {
        return 1;
    }
    if (s.opt.device != NULL) {
        if (fsw_hal_posix_open(s.opt.device, s.opt.baud, err, sizeof err) != 0) {
            fprintf(stderr, "hil_stub: %s\n", err);
            return 1;
        }
        snprintf(path, sizeof path, "%s", s.opt.device);
    } else if (fsw_hal_posix_open_pty(path, sizeof path, err, sizeof err) != 0) {
        fprintf(stderr, "hil_stub: %s\n", err);
        return 1;
    }
    {
        /* the HAL installed SIGINT/SIGTERM handlers for its own flag; ours too */
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sigaction(SIGINT, &sa, NULL);
        sigaction(SIGTERM, &sa, NULL);
    }
    printf("%s\n", path);
    fflush(stdout);
    if (s.opt.path_file != NULL && write_path_file(s.opt.path_file, path) != 0) {
        return 1;
    }
    s.lcm = lcm_create(s.opt.url);
    if (s.lcm == NULL) {
        fprintf(stderr, "hil_stub: cannot open LCM '%s'\n", s.opt.url ? s.opt.url : "(default)");
        return 1;
    }
    hil_txq_init(&s.txq, qbuf, TXQ_BYTES, (double)s.opt.baud / 10.0 /* 8N1: start + 8 data + stop bits */,
                 fsw_hal_time_us());
    hil_pending_clear(&s.pending);
    hil_uplink_init(&s.up, (int)s.opt.leap_s, (int)s.opt.max_meas, &s.txq, &s.pending, &s.counters);
    s.up.verbose = s.opt.verbose;
    hil_downlink_init(&s.down, &s.pending, &s.counters, publish, s.lcm);
    s.down.verbose = s.opt.verbose;
    s.down.pil = &s.pil;
    if (hil_lcm_in_subscribe(&s.in, s.lcm, &s.up, &s.counters, fsw_hal_time_us) != 0) {
        fprintf(stderr, "hil_stub: cannot subscribe on LCM\n");
        return 1;
    }
    fprintf(stderr, "hil_stub: serial %s at %ld baud (%.0f bytes/s), leap %ld s, LCM %s\n", path, s.opt.baud,
            s.txq.bytes_per_s, s.opt.leap_s, s.opt.url ? s.opt.url : "(default)");
    run(&s);
    write_counters(&s);
    hil_pil_finish(&s.pil, stderr);
    hil_lcm_in_unsubscribe(&s.in, s.lcm);
    lcm_destroy(s.lcm);
    if (s.tap_out != NULL) {
        (void)fclose(s.tap_out);
    }
    if (s.tap_in != NULL) {
        (void)fclose(s.tap_in);
    }
    fsw_hal_posix_close();
    free(qbuf);
    return 0;
}
