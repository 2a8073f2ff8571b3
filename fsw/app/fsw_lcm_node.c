#include "fsw_lcm_node.h"

#include <stdio.h>
#include <string.h>

#include "fsw_lcm_convert.h"
#include "fsw_target/fsw_nmea_fix.h"
#include "lcmtypes/sepnav_channels.h"
#include "lcmtypes/sepnav_trial_t.h"

static void reset_trial(fsw_lcm_node_t *node, int32_t trial)
{
    /* A new trial is a new satellite: cold start, no ephemerides, no clock knowledge. */
    (void)fsw_nav_init(&node->nav, &node->cfg);
    memset(node->glo_nodes, 0, sizeof node->glo_nodes);
    (void)fsw_nav_attach_glo_nodes(&node->nav, node->glo_nodes, FSW_GLO_EPH_SLOTS);
    node->trial = trial;
    node->last_epoch = -1;
}

static void on_trial(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    fsw_lcm_node_t *node = (fsw_lcm_node_t *)user;
    sepnav_trial_t t;
    if (sepnav_trial_t_decode(rbuf->data, 0, (int)rbuf->data_size, &t) < 0) {
        node->stats.decode_errors++;
        if (node->verbose) fprintf(stderr, "fsw_node: undecodable message on %s\n", channel);
        return;
    }
    if (t.event == SEPNAV_TRIAL_T_EVENT_START && (t.trial != node->trial || node->last_epoch >= 0)) {
        reset_trial(node, t.trial);
        node->stats.trials++;
    }
    sepnav_trial_t_decode_cleanup(&t);
}

static void on_gps_eph(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    fsw_lcm_node_t *node = (fsw_lcm_node_t *)user;
    sepnav_gps_ephemeris_t m;
    if (sepnav_gps_ephemeris_t_decode(rbuf->data, 0, (int)rbuf->data_size, &m) < 0) {
        node->stats.decode_errors++;
        if (node->verbose) fprintf(stderr, "fsw_node: undecodable message on %s\n", channel);
        return;
    }
    fsw_gps_ephemeris_t e;
    fsw_lcm_to_gps_eph(&m, &e);
    node->stats.gps_eph_received++;
    if (fsw_nav_add_gps_ephemeris(&node->nav, &e) != FSW_OK) node->stats.eph_rejected++;
    sepnav_gps_ephemeris_t_decode_cleanup(&m);
}

static void on_glo_eph(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    fsw_lcm_node_t *node = (fsw_lcm_node_t *)user;
    sepnav_glonass_ephemeris_t m;
    if (sepnav_glonass_ephemeris_t_decode(rbuf->data, 0, (int)rbuf->data_size, &m) < 0) {
        node->stats.decode_errors++;
        if (node->verbose) fprintf(stderr, "fsw_node: undecodable message on %s\n", channel);
        return;
    }
    fsw_glo_ephemeris_t e;
    fsw_lcm_to_glo_eph(&m, &e);
    node->stats.glo_eph_received++;
    if (fsw_nav_add_glo_ephemeris(&node->nav, &e) != FSW_OK) node->stats.eph_rejected++;
    sepnav_glonass_ephemeris_t_decode_cleanup(&m);
}

/* GGA and RMC of the epoch (the same sentences the onboard application sends), through its NAV-PVT fields. */
static void write_nmea(fsw_lcm_node_t *node, const sepnav_gnss_measurements_t *m)
{
    fsw_ubx_nav_pvt_t pvt;
    const fsw_gps_time_t t = {m->week, m->tow_s};
    if (fsw_ubx_nav_pvt_from_output(&node->out, t, node->leap_s, &pvt) != FSW_UBX_OK) return;
    fsw_nmea_fix_t f;
    fsw_nmea_fix_from_pvt(&node->out, &pvt, &f);
    char line[FSW_NMEA_MAX_LEN + 1u];
    if (fsw_nmea_write_gga(&f, line, sizeof line) > 0 && fputs(line, node->nmea) >= 0) node->stats.nmea_sentences++;
    if (fsw_nmea_write_rmc(&f, line, sizeof line) > 0 && fputs(line, node->nmea) >= 0) node->stats.nmea_sentences++;
    fflush(node->nmea);
}

static void on_meas(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    fsw_lcm_node_t *node = (fsw_lcm_node_t *)user;
    sepnav_gnss_measurements_t m;
    if (sepnav_gnss_measurements_t_decode(rbuf->data, 0, (int)rbuf->data_size, &m) < 0) {
        node->stats.decode_errors++;
        if (node->verbose) fprintf(stderr, "fsw_node: undecodable message on %s\n", channel);
        return;
    }
    node->stats.meas_received++;
    if (m.trial != node->trial) {
        /* Measurements of a trial whose start we missed: still a new satellite. */
        reset_trial(node, m.trial);
    }
    if (m.epoch == node->last_epoch) {
        node->stats.duplicate_epochs++;
    } else if (m.epoch < node->last_epoch) {
        node->stats.late_epochs++;
    } else {
        fsw_epoch_t e;
        int dropped = 0;
        (void)fsw_lcm_to_epoch(&m, &e, &dropped);
        node->stats.obs_dropped += (uint64_t)dropped;
        (void)fsw_nav_step(&node->nav, &e, &node->out);
        if (node->out.status == FSW_OK) node->stats.fixes++;
        node->last_epoch = m.epoch;
        if (node->nmea) write_nmea(node, &m);

        sepnav_channel_state_t chans[FSW_MAX_CHANNELS];
        sepnav_channel_status_t cs;
        fsw_lcm_channels_from_output(&m, &node->out, chans, &cs);
        sepnav_channel_status_t_publish(node->lcm, SEPNAV_CH_CHANNELS, &cs);
        sepnav_nav_solution_t sol;
        fsw_lcm_from_output(&m, &node->out, &sol);
        sepnav_nav_solution_t_publish(node->lcm, SEPNAV_CH_NAV_SOLUTION, &sol);
        node->stats.solutions_published++;
    }
    sepnav_gnss_measurements_t_decode_cleanup(&m);
}

int fsw_lcm_node_start(fsw_lcm_node_t *node, lcm_t *lc, const fsw_nav_config_t *cfg)
{
    memset(node, 0, sizeof *node);
    node->lcm = lc;
    node->cfg = *cfg;
    fsw_status_t st = fsw_nav_init(&node->nav, cfg);
    if (st != FSW_OK) return (int)st;
    (void)fsw_nav_attach_glo_nodes(&node->nav, node->glo_nodes, FSW_GLO_EPH_SLOTS);
    node->trial = -1;
    node->last_epoch = -1;
    node->leap_s = 18; /* GPS - UTC since 2017-01-01 (IERS Bulletin C) */
    /* Raw subscriptions, so an undecodable message is counted here instead of only printed by LCM. */
    node->subs[0] = lcm_subscribe(lc, SEPNAV_CH_TRIAL, on_trial, node);
    node->subs[1] = lcm_subscribe(lc, SEPNAV_CH_GPS_EPH, on_gps_eph, node);
    node->subs[2] = lcm_subscribe(lc, SEPNAV_CH_GLO_EPH, on_glo_eph, node);
    node->subs[3] = lcm_subscribe(lc, SEPNAV_CH_GNSS_MEAS, on_meas, node);
    for (int i = 0; i < 4; ++i) {
        /* Lockstep never lets more than one epoch queue up, but replays and HIL may burst. */
        if (node->subs[i]) lcm_subscription_set_queue_capacity(node->subs[i], 1000);
    }
    return 0;
}

void fsw_lcm_node_stop(fsw_lcm_node_t *node)
{
    for (int i = 0; i < 4; ++i) {
        if (node->subs[i]) lcm_unsubscribe(node->lcm, node->subs[i]);
        node->subs[i] = NULL;
    }
}
