/* Bounds of encoded messages for C subscribers (lcmtypes/include/lcmtypes/sepnav_wire_check.h). The sizes follow
 * the .lcm files field by field; a field added to a type is added here. */
#include "lcmtypes/sepnav_wire_check.h"

#include <stddef.h>

#define FINGERPRINT 8u
#define GNSS_MEAS_HEADER (8u + 4u + 8u + 2u + 8u)   /* utime, trial, epoch, week, tow_s; then num_obs */
#define GNSS_OBS_SIZE (1u + 2u + 8u + 8u + 4u + 1u) /* system, prn, pseudorange_m, doppler_hz, cn0_dbhz, signal */
#define TRIAL_HEADER (8u + 4u + 1u)                 /* utime, trial, event; then scenario */
#define TRIAL_MIDDLE (8u + 8u)                      /* seed, num_epochs; then num_params */

typedef struct cursor {
    const uint8_t *b;
    uint32_t len, pos;
} cursor_t;

static int skip(cursor_t *c, uint32_t n)
{
    if (n > c->len - c->pos) {
        return 0;
    }
    c->pos += n;
    return 1;
}

static int read_i16(cursor_t *c, int32_t *v)
{
    uint32_t u;
    if (2u > c->len - c->pos) {
        return 0;
    }
    u = ((uint32_t)c->b[c->pos] << 8) | c->b[c->pos + 1u];
    *v = u < 0x8000u ? (int32_t)u : (int32_t)u - 0x10000;
    c->pos += 2u;
    return 1;
}

/* An LCM string: int32 length (its NUL included), then that many bytes, the last a NUL. */
static int skip_string(cursor_t *c)
{
    uint32_t n;
    if (4u > c->len - c->pos) {
        return 0;
    }
    n = ((uint32_t)c->b[c->pos] << 24) | ((uint32_t)c->b[c->pos + 1u] << 16) | ((uint32_t)c->b[c->pos + 2u] << 8) |
        c->b[c->pos + 3u];
    c->pos += 4u;
    if (n < 1u || n > 0x7FFFFFFFu || n > c->len - c->pos || c->b[c->pos + n - 1u] != 0u) {
        return 0;
    }
    c->pos += n;
    return 1;
}

int sepnav_wire_gnss_measurements_ok(const void *buf, uint32_t len)
{
    cursor_t c;
    int32_t n;
    if (buf == NULL) {
        return 0;
    }
    c.b = (const uint8_t *)buf;
    c.len = len;
    c.pos = 0u;
    return skip(&c, FINGERPRINT + GNSS_MEAS_HEADER) && read_i16(&c, &n) && n >= 0 &&
           skip(&c, (uint32_t)n * GNSS_OBS_SIZE);
}

int sepnav_wire_trial_ok(const void *buf, uint32_t len)
{
    cursor_t c;
    int32_t n, i;
    if (buf == NULL) {
        return 0;
    }
    c.b = (const uint8_t *)buf;
    c.len = len;
    c.pos = 0u;
    if (!skip(&c, FINGERPRINT + TRIAL_HEADER) || !skip_string(&c) || !skip(&c, TRIAL_MIDDLE) || !read_i16(&c, &n) ||
        n < 0) {
        return 0;
    }
    for (i = 0; i < n; ++i) {
        if (!skip_string(&c)) {
            return 0;
        }
    }
    return skip(&c, (uint32_t)n * 8u);
}
