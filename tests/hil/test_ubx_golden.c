/* The UBX codecs' bytes pinned down: for each message, a few thousand pseudo-random inputs (in range and out of
 * it) are encoded and decoded, and a 64-bit FNV-1a digest of every frame, status and decoded value is compared
 * with the digest the codecs gave before they were rewritten over field tables (issue 13.3: the bytes must not
 * change). The GPS / GLONASS digests are still those of c288071 after Galileo and BeiDou (issue 16): the RAWX
 * generator's "no such system" is now 5 (3 is Galileo), which gives the old codecs the same digest as 3 did. They
 * also stay those of c288071 after FSW_MAX_CHANNELS went from 24 to 48: the generator draws at most GOLDEN_CHANNELS
 * (24) channels whatever the build holds; NAV-SAT frames of 25 to 48 have their own digest.
 * The Galileo / BeiDou messages' digests were made when they were written (issue 16); their bytes are checked
 * against the protocol description by the hand-made frames of test_hand_frames_galileo_beidou below. The digests are of wire bytes and IEEE-754 bit patterns, so they are the same on every host byte order;
 * the generator's calls are sequenced one per statement (the order of a call's arguments is the compiler's), and
 * raw results of libm (fsw_ubx_nav_pvt_to_ecef's doubles, which a target's libm may round otherwise in the last
 * bit) stay out: to_ecef is checked by its round trip in test_ubx_msgs.c.
 *
 * Build with -DGOLDEN_PRINT against a codec library to print its digests instead (how the table below was made,
 * from the codecs at c288071). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "fsw/fsw_ephemeris.h"
#include "fsw_target/fsw_ubx.h"
#include "fsw_target/fsw_ubx_msg.h"

#define SAMPLES 3000

/* ---- digest and generator */

static uint64_t g_h;

static void mix_byte(uint8_t b)
{
    g_h = (g_h ^ b) * 0x100000001b3ull;
}

static void mix_u64(uint64_t v)
{
    int i;
    for (i = 0; i < 8; ++i) {
        mix_byte((uint8_t)(v >> (8 * i)));
    }
}

static void mix_i(long v)
{
    mix_u64((uint64_t)(int64_t)v);
}

/* IEEE-754 bits; every NaN as one value (a NaN's payload after a float -> double conversion is the FPU's). */
static void mix_d(double v)
{
    uint64_t u;
    memcpy(&u, &v, sizeof u);
    mix_u64(v == v ? u : 0x7ff8000000000000ull);
}

static void mix_bytes(const uint8_t *b, size_t n)
{
    size_t i;
    mix_i((long)n);
    for (i = 0; i < n; ++i) {
        mix_byte(b[i]);
    }
}

static uint64_t g_x;

static uint32_t rnd(void)
{
    g_x ^= g_x << 13;
    g_x ^= g_x >> 7;
    g_x ^= g_x << 17;
    return (uint32_t)(g_x >> 16);
}

/* uniform in [lo, hi) */
static double uni(double lo, double hi)
{
    return lo + (hi - lo) * ((double)rnd() / 4294967296.0);
}

/* mostly inside [lo, hi), one time in 16 well outside */
static double val(double lo, double hi)
{
    return (rnd() & 15u) == 0u ? uni(lo - 3.0 * (hi - lo), hi + 3.0 * (hi - lo)) : uni(lo, hi);
}

static void start(uint64_t seed)
{
    g_h = 0xcbf29ce484222325ull;
    g_x = seed;
}

static uint8_t g_out[8192];

/* ---- messages */

static uint64_t digest_rawx(void)
{
    int s, i;
    start(1u);
    for (s = 0; s < SAMPLES; ++s) {
        fsw_epoch_t e, d;
        fsw_ubx_rawx_info_t info;
        int8_t freq[FSW_MAX_GLO_SATS + 1];
        size_t n = 0;
        fsw_ubx_status_t st;
        memset(&e, 0, sizeof e);
        for (i = 0; i <= FSW_MAX_GLO_SATS; ++i) {
            freq[i] = (int8_t)((int)(rnd() % 15u) - 7);
        }
        e.week = (int16_t)(rnd() % 4000u);
        e.tow_s = val(0.0, 604800.0);
        e.num_obs = (int16_t)(rnd() % 25u);
        for (i = 0; i < e.num_obs; ++i) {
            e.obs[i].system = (int8_t)((rnd() & 31u) == 0u ? 5 : 1 + (int)(rnd() & 1u)); /* 5: no system */
            e.obs[i].prn = (int16_t)(rnd() % 34u);
            e.obs[i].pseudorange_m = val(1.9e7, 2.6e7);
            e.obs[i].doppler_hz = val(-5000.0, 5000.0);
            e.obs[i].cn0_dbhz = (float)val(10.0, 60.0);
        }
        {
            const int with_freq = (rnd() & 7u) != 0u;
            const int8_t leap = (int8_t)(rnd() % 40u);
            st = fsw_ubx_rawx_encode(&e, with_freq ? freq : NULL, leap, g_out, sizeof g_out, &n);
        }
        mix_i(st);
        mix_bytes(g_out, n);
        if (st == FSW_UBX_OK) {
            memset(&d, 0, sizeof d);
            if ((rnd() & 3u) == 0u) {
                const uint32_t block = rnd() % 4u, byte = rnd() % 32u, bit = rnd() % 8u;
                g_out[6u + 16u + 32u * block + byte] ^= (uint8_t)(1u << bit);
            }
            st = fsw_ubx_rawx_decode(g_out + 6, (uint16_t)(n - 8u), &d, &info);
            mix_i(st);
            mix_i(info.leap_s);
            mix_i(info.rec_stat);
            mix_i(info.num_meas);
            mix_i(info.skipped);
            mix_i(d.week);
            mix_d(d.tow_s);
            mix_i(d.num_obs);
            for (i = 0; st == FSW_UBX_OK && i < d.num_obs; ++i) {
                mix_i(d.obs[i].system);
                mix_i(d.obs[i].prn);
                mix_d(d.obs[i].pseudorange_m);
                mix_d(d.obs[i].doppler_hz);
                mix_d((double)d.obs[i].cn0_dbhz);
            }
        }
    }
    return g_h;
}

static void mix_gps(const fsw_gps_ephemeris_t *g)
{
    mix_i(g->prn);
    mix_i(g->week);
    mix_d(g->toe_s);
    mix_d(g->toc_s);
    mix_d(g->sqrt_a);
    mix_d(g->e);
    mix_d(g->i0);
    mix_d(g->omega0);
    mix_d(g->omega);
    mix_d(g->m0);
    mix_d(g->delta_n);
    mix_d(g->idot);
    mix_d(g->omega_dot);
    mix_d(g->cuc);
    mix_d(g->cus);
    mix_d(g->cic);
    mix_d(g->cis);
    mix_d(g->crc);
    mix_d(g->crs);
    mix_d(g->af0);
    mix_d(g->af1);
    mix_d(g->af2);
    mix_d(g->tgd_s);
    mix_i(g->iode);
    mix_i(g->health);
    mix_d(g->ura_m);
    mix_d(g->fit_interval_s);
}

static uint64_t digest_gps_eph(void)
{
    int s;
    start(2u);
    for (s = 0; s < SAMPLES; ++s) {
        fsw_gps_ephemeris_t g, d;
        fsw_gps_time_t ref;
        size_t n = 0;
        fsw_ubx_status_t st;
        memset(&g, 0, sizeof g);
        g.prn = (int16_t)(rnd() % 34u);
        g.week = (int16_t)(rnd() % 4000u);
        g.toe_s = 16.0 * (double)(rnd() % 37800u);
        g.toe_s += (rnd() & 31u) == 0u ? 1.0 : 0.0; /* off the grid */
        g.toc_s = (rnd() & 1u) ? g.toe_s : 16.0 * (double)(rnd() % 37800u);
        g.sqrt_a = val(5000.0, 5300.0);
        g.e = val(0.0, 0.03);
        g.i0 = val(0.9, 1.0);
        g.omega0 = val(-7.0, 7.0); /* beyond +-pi: wrapped */
        g.omega = val(-7.0, 7.0);
        g.m0 = val(-7.0, 7.0);
        g.delta_n = val(-1.2e-8, 1.2e-8);
        g.idot = val(-1e-9, 1e-9);
        g.omega_dot = val(-9e-9, 0.0);
        g.cuc = val(-1e-5, 1e-5);
        g.cus = val(-1e-5, 1e-5);
        g.cic = val(-1e-6, 1e-6);
        g.cis = val(-1e-6, 1e-6);
        g.crc = val(-400.0, 400.0);
        g.crs = val(-400.0, 400.0);
        g.af0 = val(-1e-3, 1e-3);
        g.af1 = val(-3e-12, 3e-12);
        g.af2 = val(0.0, 1e-15);
        g.tgd_s = val(-5e-8, 5e-8);
        g.iode = (int16_t)(rnd() % 1100u);
        g.health = (int8_t)(rnd() % 70u);
        g.ura_m = val(0.0, 7000.0);
        g.fit_interval_s = (rnd() & 1u) ? 0.0 : 6.0 * 3600.0;
        st = fsw_ubx_mga_gps_eph_encode(&g, g_out, sizeof g_out, &n);
        mix_i(st);
        mix_bytes(g_out, n);
        if (st == FSW_UBX_OK) {
            ref.week = (int32_t)(rnd() % 4000u);
            ref.tow_s = val(0.0, 604800.0);
            memset(&d, 0, sizeof d);
            mix_i(fsw_ubx_mga_gps_eph_decode(g_out + 6, (uint16_t)(n - 8u), ref, &d));
            mix_gps(&d);
        }
    }
    return g_h;
}

static uint64_t digest_glo_eph(void)
{
    int s, k;
    start(3u);
    for (s = 0; s < SAMPLES; ++s) {
        fsw_glo_ephemeris_t g, d;
        fsw_gps_time_t ref;
        const int leap = (int)(rnd() % 20u);
        size_t n = 0;
        fsw_ubx_status_t st;
        memset(&g, 0, sizeof g);
        g.slot = (int16_t)(rnd() % 26u);
        g.freq_channel = (int8_t)((int)(rnd() % 16u) - 8);
        g.week = (int16_t)(rnd() % 4000u);
        g.tb_tow_s = 900.0 * (double)(rnd() % 672u) + (double)leap;
        g.tb_tow_s += (rnd() & 15u) == 0u ? 1.0 : 0.0; /* off the grid */
        for (k = 0; k < 3; ++k) {
            g.pos_m[k] = val(-2.6e7, 2.6e7);
            g.vel_m_s[k] = val(-4000.0, 4000.0);
            g.acc_m_s2[k] = val(-1e-4, 1e-4);
        }
        g.tau_n_s = val(-1e-3, 1e-3);
        g.gamma_n = val(-2e-9, 2e-9);
        g.health = (int8_t)(rnd() % 3u);
        st = fsw_ubx_mga_glo_eph_encode(&g, leap, g_out, sizeof g_out, &n);
        mix_i(st);
        mix_bytes(g_out, n);
        if (st == FSW_UBX_OK) {
            ref.week = (int32_t)(rnd() % 4000u);
            ref.tow_s = val(0.0, 604800.0);
            memset(&d, 0, sizeof d);
            mix_i(fsw_ubx_mga_glo_eph_decode(g_out + 6, (uint16_t)(n - 8u), ref, leap, 1e-8, &d));
            mix_i(d.slot);
            mix_i(d.freq_channel);
            mix_i(d.week);
            mix_d(d.tb_tow_s);
            for (k = 0; k < 3; ++k) {
                mix_d(d.pos_m[k]);
                mix_d(d.vel_m_s[k]);
                mix_d(d.acc_m_s2[k]);
            }
            mix_d(d.tau_n_s);
            mix_d(d.gamma_n);
            mix_d(d.tau_gps_s);
            mix_i(d.health);
        }
    }
    return g_h;
}

static uint64_t digest_time_messages(void)
{
    int s;
    start(4u);
    for (s = 0; s < SAMPLES; ++s) {
        fsw_gps_time_t t, d;
        double tau = val(-1e-6, 1e-6), tau_d = 0.0;
        uint16_t mask = 0, day;
        uint8_t mode;
        size_t n = 0;
        fsw_ubx_status_t st;
        t.week = (int32_t)(rnd() % 40000u) - 10;
        t.tow_s = val(0.0, 604800.0);
        st = fsw_ubx_mga_ini_time_encode(t, val(0.0, 70000.0), g_out, sizeof g_out, &n);
        mix_i(st);
        mix_bytes(g_out, n);
        if (st == FSW_UBX_OK) {
            memset(&d, 0, sizeof d);
            mix_i(fsw_ubx_mga_ini_time_decode(g_out + 6, (uint16_t)(n - 8u), &d));
            mix_i(d.week);
            mix_d(d.tow_s);
        }
        tau *= (rnd() & 7u) ? 1.0 : 1e4;
        day = (uint16_t)rnd();
        st = fsw_ubx_mga_glo_timeoffset_encode(tau, day, g_out, sizeof g_out, &n);
        mix_i(st);
        mix_bytes(g_out, n);
        if (st == FSW_UBX_OK) {
            mix_i(fsw_ubx_mga_glo_timeoffset_decode(g_out + 6, (uint16_t)(n - 8u), &tau_d));
            mix_d(tau_d);
        }
        mask = (uint16_t)rnd();
        mode = (uint8_t)rnd();
        st = fsw_ubx_cfg_rst_encode(mask, mode, g_out, sizeof g_out, &n);
        mix_i(st);
        mix_bytes(g_out, n);
        mix_i(fsw_ubx_cfg_rst_decode(g_out + 6, 4u, &mask));
        mix_i(mask);
    }
    return g_h;
}

/* The channels a generated output has at most. A constant of the generator, not the build's FSW_MAX_CHANNELS: the
 * digests pin the codecs' bytes, and the generator's random stream (how many channels it draws, and so every value
 * after them) must not move with the capacity. The digests of c288071 were made at FSW_MAX_CHANNELS 24; when the
 * default went to 48 (issue 16), NAV-PVT, NAV-SAT, SEPNAV-FIX and the four-system digest all moved with the
 * generator's draw rnd() % (FSW_MAX_CHANNELS + 1), none of them with a codec: with 24 here they are the same again.
 * Frames of more than 24 channels: digest_nav_sat_many_channels. */
#define GOLDEN_CHANNELS 24

/* A core output: a fix somewhere between the ground and 2000 km (often none), up to max_channels channels, a fix
 * group. */
static void random_output_n(fsw_nav_output_t *o, int max_channels)
{
    int i, k;
    const double r = 6.36e6 + uni(0.0, 2.0e6), lat = uni(-1.57, 1.57), lon = uni(-3.14, 3.14);
    memset(o, 0, sizeof *o);
    o->status = (rnd() & 3u) ? FSW_OK : FSW_E_TOO_FEW_SATS;
    o->problem = (fsw_problem_t)(rnd() % 3u);
    /* no libm in the fixture (a host's and a target's may round differently): any point near the Earth will do */
    o->pos_ecef_m[0] = r * (1.0 - lat * lat / 2.0) * (1.0 - lon * lon / 2.0);
    o->pos_ecef_m[1] = r * (1.0 - lat * lat / 2.0) * lon;
    o->pos_ecef_m[2] = r * lat;
    o->vel_valid = (int)(rnd() & 1u);
    for (k = 0; k < 3; ++k) {
        o->vel_ecef_m_s[k] = val(-8000.0, 8000.0);
    }
    o->clock_bias_m = val(-1e5, 1e5);
    o->isb_m = val(-50.0, 50.0);
    o->gdop = val(1.0, 30.0);
    o->pdop = (rnd() & 15u) ? val(1.0, 800.0) : -1.0;
    o->hdop = val(1.0, 20.0);
    o->vdop = val(1.0, 20.0);
    o->residual_rms_m = val(0.0, 20.0);
    o->iterations = (int)(rnd() % 300u) - 5;
    for (k = 0; k < FSW_MODE_COUNT; ++k) {
        o->limited_feasible[k] = (int)(rnd() & 1u);
        o->full_feasible[k] = (int)(rnd() & 1u);
    }
    o->num_channels = (int)(rnd() % ((unsigned)max_channels + 1u));
    for (i = 0; i < o->num_channels; ++i) {
        o->channels[i].system = (int8_t)(rnd() % 3u);
        o->channels[i].prn = (int16_t)(rnd() % 33u);
        o->channels[i].state = (int8_t)(rnd() % 4u);
        o->channels[i].cn0_dbhz = (float)val(0.0, 60.0);
    }
    o->num_used = (int)(rnd() % (FSW_MAX_FIX_SATS + 1u));
    o->num_sats = o->num_used;
    for (i = 0; i < o->num_used; ++i) {
        const int c = o->num_channels > 0 ? (int)(rnd() % (unsigned)o->num_channels) : 0;
        o->used_system[i] = o->channels[c].system;
        o->used_prn[i] = o->channels[c].prn;
        o->sats[i].system = o->channels[c].system;
        o->sats[i].prn = o->channels[c].prn;
        for (k = 0; k < 3; ++k) {
            o->sats[i].pos_m[k] = val(-2.7e7, 2.7e7);
        }
        o->sats[i].pr_m = val(1.9e7, 2.8e7);
    }
}

static void random_output(fsw_nav_output_t *o)
{
    random_output_n(o, GOLDEN_CHANNELS);
}

static uint64_t digest_nav_pvt(void)
{
    int s;
    start(5u);
    for (s = 0; s < SAMPLES; ++s) {
        fsw_nav_output_t o;
        fsw_ubx_nav_pvt_t m, d;
        fsw_gps_time_t t;
        size_t n = 0;
        fsw_ubx_status_t st;
        random_output(&o);
        t.week = (int32_t)(rnd() % 4000u);
        t.tow_s = val(0.0, 604800.0);
        st = fsw_ubx_nav_pvt_from_output(&o, t, (int)(rnd() % 40u), &m);
        mix_i(st);
        if (st != FSW_UBX_OK) {
            continue;
        }
        st = fsw_ubx_nav_pvt_encode(&m, g_out, sizeof g_out, &n);
        mix_i(st);
        mix_bytes(g_out, n);
        memset(&d, 0, sizeof d);
        mix_i(fsw_ubx_nav_pvt_decode(g_out + 6, (uint16_t)(n - 8u), &d));
        fsw_ubx_nav_pvt_encode(&d, g_out, sizeof g_out, &n); /* decoded fields, as wire bytes */
        mix_bytes(g_out, n);
    }
    return g_h;
}

/* NAV-SAT of one output: the direct encoder's frame, then from_output + encode + decode, every decoded field.
 * Returns the satellites decoded (-1: none). */
static int mix_nav_sat(const fsw_nav_output_t *o, fsw_gps_time_t t)
{
    static fsw_ubx_nav_sat_t m, d;
    size_t n = 0, n2 = 0;
    fsw_ubx_status_t st;
    int i;
    st = fsw_ubx_nav_sat_encode_output(o, t, g_out, sizeof g_out, &n);
    mix_i(st);
    mix_bytes(g_out, n);
    st = fsw_ubx_nav_sat_from_output(o, t, &m);
    mix_i(st);
    if (st != FSW_UBX_OK) {
        return -1;
    }
    mix_i(fsw_ubx_nav_sat_encode(&m, g_out, sizeof g_out, &n2));
    mix_bytes(g_out, n2);
    memset(&d, 0, sizeof d);
    mix_i(fsw_ubx_nav_sat_decode(g_out + 6, (uint16_t)(n2 - 8u), &d));
    mix_i(d.num_svs);
    mix_i(d.skipped);
    for (i = 0; i < d.num_svs; ++i) {
        mix_i(d.sv[i].gnss_id);
        mix_i(d.sv[i].sv_id);
        mix_i(d.sv[i].cno);
        mix_i(d.sv[i].elev_deg);
        mix_i(d.sv[i].azim_deg);
        mix_i(d.sv[i].pr_res_dm);
        mix_i((long)d.sv[i].flags);
    }
    return d.num_svs;
}

static uint64_t digest_nav_sat(void)
{
    int s;
    start(6u);
    for (s = 0; s < SAMPLES; ++s) {
        fsw_nav_output_t o;
        fsw_gps_time_t t;
        random_output(&o);
        t.week = (int32_t)(rnd() % 4000u);
        t.tow_s = val(0.0, 604800.0);
        (void)mix_nav_sat(&o, t);
    }
    return g_h;
}

static uint64_t digest_sepnav_fix(void)
{
    int s, i;
    start(7u);
    for (s = 0; s < SAMPLES; ++s) {
        fsw_nav_output_t o;
        fsw_ubx_sepnav_fix_t m, d;
        fsw_gps_time_t t;
        size_t n = 0;
        fsw_ubx_status_t st;
        random_output(&o);
        t.week = (int32_t)(rnd() % 40000u) - 10;
        t.tow_s = val(0.0, 604800.0);
        st = fsw_ubx_sepnav_fix_from_output(&o, t, &m);
        mix_i(st);
        if (st != FSW_UBX_OK) {
            continue;
        }
        st = fsw_ubx_sepnav_fix_encode(&m, g_out, sizeof g_out, &n);
        mix_i(st);
        mix_bytes(g_out, n);
        memset(&d, 0, sizeof d);
        mix_i(fsw_ubx_sepnav_fix_decode(g_out + 6, (uint16_t)(n - 8u), &d));
        mix_i((long)d.itow_ms);
        mix_i(d.week);
        mix_i(d.status);
        mix_i(d.problem);
        mix_i(d.feasible);
        mix_i(d.iterations);
        mix_i(d.num_used);
        mix_d(d.tow_s);
        mix_d(d.clock_bias_m);
        mix_d((double)d.gdop);
        mix_d((double)d.pdop);
        mix_d((double)d.residual_rms_m);
        for (i = 0; i < d.num_used; ++i) {
            mix_i(d.used_gnss[i]);
            mix_i(d.used_sv[i]);
        }
    }
    return g_h;
}

/* ---- Galileo and BeiDou (issue 16) */

static void mix_kep(const fsw_kepler_ephemeris_t *k)
{
    mix_i(k->system);
    mix_i(k->nav_type);
    mix_i(k->prn);
    mix_i(k->week);
    mix_d(k->toe_s);
    mix_d(k->toc_s);
    mix_d(k->sqrt_a);
    mix_d(k->e);
    mix_d(k->i0);
    mix_d(k->omega0);
    mix_d(k->omega);
    mix_d(k->m0);
    mix_d(k->delta_n);
    mix_d(k->idot);
    mix_d(k->omega_dot);
    mix_d(k->cuc);
    mix_d(k->cus);
    mix_d(k->cic);
    mix_d(k->cis);
    mix_d(k->crc);
    mix_d(k->crs);
    mix_d(k->af0);
    mix_d(k->af1);
    mix_d(k->af2);
    mix_d(k->tgd1_s);
    mix_d(k->tgd2_s);
    mix_i(k->iod);
    mix_i(k->iodc);
    mix_i(k->health);
    mix_d(k->accuracy_m);
}

/* A Galileo (bds 0) or BeiDou ephemeris, mostly in range. */
static void random_kep(fsw_kepler_ephemeris_t *k, int bds)
{
    const double step = bds ? 8.0 : 60.0;
    memset(k, 0, sizeof *k);
    k->system = (int8_t)((rnd() & 63u) == 0u ? FSW_SYS_GPS : (bds ? FSW_SYS_BEIDOU : FSW_SYS_GALILEO));
    k->prn = (int16_t)(rnd() % (bds ? 66u : 39u));
    k->nav_type = (int8_t)(bds ? (fsw_bds_is_geo(k->prn) ? FSW_NAV_BDS_D2 : FSW_NAV_BDS_D1) : FSW_NAV_GAL_INAV);
    k->nav_type = (int8_t)((rnd() & 31u) == 0u ? 1 + (int)(rnd() % 4u) : k->nav_type);
    k->week = (int16_t)(rnd() % 3000u);
    k->toe_s = step * (double)(rnd() % (uint32_t)(604800.0 / step));
    k->toe_s += (rnd() & 31u) == 0u ? 2.0 : 0.0; /* off the grid */
    k->toc_s = (rnd() & 1u) ? k->toe_s : step * (double)(rnd() % (uint32_t)(604800.0 / step));
    k->sqrt_a = val(5000.0, 6600.0);
    k->e = val(0.0, 0.03);
    k->i0 = val(0.0, 1.0);
    k->omega0 = val(-7.0, 7.0);
    k->omega = val(-7.0, 7.0);
    k->m0 = val(-7.0, 7.0);
    k->delta_n = val(-1.2e-8, 1.2e-8);
    k->idot = val(-1e-9, 1e-9);
    k->omega_dot = val(-9e-9, 0.0);
    k->cuc = val(-1e-5, 1e-5);
    k->cus = val(-1e-5, 1e-5);
    k->cic = val(-1e-6, 1e-6);
    k->cis = val(-1e-6, 1e-6);
    k->crc = val(-400.0, 400.0);
    k->crs = val(-400.0, 400.0);
    k->af0 = val(-1e-3, 1e-3);
    k->af1 = val(-3e-12, 3e-12);
    k->af2 = val(0.0, 1e-16);
    k->tgd1_s = val(-5e-8, 5e-8);
    k->tgd2_s = val(-5e-8, 5e-8);
    k->iod = (int16_t)(rnd() % (bds ? 40u : 1100u));
    k->iodc = (rnd() & 15u) == 0u ? (int16_t)(rnd() % 40u) : k->iod;
    k->health = (int8_t)((rnd() & 7u) == 0u ? rnd() % 9u : 0u);
    k->accuracy_m = val(-1.0, bds ? 7000.0 : 7.0);
}

static uint64_t digest_kep_eph(int bds)
{
    int s;
    start(bds ? 9u : 8u);
    for (s = 0; s < SAMPLES; ++s) {
        fsw_kepler_ephemeris_t k, d;
        fsw_gps_time_t ref;
        size_t n = 0;
        fsw_ubx_status_t st;
        random_kep(&k, bds);
        st = bds ? fsw_ubx_mga_bds_eph_encode(&k, g_out, sizeof g_out, &n)
                 : fsw_ubx_mga_gal_eph_encode(&k, g_out, sizeof g_out, &n);
        mix_i(st);
        mix_bytes(g_out, n);
        if (st == FSW_UBX_OK) {
            ref.week = (int32_t)(1300u + rnd() % 3000u);
            ref.tow_s = val(0.0, 604800.0);
            memset(&d, 0, sizeof d);
            mix_i(bds ? fsw_ubx_mga_bds_eph_decode(g_out + 6, (uint16_t)(n - 8u), ref, &d)
                      : fsw_ubx_mga_gal_eph_decode(g_out + 6, (uint16_t)(n - 8u), ref, &d));
            mix_kep(&d);
        }
    }
    return g_h;
}

static uint64_t digest_gal_eph(void)
{
    return digest_kep_eph(0);
}

static uint64_t digest_bds_eph(void)
{
    return digest_kep_eph(1);
}

static uint64_t digest_gal_timeoffset(void)
{
    int s;
    start(10u);
    for (s = 0; s < SAMPLES; ++s) {
        fsw_time_offset_t o, d;
        fsw_gps_time_t ref;
        size_t n = 0;
        fsw_ubx_status_t st;
        memset(&o, 0, sizeof o);
        o.system = (int8_t)((rnd() & 31u) == 0u ? FSW_SYS_BEIDOU : FSW_SYS_GALILEO);
        o.week = (int16_t)(rnd() % 3000u);
        o.t_ref_s = val(0.0, 604800.0);
        o.a0_s = val(-5e-8, 5e-8);
        o.a0_s *= (rnd() & 15u) ? 1.0 : 100.0; /* beyond the I2 field now and then */
        o.a1 = val(-1e-13, 1e-13);
        o.a1 *= (rnd() & 15u) ? 1.0 : 1000.0;
        st = fsw_ubx_mga_gal_timeoffset_encode(&o, g_out, sizeof g_out, &n);
        mix_i(st);
        mix_bytes(g_out, n);
        if (st == FSW_UBX_OK) {
            ref.week = (int32_t)(1024 + o.week) + (int32_t)(rnd() % 41u) - 20;
            ref.tow_s = val(0.0, 604800.0);
            memset(&d, 0, sizeof d);
            mix_i(fsw_ubx_mga_gal_timeoffset_decode(g_out + 6, (uint16_t)(n - 8u), ref, &d));
            mix_i(d.system);
            mix_i(d.week);
            mix_d(d.t_ref_s);
            mix_d(d.a0_s);
            mix_d(d.a1);
        }
    }
    return g_h;
}

/* RAWX and NAV-SAT of all four systems (and a fifth that is none). */
static uint64_t digest_four_systems(void)
{
    int s, i;
    start(11u);
    for (s = 0; s < SAMPLES; ++s) {
        fsw_epoch_t e, d;
        fsw_ubx_rawx_info_t info;
        fsw_nav_output_t o;
        fsw_gps_time_t t;
        size_t n = 0;
        fsw_ubx_status_t st;
        memset(&e, 0, sizeof e);
        e.week = (int16_t)(rnd() % 4000u);
        e.tow_s = uni(0.0, 604800.0);
        e.num_obs = (int16_t)(rnd() % 25u);
        for (i = 0; i < e.num_obs; ++i) {
            e.obs[i].system = (int8_t)((rnd() & 63u) == 0u ? 5 : 1 + (int)(rnd() % 4u));
            e.obs[i].prn = (int16_t)(rnd() % 66u);
            e.obs[i].pseudorange_m = val(1.9e7, 4.0e7);
            e.obs[i].doppler_hz = val(-5000.0, 5000.0);
            e.obs[i].cn0_dbhz = (float)val(10.0, 60.0);
        }
        st = fsw_ubx_rawx_encode(&e, NULL, 18, g_out, sizeof g_out, &n);
        mix_i(st);
        mix_bytes(g_out, n);
        if (st == FSW_UBX_OK) {
            if ((rnd() & 3u) == 0u) {
                const uint32_t block = rnd() % 4u, bit = rnd() % 8u;
                g_out[6u + 16u + 32u * block + 20u + rnd() % 3u] ^= (uint8_t)(1u << bit); /* gnssId, svId, sigId */
            }
            memset(&d, 0, sizeof d);
            st = fsw_ubx_rawx_decode(g_out + 6, (uint16_t)(n - 8u), &d, &info);
            mix_i(st);
            mix_i(info.skipped);
            mix_i(d.num_obs);
            for (i = 0; st == FSW_UBX_OK && i < d.num_obs; ++i) {
                mix_i(d.obs[i].system);
                mix_i(d.obs[i].prn);
                mix_d(d.obs[i].pseudorange_m);
            }
        }
        random_output(&o);
        for (i = 0; i < o.num_channels; ++i) {
            o.channels[i].system = (int8_t)(rnd() % 6u);
            o.channels[i].prn = (int16_t)(rnd() % 64u);
        }
        for (i = 0; i < o.num_used; ++i) {
            o.used_system[i] = (int8_t)(1 + (int)(rnd() % 4u));
            o.sats[i].system = o.used_system[i];
        }
        t.week = (int32_t)(rnd() % 4000u);
        t.tow_s = uni(0.0, 604800.0);
        st = fsw_ubx_nav_sat_encode_output(&o, t, g_out, sizeof g_out, &n);
        mix_i(st);
        mix_bytes(g_out, n);
        {
            fsw_ubx_sepnav_fix_t fx;
            st = fsw_ubx_sepnav_fix_from_output(&o, t, &fx);
            mix_i(st);
            if (st == FSW_UBX_OK && fsw_ubx_sepnav_fix_encode(&fx, g_out, sizeof g_out, &n) == FSW_UBX_OK) {
                mix_bytes(g_out, n);
            }
        }
    }
    return g_h;
}

/* NAV-SAT of more channels than the generator above draws: 25 to 48 channels of the four systems (and of none or
 * an unknown one), the receiver of the default build since issue 16 (FSW_MAX_CHANNELS 48), so the block loop runs
 * past 24 and the payload reaches 8 + 12 x 48 = 584 bytes. Its digest was made when the default went to 48; the
 * frame's layout at 48 channels is checked by hand in test_ubx_msgs.c (test_nav_sat_of_48_channels). Left out of a
 * build with fewer channels (the boards' 24), whose NAV-SAT cannot hold them. */
#define GOLDEN_MANY_CHANNELS 48
#if FSW_MAX_CHANNELS >= GOLDEN_MANY_CHANNELS
static int g_frames_beyond_24; /* decoded frames of more than GOLDEN_CHANNELS satellites: the case is exercised */

static uint64_t digest_nav_sat_many_channels(void)
{
    int s, i;
    start(12u);
    g_frames_beyond_24 = 0;
    for (s = 0; s < SAMPLES; ++s) {
        fsw_nav_output_t o;
        fsw_gps_time_t t;
        random_output_n(&o, GOLDEN_MANY_CHANNELS);
        o.num_channels = GOLDEN_CHANNELS + 1 + (int)(rnd() % (GOLDEN_MANY_CHANNELS - GOLDEN_CHANNELS));
        for (i = 0; i < o.num_channels; ++i) {
            o.channels[i].system = (int8_t)(rnd() % 6u);
            o.channels[i].prn = (int16_t)(rnd() % 64u);
            o.channels[i].state = (int8_t)(rnd() % 4u);
            o.channels[i].cn0_dbhz = (float)val(0.0, 60.0);
        }
        for (i = 0; i < o.num_used; ++i) {
            const int c = (int)(rnd() % (unsigned)o.num_channels);
            o.used_system[i] = o.channels[c].system;
            o.used_prn[i] = o.channels[c].prn;
            o.sats[i].system = o.channels[c].system;
            o.sats[i].prn = o.channels[c].prn;
        }
        t.week = (int32_t)(rnd() % 4000u);
        t.tow_s = uni(0.0, 604800.0);
        g_frames_beyond_24 += mix_nav_sat(&o, t) > GOLDEN_CHANNELS;
    }
    return g_h;
}
#endif

typedef struct golden {
    const char *name;
    uint64_t (*digest)(void);
    uint64_t expected;
} golden_t;

static const golden_t k_golden[] = {
    {"RXM-RAWX", digest_rawx, 0x2cfd8083af9a2970ull},
    {"MGA-GPS-EPH", digest_gps_eph, 0x6f26934de314a0d6ull},
    {"MGA-GLO-EPH", digest_glo_eph, 0x079df0ef942cff3eull},
    {"MGA-INI-TIME, MGA-GLO-TIMEOFFSET, CFG-RST", digest_time_messages, 0x793eda90bfa5e662ull},
    {"NAV-PVT", digest_nav_pvt, 0x07e166e9dc947252ull},
    {"NAV-SAT", digest_nav_sat, 0x5e2b601139f834efull},
    {"SEPNAV-FIX", digest_sepnav_fix, 0x7aeb76aad527600eull},
    /* issue 16 */
    {"MGA-GAL-EPH", digest_gal_eph, 0x755ef2958c65d292ull},
    {"MGA-BDS-EPH", digest_bds_eph, 0x3aa2d38ff6b40e31ull},
    {"MGA-GAL-TIMEOFFSET", digest_gal_timeoffset, 0x5a8896e3cd83c039ull},
    {"RXM-RAWX, NAV-SAT, SEPNAV-FIX of four systems", digest_four_systems, 0xa67fc936c36a7b48ull},
#if FSW_MAX_CHANNELS >= GOLDEN_MANY_CHANNELS
    {"NAV-SAT of 25 to 48 channels", digest_nav_sat_many_channels, 0x4977bfd7ca308589ull},
#endif
};

#ifdef GOLDEN_PRINT
int main(void)
{
    size_t i;
    for (i = 0; i < sizeof k_golden / sizeof k_golden[0]; ++i) {
        printf("%-46s 0x%016llxull\n", k_golden[i].name, (unsigned long long)k_golden[i].digest());
    }
    return 0;
}
#else
static void test_bytes_unchanged(void **state)
{
    size_t i;
    int bad = 0;
    (void)state;
    for (i = 0; i < sizeof k_golden / sizeof k_golden[0]; ++i) {
        const uint64_t h = k_golden[i].digest();
        if (h != k_golden[i].expected) {
            print_error("%s: digest 0x%016llx, expected 0x%016llx\n", k_golden[i].name, (unsigned long long)h,
                        (unsigned long long)k_golden[i].expected);
            bad++;
        }
    }
    assert_int_equal(bad, 0);
#if FSW_MAX_CHANNELS >= GOLDEN_MANY_CHANNELS
    print_message("NAV-SAT: %d of %d frames with more than %d satellites\n", g_frames_beyond_24, SAMPLES,
                  GOLDEN_CHANNELS);
    assert_true(g_frames_beyond_24 > SAMPLES / 4);
#endif
}

/* ---- One frame of each Galileo / BeiDou message written out by hand from the u-blox tables (UBX-18010854 R04:
 * 5.12.4.1 UBX-MGA-GAL-EPH, 5.12.4.3 UBX-MGA-GAL-TIMEOFFSET, 5.12.2.1 UBX-MGA-BDS-EPH; RXM-RAWX UBX-13003221 R25
 * 32.18.4 with the gnssId / sigId of UBX-18010854 appendix B), little-endian field by field, checksum by the 8-bit
 * Fletcher of UBX-13003221 32.4; values chosen to be whole raw integers. The same bytes were made by an independent
 * script from those tables and parsed by pyubx2 1.4.0 (same fields and scales; it shows bgdE1E5b unscaled, as the
 * table gives no scale). Encoding the values gives these bytes; decoding them gives the values. */
#define ICD_PI 3.1415926535898 /* Galileo OS SIS ICD and BDS-SIS-ICD-B1I: the GPS value */

static const uint8_t k_gal_eph_frame[84] = {
    0xB5, 0x62, 0x13, 0x02, 0x4C, 0x00,             /* sync, class 0x13, id 0x02, length 76 */
    0x01, 0x00, 0x0B, 0x00,                         /* type 1 (EPH), version 0, svId 11, reserved1 */
    0x23, 0x01,                                     /* 4 iodNav 291 */
    0xE8, 0x03,                                     /* 6 deltaN 1000 x 2^-43 sc/s */
    0x00, 0x00, 0x00, 0x10,                         /* 8 m0 2^28 x 2^-31 sc = 0.125 sc */
    0x00, 0x00, 0x00, 0x08,                         /* 12 e 2^27 x 2^-33 = 2^-6 */
    0x00, 0x00, 0x00, 0xAA,                         /* 16 sqrtA 5440 x 2^19 (x 2^-19 m^0.5) */
    0x00, 0x00, 0x00, 0xC0,                         /* 20 omega0 -2^30 x 2^-31 sc = -0.5 sc */
    0x00, 0x00, 0x00, 0x20,                         /* 24 i0 0.25 sc */
    0x00, 0x00, 0x00, 0x40,                         /* 28 omega 0.5 sc */
    0x60, 0xF0, 0xFF, 0xFF,                         /* 32 omegaDot -4000 x 2^-43 sc/s */
    0x64, 0x00, 0x38, 0xFF, 0x2C, 0x01,             /* 36 iDot 100 (2^-43 sc/s), 38 cuc -200, 40 cus 300 (2^-29) */
    0x40, 0x06, 0xC0, 0xFE,                         /* 42 crc 1600, 44 crs -320 (2^-5 m) */
    0x05, 0x00, 0xF9, 0xFF,                         /* 46 cic 5, 48 cis -7 (2^-29 rad) */
    0x80, 0x16,                                     /* 50 toe 5760 x 60 s = 345600 s */
    0x00, 0x00, 0x10, 0x00,                         /* 52 af0 2^20 x 2^-34 s */
    0x00, 0xFC, 0xFF, 0xFF,                         /* 56 af1 -2^10 x 2^-46 */
    0x00, 0x6B,                                     /* 60 af2 0, 61 sisaIndexE1E5b 107 (3.12 m) */
    0x80, 0x16,                                     /* 62 toc 5760 x 60 s */
    0xF4, 0xFF, 0x00, 0x00,                         /* 64 bgdE1E5b -12 (x 2^-32 s), 66 reserved2 */
    0x00, 0x00, 0x00, 0x00,                         /* 68 healthE1B, dataValidityE1B, healthE5b, dataValidityE5b */
    0x00, 0x00, 0x00, 0x00,                         /* 72 reserved3 */
    0x09, 0xB9};                                    /* CK_A, CK_B */

static const uint8_t k_gal_timeoffset_frame[20] = {
    0xB5, 0x62, 0x13, 0x02, 0x0C, 0x00,             /* class 0x13, id 0x02, length 12 */
    0x03, 0x00, 0x00, 0x00,                         /* type 3 (TIMEOFFSET), version 0, reserved1 */
    0x9C, 0xFF, 0x14, 0x00,                         /* 4 a0G -100 x 2^-35 s, 6 a1G 20 x 2^-51 */
    0x60, 0x3C, 0x00, 0x00,                         /* 8 t0G 96 x 3600 s, 9 wn0G 1276 mod 64 = 60, reserved2 */
    0x6F, 0x9F};

static const uint8_t k_bds_eph_frame[96] = {
    0xB5, 0x62, 0x13, 0x03, 0x58, 0x00,             /* class 0x13, id 0x03, length 88 */
    0x01, 0x00, 0x15, 0x00,                         /* type 1 (EPH), version 0, svId 21, reserved1 */
    0x00, 0x03,                                     /* 4 SatH1 0, 5 IODC (AODC) 3 */
    0x00, 0x00,                                     /* 6 a2 0 */
    0x18, 0xFC, 0xFF, 0xFF,                         /* 8 a1 -1000 x 2^-50 */
    0x00, 0x00, 0x20, 0x00,                         /* 12 a0 2^21 x 2^-33 s */
    0xBF, 0xA8, 0x00, 0x00,                         /* 16 toc 43199 x 8 s = 345592 s */
    0x23, 0x00, 0x00, 0x05,                         /* 20 TGD1 35 x 0.1 ns, 22 URAI 0, 23 IODE (AODE) 5 */
    0xBF, 0xA8, 0x00, 0x00,                         /* 24 toe 345592 s */
    0x00, 0x00, 0x14, 0xA5,                         /* 28 sqrtA 5282.5 x 2^19 */
    0x00, 0x00, 0x80, 0x00,                         /* 32 e 2^23 x 2^-33 */
    0x00, 0x00, 0x00, 0x08,                         /* 36 omega 1/16 sc */
    0xF4, 0x01, 0xCE, 0xFF,                         /* 40 Deltan 500, 42 IDOT -50 (2^-43 sc/s) */
    0x00, 0x00, 0x00, 0xE0,                         /* 44 M0 -0.25 sc */
    0x00, 0x00, 0x00, 0x60,                         /* 48 Omega0 0.75 sc */
    0x48, 0xF4, 0xFF, 0xFF,                         /* 52 OmegaDot -3000 x 2^-43 sc/s */
    0x00, 0x00, 0x00, 0x27,                         /* 56 i0 0x27000000 x 2^-31 sc */
    0xE8, 0x03, 0x00, 0x00, 0x30, 0xF8, 0xFF, 0xFF, /* 60 Cuc 1000, 64 Cus -2000 (2^-31 rad) */
    0x00, 0x19, 0x00, 0x00, 0x80, 0xFD, 0xFF, 0xFF, /* 68 Crc 6400, 72 Crs -640 (2^-6 m) */
    0x0A, 0x00, 0x00, 0x00, 0xEC, 0xFF, 0xFF, 0xFF, /* 76 Cic 10, 80 Cis -20 (2^-31 rad) */
    0x00, 0x00, 0x00, 0x00,                         /* 84 reserved2 */
    0xEB, 0xB4};

static const uint8_t k_rawx_frame[88] = {
    0xB5, 0x62, 0x02, 0x15, 0x50, 0x00,             /* class 0x02, id 0x15, length 16 + 2 x 32 */
    0x00, 0x00, 0x00, 0x00, 0x02, 0x18, 0x15, 0x41, /* 0 rcvTow R8 345600.5 */
    0xFC, 0x08, 0x12, 0x02, 0x01, 0x01, 0x00, 0x00, /* 8 week 2300, 10 leapS 18, 11 numMeas 2, recStat, version 1 */
    0x00, 0x00, 0x00, 0x58, 0xC1, 0x5E, 0x76, 0x41, /* block 0: prMes R8 23456789.5 */
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, /* cpMes 0 */
    0x00, 0x50, 0x9A, 0xC4,                         /* doMes R4 -1234.5 Hz */
    0x02, 0x07, 0x00, 0x00,                         /* gnssId 2 Galileo, svId 7, sigId 0 E1 C, freqId */
    0x00, 0x00, 0x2A, 0x05, 0x0F, 0x05, 0x01, 0x00, /* locktime, cno 42, prStdev, cpStdev, doStdev, trkStat */
    0x00, 0x00, 0x00, 0x8A, 0x79, 0xF4, 0x81, 0x41, /* block 1: prMes 37654321.25 */
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x4C, 0x41,                         /* doMes 12.75 Hz */
    0x03, 0x3B, 0x01, 0x00,                         /* gnssId 3 BeiDou, svId 59 (GEO), sigId 1 B1I D2 */
    0x00, 0x00, 0x26, 0x05, 0x0F, 0x05, 0x01, 0x00, /* cno 38 */
    0xDF, 0x34};

static fsw_kepler_ephemeris_t hand_gal(void)
{
    fsw_kepler_ephemeris_t g;
    memset(&g, 0, sizeof g);
    g.system = FSW_SYS_GALILEO;
    g.nav_type = FSW_NAV_GAL_INAV;
    g.prn = 11;
    g.week = 1276;
    g.toe_s = 345600.0;
    g.toc_s = 345600.0;
    g.iod = 291;
    g.iodc = 291;
    g.delta_n = 1000.0 * 0x1p-43 * ICD_PI;
    g.m0 = 0.125 * ICD_PI;
    g.e = 0x1p-6;
    g.sqrt_a = 5440.0;
    g.omega0 = -0.5 * ICD_PI;
    g.i0 = 0.25 * ICD_PI;
    g.omega = 0.5 * ICD_PI;
    g.omega_dot = -4000.0 * 0x1p-43 * ICD_PI;
    g.idot = 100.0 * 0x1p-43 * ICD_PI;
    g.cuc = -200.0 * 0x1p-29;
    g.cus = 300.0 * 0x1p-29;
    g.crc = 50.0;
    g.crs = -10.0;
    g.cic = 5.0 * 0x1p-29;
    g.cis = -7.0 * 0x1p-29;
    g.af0 = 0x1p-14;
    g.af1 = -0x1p-36;
    g.accuracy_m = 3.12;
    g.tgd2_s = -12.0 * 0x1p-32;
    return g;
}

static fsw_kepler_ephemeris_t hand_bds(void)
{
    fsw_kepler_ephemeris_t b;
    memset(&b, 0, sizeof b);
    b.system = FSW_SYS_BEIDOU;
    b.nav_type = FSW_NAV_BDS_D1;
    b.prn = 21;
    b.week = 944;
    b.toe_s = 345592.0;
    b.toc_s = 345592.0;
    b.iod = 5;
    b.iodc = 3;
    b.af1 = -1000.0 * 0x1p-50;
    b.af0 = 0x1p-12;
    b.tgd1_s = 35.0 * 1e-10;
    b.accuracy_m = 2.0;
    b.sqrt_a = 5282.5;
    b.e = 0x1p-10;
    b.omega = 0.0625 * ICD_PI;
    b.delta_n = 500.0 * 0x1p-43 * ICD_PI;
    b.idot = -50.0 * 0x1p-43 * ICD_PI;
    b.m0 = -0.25 * ICD_PI;
    b.omega0 = 0.75 * ICD_PI;
    b.omega_dot = -3000.0 * 0x1p-43 * ICD_PI;
    b.i0 = (double)0x27000000 * 0x1p-31 * ICD_PI;
    b.cuc = 1000.0 * 0x1p-31;
    b.cus = -2000.0 * 0x1p-31;
    b.crc = 100.0;
    b.crs = -10.0;
    b.cic = 10.0 * 0x1p-31;
    b.cis = -20.0 * 0x1p-31;
    return b;
}

static void assert_kep_equal(const fsw_kepler_ephemeris_t *a, const fsw_kepler_ephemeris_t *b)
{
    assert_int_equal(a->system, b->system);
    assert_int_equal(a->nav_type, b->nav_type);
    assert_int_equal(a->prn, b->prn);
    assert_int_equal(a->week, b->week);
    assert_int_equal(a->iod, b->iod);
    assert_int_equal(a->iodc, b->iodc);
    assert_int_equal(a->health, b->health);
    {
        const double x[] = {a->toe_s, a->toc_s, a->sqrt_a, a->e, a->i0, a->omega0, a->omega, a->m0, a->delta_n,
                            a->idot, a->omega_dot, a->cuc, a->cus, a->cic, a->cis, a->crc, a->crs, a->af0, a->af1,
                            a->af2, a->tgd1_s, a->tgd2_s, a->accuracy_m};
        const double y[] = {b->toe_s, b->toc_s, b->sqrt_a, b->e, b->i0, b->omega0, b->omega, b->m0, b->delta_n,
                            b->idot, b->omega_dot, b->cuc, b->cus, b->cic, b->cis, b->crc, b->crs, b->af0, b->af1,
                            b->af2, b->tgd1_s, b->tgd2_s, b->accuracy_m};
        size_t i;
        for (i = 0; i < sizeof x / sizeof x[0]; ++i) {
            if (!(x[i] == y[i])) {
                fail_msg("field %u: %.17g != %.17g", (unsigned)i, x[i], y[i]);
            }
        }
    }
}

static void test_hand_frames_galileo_beidou(void **state)
{
    const fsw_gps_time_t ref = {2300, 345000.0};
    fsw_kepler_ephemeris_t k, d;
    fsw_time_offset_t o, od;
    size_t n;
    (void)state;
    k = hand_gal();
    k.tgd1_s = 7e-9; /* BGD(E1,E5a): not in the message */
    assert_int_equal(fsw_ubx_mga_gal_eph_encode(&k, g_out, sizeof g_out, &n), FSW_UBX_OK);
    assert_int_equal(n, sizeof k_gal_eph_frame);
    assert_memory_equal(g_out, k_gal_eph_frame, n);
    assert_int_equal(fsw_ubx_mga_gal_eph_decode(k_gal_eph_frame + 6, 76, ref, &d), FSW_UBX_OK);
    k = hand_gal();
    assert_kep_equal(&d, &k);

    k = hand_bds();
    k.tgd2_s = 9e-9; /* TGD2: not in the message */
    assert_int_equal(fsw_ubx_mga_bds_eph_encode(&k, g_out, sizeof g_out, &n), FSW_UBX_OK);
    assert_int_equal(n, sizeof k_bds_eph_frame);
    assert_memory_equal(g_out, k_bds_eph_frame, n);
    assert_int_equal(fsw_ubx_mga_bds_eph_decode(k_bds_eph_frame + 6, 88, ref, &d), FSW_UBX_OK);
    k = hand_bds();
    assert_kep_equal(&d, &k);

    memset(&o, 0, sizeof o);
    o.system = FSW_SYS_GALILEO;
    o.week = 1276;
    o.t_ref_s = 345600.0;
    o.a0_s = -100.0 * 0x1p-35;
    o.a1 = 20.0 * 0x1p-51;
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_encode(&o, g_out, sizeof g_out, &n), FSW_UBX_OK);
    assert_int_equal(n, sizeof k_gal_timeoffset_frame);
    assert_memory_equal(g_out, k_gal_timeoffset_frame, n);
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_decode(k_gal_timeoffset_frame + 6, 12, ref, &od), FSW_UBX_OK);
    assert_int_equal(od.system, FSW_SYS_GALILEO);
    assert_int_equal(od.week, 1276);
    assert_true(od.t_ref_s == o.t_ref_s && od.a0_s == o.a0_s && od.a1 == o.a1);

    {
        fsw_epoch_t e, de;
        fsw_ubx_rawx_info_t info;
        memset(&e, 0, sizeof e);
        e.week = 2300;
        e.tow_s = 345600.5;
        e.num_obs = 2;
        e.obs[0].system = FSW_SYS_GALILEO;
        e.obs[0].prn = 7;
        e.obs[0].pseudorange_m = 23456789.5;
        e.obs[0].doppler_hz = -1234.5;
        e.obs[0].cn0_dbhz = 42.0f;
        e.obs[1].system = FSW_SYS_BEIDOU;
        e.obs[1].prn = 59;
        e.obs[1].pseudorange_m = 37654321.25;
        e.obs[1].doppler_hz = 12.75;
        e.obs[1].cn0_dbhz = 38.0f;
        assert_int_equal(fsw_ubx_rawx_encode(&e, NULL, 18, g_out, sizeof g_out, &n), FSW_UBX_OK);
        assert_int_equal(n, sizeof k_rawx_frame);
        assert_memory_equal(g_out, k_rawx_frame, n);
        assert_int_equal(fsw_ubx_rawx_decode(k_rawx_frame + 6, 80, &de, &info), FSW_UBX_OK);
        assert_int_equal(de.num_obs, 2);
        assert_int_equal(info.skipped, 0);
        assert_int_equal(de.obs[0].system, FSW_SYS_GALILEO);
        assert_int_equal(de.obs[1].system, FSW_SYS_BEIDOU);
        assert_int_equal(de.obs[1].prn, 59);
        assert_true(de.obs[1].pseudorange_m == 37654321.25 && de.obs[1].doppler_hz == 12.75);
    }
    /* and the parser takes each as one frame of its kind */
    {
        static uint8_t buf[128];
        const uint8_t *frames[3] = {k_gal_eph_frame, k_gal_timeoffset_frame, k_bds_eph_frame};
        const size_t lens[3] = {sizeof k_gal_eph_frame, sizeof k_gal_timeoffset_frame, sizeof k_bds_eph_frame};
        const fsw_ubx_msg_kind_t kinds[3] = {FSW_UBX_MSG_MGA_GAL_EPH, FSW_UBX_MSG_MGA_GAL_TIMEOFFSET,
                                             FSW_UBX_MSG_MGA_BDS_EPH};
        int i;
        for (i = 0; i < 3; ++i) {
            fsw_ubx_parser_t p;
            fsw_ubx_frame_t f;
            size_t j;
            int got = 0;
            fsw_ubx_parser_init(&p, buf, sizeof buf);
            for (j = 0; j < lens[i]; ++j) {
                if (fsw_ubx_parser_push(&p, frames[i][j], &f)) {
                    got++;
                    assert_int_equal(fsw_ubx_classify(&f), kinds[i]);
                }
            }
            assert_int_equal(got, 1);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bytes_unchanged),
        cmocka_unit_test(test_hand_frames_galileo_beidou),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
#endif
