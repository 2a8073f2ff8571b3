#include "node_harness.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fsw_lcm_convert.h"
#include "lcmtypes/sepnav_channels.h"
#include "lcmtypes/sepnav_gps_ephemeris_t.h"
#include "lcmtypes/sepnav_nav_solution_t.h"

static void on_solution(const lcm_recv_buf_t *rbuf, const char *channel, const sepnav_nav_solution_t *s, void *user)
{
    (void)rbuf;
    (void)channel;
    nh_t *h = (nh_t *)user;
    h->answers++;
    h->last.epoch = s->epoch;
    h->last.trial = s->trial;
    h->last.status = s->status;
    for (int k = 0; k < 3; ++k) h->last.pos[k] = s->pos_ecef_m[k];
}

void nh_open(nh_t *h)
{
    memset(h, 0, sizeof *h);
    h->lc = lcm_create("memq://");
    if (!h->lc) abort();
    h->node = malloc(sizeof *h->node);
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    cfg.lsq.tropo_enable = 0;
    if (!h->node || fsw_lcm_node_start(h->node, h->lc, &cfg) != 0) abort();
    h->sub_solution = sepnav_nav_solution_t_subscribe(h->lc, SEPNAV_CH_NAV_SOLUTION, on_solution, h);
    tn_world_init(&h->world, 1, 500.0e3, 2500.0, 0.3);
    h->t0 = TN_TOE + 200.0;
    h->trial = 7;
    h->num_epochs = 5000;
}

void nh_close(nh_t *h)
{
    sepnav_nav_solution_t_unsubscribe(h->lc, h->sub_solution);
    fsw_lcm_node_stop(h->node);
    free(h->node);
    lcm_destroy(h->lc);
}

void nh_publish(nh_t *h, const char *channel, const void *data, size_t len)
{
    lcm_publish(h->lc, channel, data, (unsigned)len);
    while (lcm_handle_timeout(h->lc, 0) > 0) {
    }
}

void nh_publish_meas(nh_t *h, const sepnav_gnss_measurements_t *m)
{
    const int n = sepnav_gnss_measurements_t_encoded_size(m);
    void *buf = malloc((size_t)n);
    if (!buf || sepnav_gnss_measurements_t_encode(buf, 0, n, m) != n) abort();
    nh_publish(h, SEPNAV_CH_GNSS_MEAS, buf, (size_t)n);
    free(buf);
}

void nh_publish_trial(nh_t *h, const sepnav_trial_t *t)
{
    const int n = sepnav_trial_t_encoded_size(t);
    void *buf = malloc((size_t)n);
    if (!buf || sepnav_trial_t_encode(buf, 0, n, t) != n) abort();
    nh_publish(h, SEPNAV_CH_TRIAL, buf, (size_t)n);
    free(buf);
}

void nh_trial_message(const nh_t *h, int8_t event, sepnav_trial_t *t)
{
    static char scenario[] = "node harness";
    memset(t, 0, sizeof *t);
    t->trial = h->trial;
    t->event = event;
    t->scenario = scenario;
    t->seed = 42;
    t->num_epochs = h->num_epochs;
}

void nh_publish_gps_eph(nh_t *h, const fsw_gps_ephemeris_t *e)
{
    sepnav_gps_ephemeris_t m;
    memset(&m, 0, sizeof m);
    m.prn = e->prn;
    m.week = e->week;
    m.toe_s = e->toe_s;
    m.toc_s = e->toc_s;
    m.sqrt_a = e->sqrt_a;
    m.e = e->e;
    m.i0 = e->i0;
    m.omega0 = e->omega0;
    m.omega = e->omega;
    m.m0 = e->m0;
    m.delta_n = e->delta_n;
    m.idot = e->idot;
    m.omega_dot = e->omega_dot;
    m.cuc = e->cuc;
    m.cus = e->cus;
    m.cic = e->cic;
    m.cis = e->cis;
    m.crc = e->crc;
    m.crs = e->crs;
    m.af0 = e->af0;
    m.af1 = e->af1;
    m.af2 = e->af2;
    m.tgd_s = e->tgd_s;
    m.iode = e->iode;
    m.health = e->health;
    m.ura_m = e->ura_m;
    m.fit_interval_s = e->fit_interval_s;
    unsigned char buf[512];
    const int n = sepnav_gps_ephemeris_t_encode(buf, 0, (int)sizeof buf, &m);
    if (n <= 0) abort();
    nh_publish(h, SEPNAV_CH_GPS_EPH, buf, (size_t)n);
}

void nh_start_trial(nh_t *h, int32_t trial, int64_t num_epochs)
{
    h->trial = trial;
    h->num_epochs = num_epochs;
    sepnav_trial_t t;
    nh_trial_message(h, SEPNAV_TRIAL_T_EVENT_START, &t);
    nh_publish_trial(h, &t);
    for (int i = 0; i < TN_NUM_SATS; ++i) nh_publish_gps_eph(h, &h->world.eph[i]);
}

void nh_end_trial(nh_t *h)
{
    sepnav_trial_t t;
    nh_trial_message(h, SEPNAV_TRIAL_T_EVENT_END, &t);
    nh_publish_trial(h, &t);
}

void nh_make_meas(nh_t *h, int64_t k, sepnav_gnss_measurements_t *m, sepnav_gnss_obs_t storage[FSW_MAX_OBS])
{
    static fsw_epoch_t e;
    const double T = h->t0 + (double)k * NH_RATE_S;
    tn_epoch(&h->world, T, -5.0 * 3.14159265358979323846 / 180.0, 12, &e);
    memset(m, 0, sizeof *m);
    m->utime = (int64_t)((double)k * NH_RATE_S * 1e6);
    m->trial = h->trial;
    m->epoch = k;
    m->week = e.week;
    m->tow_s = e.tow_s;
    m->num_obs = e.num_obs;
    for (int i = 0; i < e.num_obs; ++i) {
        storage[i].system = e.obs[i].system;
        storage[i].signal = e.obs[i].signal;
        storage[i].prn = e.obs[i].prn;
        storage[i].pseudorange_m = e.obs[i].pseudorange_m;
        storage[i].doppler_hz = e.obs[i].doppler_hz;
        storage[i].cn0_dbhz = e.obs[i].cn0_dbhz;
    }
    m->obs = storage;
}

int nh_epoch(nh_t *h, int64_t k, int *status)
{
    sepnav_gnss_measurements_t m;
    sepnav_gnss_obs_t obs[FSW_MAX_OBS];
    nh_make_meas(h, k, &m, obs);
    const long before = h->answers;
    nh_publish_meas(h, &m);
    const int answered = h->answers > before && h->last.epoch == k && h->last.trial == h->trial;
    if (status) *status = answered ? h->last.status : 1;
    return answered;
}

long nh_rss_bytes(void)
{
    FILE *f = fopen("/proc/self/statm", "r");
    long pages = 0, rss = 0;
    if (!f) return -1;
    if (fscanf(f, "%ld %ld", &pages, &rss) != 2) rss = -1;
    fclose(f);
    return rss * sysconf(_SC_PAGESIZE);
}
