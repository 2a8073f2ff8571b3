/* Channel state machines and continuity over scripted visibility schedules with exactly known transition and
 * feasibility epochs. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <math.h>
#include <cmocka.h>

#include "fsw/fsw_continuity.h"
#include "fsw/fsw_tracking.h"

#define LAMBDA (299792458.0 / 1575.42e6)

typedef struct script {
    fsw_channel_t ch[FSW_MAX_CHANNELS];
    fsw_tracking_config_t cfg;
    fsw_obs_t obs[FSW_MAX_OBS];
    uint8_t valid[FSW_MAX_OBS];
    int n;
    int16_t ch_obs[FSW_MAX_CHANNELS];
    uint32_t rej[FSW_REJ_COUNT];
    double t_prev;
    int started;
} script_t;

static void script_init(script_t *s, int acq_epochs, int lose_epochs)
{
    *s = (script_t){0};
    s->cfg.acq_cn0_dbhz = 33.0;
    s->cfg.trk_cn0_dbhz = 26.0;
    s->cfg.acq_epochs = acq_epochs;
    s->cfg.lose_epochs = lose_epochs;
    s->cfg.channels = FSW_MAX_CHANNELS;
    s->cfg.max_gap_s = 10.0;
    s->cfg.pr_jump_m = 300.0;
    s->cfg.max_doppler_rate_hz_s = 200.0;
    s->cfg.doppler_jump_hz = 50.0;
}

/* Satellite prn with a smooth pseudorange (range rate 500 m/s) at time t. */
static void script_add(script_t *s, int system, int prn, float cn0, double t)
{
    fsw_obs_t *o = &s->obs[s->n];
    o->system = (int8_t)system;
    o->signal = FSW_SIG_PRIMARY;
    o->prn = (int16_t)prn;
    o->pseudorange_m = 2.2e7 + 1000.0 * prn + 500.0 * t;
    o->doppler_hz = -500.0 / LAMBDA;
    o->cn0_dbhz = cn0;
    s->valid[s->n] = 1;
    s->n++;
}

static void script_step(script_t *s, double t)
{
    const fsw_gps_time_t now = {2300, 1000.0 + t};
    const double dt = s->started ? t - s->t_prev : 0.0;
    fsw_tracking_update(s->ch, &s->cfg, now, dt, s->obs, s->valid, s->n, s->ch_obs, s->rej);
    s->t_prev = t;
    s->started = 1;
    s->n = 0;
}

static const fsw_channel_t *find(const script_t *s, int system, int prn)
{
    for (int c = 0; c < FSW_MAX_CHANNELS; ++c) {
        if (s->ch[c].state != FSW_CH_IDLE && s->ch[c].system == system && s->ch[c].prn == prn) {
            return &s->ch[c];
        }
    }
    return NULL;
}

/* A satellite whose signal changes (B1I to B1C) is a new signal: its channel loses lock and the new one acquires
 * afresh, so lock time never spans two signals; the continuity check of a B1C channel uses L1's wavelength. */
static void test_a_change_of_signal_is_a_new_signal(void **state)
{
    (void)state;
    script_t s;
    script_init(&s, 1, 1);
    for (int k = 0; k < 5; ++k) {
        script_add(&s, FSW_SYS_BEIDOU, 30, 40.0f, (double)k);
        s.obs[s.n - 1].signal = FSW_SIG_B1C; /* script_add's Doppler is on 1575.42 MHz: B1C's carrier */
        script_step(&s, (double)k);
    }
    const fsw_channel_t *c = find(&s, FSW_SYS_BEIDOU, 30);
    assert_non_null(c);
    assert_int_equal(c->state, FSW_CH_TRACKING);
    assert_int_equal(c->signal, FSW_SIG_B1C);
    assert_true(fabs(fsw_channel_lock_time(c, (fsw_gps_time_t){2300, 1004.0}) - 4.0) < 1e-9);
    assert_int_equal(s.rej[FSW_REJ_OBS_CONTINUITY], 0);
    script_add(&s, FSW_SYS_BEIDOU, 30, 40.0f, 5.0); /* the same satellite on B1I */
    script_step(&s, 5.0);
    c = NULL;
    for (int k = 0; k < FSW_MAX_CHANNELS; ++k) {
        if (s.ch[k].state == FSW_CH_TRACKING && s.ch[k].prn == 30) {
            c = &s.ch[k];
        }
    }
    assert_non_null(c);
    assert_int_equal(c->signal, FSW_SIG_PRIMARY);
    assert_true(fsw_channel_lock_time(c, (fsw_gps_time_t){2300, 1005.0}) == 0.0);
}

static void test_channel_acquires_after_k_epochs_and_loses_after_m_below(void **state)
{
    (void)state;
    script_t s;
    script_init(&s, 3, 2);
    /* C/N0 per epoch: 30 (below acquisition), 35, 35, 35 (third above: TRACKING), 28 (hysteresis: still
     * tracking between 26 and 33), 25, 40 (one below resets), 25, 25 (second consecutive below: LOST), absent. */
    const float cn0[] = {30, 35, 35, 35, 28, 25, 40, 25, 25};
    const int expect[] = {-1, FSW_CH_ACQUIRING, FSW_CH_ACQUIRING, FSW_CH_TRACKING, FSW_CH_TRACKING, FSW_CH_TRACKING,
                          FSW_CH_TRACKING, FSW_CH_TRACKING, FSW_CH_LOST};
    for (int k = 0; k < 9; ++k) {
        script_add(&s, 1, 5, cn0[k], k);
        script_step(&s, k);
        const fsw_channel_t *c = find(&s, 1, 5);
        if (expect[k] < 0) {
            assert_null(c); /* below the acquisition threshold: no channel spent */
        } else {
            assert_non_null(c);
            assert_int_equal(c->state, expect[k]);
        }
    }
    const fsw_gps_time_t t8 = {2300, 1008.0};
    assert_true(fsw_channel_lock_time(find(&s, 1, 5), t8) == 0.0);
    /* LOST with the signal back above the threshold re-acquires (k = 3 epochs again), lock restarts. */
    for (int k = 9; k < 12; ++k) {
        script_add(&s, 1, 5, 40.0f, k);
        script_step(&s, k);
    }
    const fsw_channel_t *c = find(&s, 1, 5);
    assert_int_equal(c->state, FSW_CH_TRACKING);
    const fsw_gps_time_t t11 = {2300, 1011.0}, t15 = {2300, 1015.0};
    assert_true(fsw_channel_lock_time(c, t11) == 0.0);
    assert_true(fsw_channel_lock_time(c, t15) == 4.0);
    /* Signal gone: TRACKING -> LOST, then LOST -> IDLE. */
    script_step(&s, 12);
    assert_int_equal(find(&s, 1, 5)->state, FSW_CH_LOST);
    script_step(&s, 13);
    assert_null(find(&s, 1, 5));
}

static void test_continuity_feasibility_times_follow_the_schedule(void **state)
{
    (void)state;
    /* A, B, C, D visible from t = 0, E from t = 10; D missing at t = 50 only; epochs every second, k = m = 1.
     * Hot (30 s): A-D qualify at 30 -> limited and full at 30. Warm (90 s): A, B, C at 90 (limited), E at 100
     * (full; D restarted at 51, reaches 90 s at 141, E is the fourth). Cold (180 s): limited at 180, full at 190. */
    script_t s;
    script_init(&s, 1, 1);
    const double thr[3] = {30.0, 90.0, 180.0};
    uint8_t usable[FSW_MAX_CHANNELS];
    for (int c = 0; c < FSW_MAX_CHANNELS; ++c) {
        usable[c] = 1;
    }
    int first_limited[3] = {-1, -1, -1}, first_full[3] = {-1, -1, -1};
    int full_hot_lost_at = -1;
    for (int t = 0; t <= 200; ++t) {
        for (int p = 1; p <= 5; ++p) {
            if ((p == 4 && t == 50) || (p == 5 && t < 10)) {
                continue;
            }
            script_add(&s, 1, p, 45.0f, t);
        }
        script_step(&s, t);
        const fsw_gps_time_t now = {2300, 1000.0 + t};
        fsw_feasibility_t f;
        fsw_continuity_evaluate(s.ch, usable, thr, now, &f);
        for (int m = 0; m < 3; ++m) {
            if (f.limited[m] && first_limited[m] < 0) {
                first_limited[m] = t;
            }
            if (f.full[m] && first_full[m] < 0) {
                first_full[m] = t;
            }
        }
        if (t == 50) {
            /* D left every group at once; the hot group is A, B, C, E (E at 40 s). */
            assert_int_equal(f.group_size[0], 4);
            full_hot_lost_at = f.full[1] ? -1 : t;
        }
    }
    assert_int_equal(first_limited[0], 30);
    assert_int_equal(first_full[0], 30);
    assert_int_equal(first_limited[1], 90);
    assert_int_equal(first_full[1], 100);
    assert_int_equal(first_limited[2], 180);
    assert_int_equal(first_full[2], 190);
    assert_int_equal(full_hot_lost_at, 50);
}

static void test_continuity_select_orders_by_cn0_and_caps(void **state)
{
    (void)state;
    script_t s;
    script_init(&s, 1, 1);
    for (int t = 0; t <= 30; ++t) {
        for (int p = 1; p <= 8; ++p) {
            script_add(&s, p % 2 ? 1 : 2, p, (float)(30 + p), t);
        }
        script_step(&s, t);
    }
    uint8_t usable[FSW_MAX_CHANNELS] = {0};
    for (int c = 0; c < FSW_MAX_CHANNELS; ++c) {
        usable[c] = 1;
    }
    const fsw_channel_t *c3 = find(&s, 1, 3);
    usable[c3 - s.ch] = 0; /* no ephemeris for PRN 3: not a member */
    int16_t idx[FSW_MAX_CHANNELS];
    const fsw_gps_time_t now = {2300, 1030.0};
    const int n = fsw_continuity_select(s.ch, usable, 30.0, now, 4, idx);
    assert_int_equal(n, 4);
    assert_int_equal(s.ch[idx[0]].prn, 8);
    assert_int_equal(s.ch[idx[1]].prn, 7);
    assert_int_equal(s.ch[idx[2]].prn, 6);
    assert_int_equal(s.ch[idx[3]].prn, 5);
    /* Three of the signals (31, 32, 33 dB-Hz) are below 33.0 except PRN 3 at 33: PRN 1 and 2 never acquired. */
    assert_null(find(&s, 1, 1));
    assert_true(fsw_continuity_select(s.ch, usable, 31.0, now, 24, idx) == 0);
}

static void test_pseudorange_or_doppler_jump_drops_lock(void **state)
{
    (void)state;
    script_t s;
    script_init(&s, 1, 1);
    for (int t = 0; t < 5; ++t) {
        script_add(&s, 1, 9, 45.0f, t);
        script_add(&s, 2, 3, 45.0f, t);
        script_step(&s, t);
    }
    assert_int_equal(find(&s, 1, 9)->state, FSW_CH_TRACKING);
    script_add(&s, 1, 9, 45.0f, 5);
    s.obs[0].pseudorange_m += 1000.0; /* 1 km step: not what 500 m/s allows */
    script_add(&s, 2, 3, 45.0f, 5);
    s.obs[1].doppler_hz += 5000.0; /* 5 kHz in one second */
    script_step(&s, 5);
    assert_int_equal(find(&s, 1, 9)->state, FSW_CH_LOST);
    assert_int_equal(find(&s, 2, 3)->state, FSW_CH_LOST);
    assert_int_equal(s.rej[FSW_REJ_OBS_CONTINUITY], 2);
    assert_int_equal(s.ch_obs[find(&s, 1, 9) - s.ch], -1);
    /* A step of 200 m (inside the 300 m tolerance) keeps lock. */
    for (int t = 6; t < 9; ++t) {
        script_add(&s, 1, 9, 45.0f, t);
        script_step(&s, t);
    }
    script_add(&s, 1, 9, 45.0f, 9);
    s.obs[0].pseudorange_m += 200.0;
    script_step(&s, 9);
    assert_int_equal(find(&s, 1, 9)->state, FSW_CH_TRACKING);
}

static void test_gap_between_epochs_breaks_every_lock(void **state)
{
    (void)state;
    script_t s;
    script_init(&s, 1, 1);
    for (int t = 0; t < 40; ++t) {
        script_add(&s, 1, 1, 45.0f, t);
        script_step(&s, t);
    }
    const fsw_gps_time_t t39 = {2300, 1039.0};
    assert_true(fsw_channel_lock_time(find(&s, 1, 1), t39) == 39.0);
    script_add(&s, 1, 1, 45.0f, 55.0); /* 16 s gap > 10 s */
    script_step(&s, 55.0);
    const fsw_gps_time_t t55 = {2300, 1055.0};
    assert_int_equal(find(&s, 1, 1)->state, FSW_CH_TRACKING);
    assert_true(fsw_channel_lock_time(find(&s, 1, 1), t55) == 0.0);
}

/* n_ch channels configured (tracking.channels), n_ch + 6 signals offered: PRN p at 30 + p/2 dB-Hz (one system: the
 * tracking does not check PRNs, fsw_obs_check does). PRN 6..n_ch + 6 reach the 33 dB-Hz acquisition threshold
 * (n_ch + 1 signals); the n_ch strongest, PRN 7..n_ch + 6, get the channels, PRN 6 none, and every channel from n_ch
 * on stays IDLE. Then no preemption of TRACKING channels, and a LOST one goes to a new strong signal. */
static void allocation_at_capacity(int n_ch)
{
    script_t s;
    script_init(&s, 3, 1); /* acquisition takes 3 epochs so ACQUIRING channels exist to be preempted */
    s.cfg.channels = n_ch;
    const int n_sig = n_ch + 6;
    assert_true(n_sig + 1 <= FSW_MAX_OBS);
    for (int p = 1; p <= n_sig; ++p) {
        script_add(&s, 1, p, (float)(30.0 + 0.5 * p), 0);
    }
    script_step(&s, 0);
    for (int p = 1; p <= 6; ++p) {
        assert_null(find(&s, 1, p));
    }
    for (int p = 7; p <= n_sig; ++p) {
        assert_non_null(find(&s, 1, p));
    }
    for (int c = 0; c < FSW_MAX_CHANNELS; ++c) {
        assert_int_equal(s.ch[c].state == FSW_CH_IDLE, c >= n_ch);
        if (c >= n_ch) {
            assert_int_equal(s.ch_obs[c], -1);
        }
    }
    for (int t = 1; t <= 2; ++t) {
        for (int p = 1; p <= n_sig; ++p) {
            script_add(&s, 1, p, (float)(30.0 + 0.5 * p), t);
        }
        script_step(&s, t);
    }
    assert_int_equal(find(&s, 1, 7)->state, FSW_CH_TRACKING);
    /* A new strong GLONASS signal: every channel is TRACKING, nothing is preempted. */
    for (int p = 1; p <= n_sig; ++p) {
        script_add(&s, 1, p, (float)(30.0 + 0.5 * p), 3);
    }
    script_add(&s, 2, 1, 50.0f, 3);
    script_step(&s, 3);
    assert_null(find(&s, 2, 1));
    /* PRN 7 fades below the tracking threshold: its channel is LOST, hence the weakest non-tracking one, and
     * the GLONASS signal takes it in the same epoch. */
    for (int p = 1; p <= n_sig; ++p) {
        script_add(&s, 1, p, p == 7 ? 20.0f : (float)(30.0 + 0.5 * p), 4);
    }
    script_add(&s, 2, 1, 50.0f, 4);
    script_step(&s, 4);
    assert_null(find(&s, 1, 7));
    assert_non_null(find(&s, 2, 1));
    if (n_ch >= 2) {
        assert_int_equal(find(&s, 1, 8)->state, FSW_CH_TRACKING);
    }
    for (int c = n_ch; c < FSW_MAX_CHANNELS; ++c) {
        assert_int_equal(s.ch[c].state, FSW_CH_IDLE);
    }
}

static void test_allocation_gives_channels_to_strongest_and_never_preempts_tracking(void **state)
{
    (void)state;
    allocation_at_capacity(FSW_MAX_CHANNELS); /* the compile-time capacity, the default of tracking.channels */
}

/* A receiver configured with fewer channels than the build holds: 24 (the GPS + GLONASS receiver of the paper, the
 * boards' FSW_MAX_CHANNELS), and a single channel. */
static void test_allocation_uses_only_the_configured_channels(void **state)
{
    (void)state;
    allocation_at_capacity(FSW_MAX_CHANNELS >= 24 ? 24 : FSW_MAX_CHANNELS / 2);
    allocation_at_capacity(1);
}

/* Fewer channels configured while channels beyond them are busy (a direct caller; fsw_nav_init clears them): those
 * are cleared to IDLE at the next update. A value outside 1..FSW_MAX_CHANNELS (which the validator refuses) is
 * clamped to 0..FSW_MAX_CHANNELS, never indexing past the channels. */
static void test_channels_beyond_the_configured_count_are_cleared(void **state)
{
    (void)state;
    script_t s;
    script_init(&s, 1, 1);
    for (int t = 0; t <= 1; ++t) {
        for (int p = 1; p <= 10; ++p) {
            script_add(&s, 1, p, 40.0f + (float)p, t);
        }
        script_step(&s, t);
    }
    for (int p = 1; p <= 10; ++p) {
        assert_int_equal(find(&s, 1, p)->state, FSW_CH_TRACKING);
    }
    s.cfg.channels = 4;
    for (int p = 1; p <= 10; ++p) {
        script_add(&s, 1, p, 40.0f + (float)p, 2);
    }
    script_step(&s, 2);
    int busy = 0;
    for (int c = 0; c < FSW_MAX_CHANNELS; ++c) {
        busy += s.ch[c].state != FSW_CH_IDLE;
        if (c >= 4) {
            assert_int_equal(s.ch[c].state, FSW_CH_IDLE);
            assert_int_equal(s.ch_obs[c], -1);
        }
    }
    assert_int_equal(busy, 4);
    /* the first four kept their locks (channels are not re-sorted) */
    for (int c = 0; c < 4; ++c) {
        assert_int_equal(s.ch[c].state, FSW_CH_TRACKING);
        assert_true(s.ch_obs[c] >= 0);
    }
    s.cfg.channels = 0;
    for (int p = 1; p <= 10; ++p) {
        script_add(&s, 1, p, 40.0f + (float)p, 3);
    }
    script_step(&s, 3);
    for (int c = 0; c < FSW_MAX_CHANNELS; ++c) {
        assert_int_equal(s.ch[c].state, FSW_CH_IDLE);
    }
    s.cfg.channels = FSW_MAX_CHANNELS + 5;
    for (int p = 1; p <= FSW_MAX_CHANNELS + 3 && p < FSW_MAX_OBS; ++p) {
        script_add(&s, 1, p, 40.0f, 4);
    }
    script_step(&s, 4);
    for (int c = 0; c < FSW_MAX_CHANNELS; ++c) {
        assert_int_equal(s.ch[c].state, FSW_CH_TRACKING);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_channel_acquires_after_k_epochs_and_loses_after_m_below),
        cmocka_unit_test(test_a_change_of_signal_is_a_new_signal),
        cmocka_unit_test(test_continuity_feasibility_times_follow_the_schedule),
        cmocka_unit_test(test_continuity_select_orders_by_cn0_and_caps),
        cmocka_unit_test(test_pseudorange_or_doppler_jump_drops_lock),
        cmocka_unit_test(test_gap_between_epochs_breaks_every_lock),
        cmocka_unit_test(test_allocation_gives_channels_to_strongest_and_never_preempts_tracking),
        cmocka_unit_test(test_allocation_uses_only_the_configured_channels),
        cmocka_unit_test(test_channels_beyond_the_configured_count_are_cleared),
    };
    return cmocka_run_group_tests_name("fsw_tracking", tests, NULL, NULL);
}
