/* The fsw module on an LCM bus: subscribes to measurements, ephemerides and trial events on a caller-owned lcm_t,
 * runs fsw_nav_step for each measurement epoch and publishes one nav_solution_t (echoing the epoch) and one
 * channel_status_t. Used by the fsw_node process (udpm, in the private namespace) and, in-process, by campaigns
 * sharing one memq:// instance with the simulator. Undecodable, duplicated and late messages are counted, never
 * fatal. */
#ifndef FSW_LCM_NODE_H
#define FSW_LCM_NODE_H

#include <stdint.h>
#include <stdio.h>

#include <lcm/lcm.h>

#include "fsw/fsw_nav.h"

typedef struct fsw_lcm_node_stats {
    uint64_t meas_received;     /* measurement messages decoded */
    uint64_t solutions_published;
    uint64_t gps_eph_received, glo_eph_received, eph_rejected;
    uint64_t decode_errors;     /* messages on a contract channel that did not decode */
    uint64_t duplicate_epochs;  /* measurement epoch equal to the last one handled (ignored) */
    uint64_t late_epochs;       /* measurement epoch older than the last one handled (ignored) */
    uint64_t obs_dropped;       /* observations beyond FSW_MAX_OBS in one message */
    uint64_t trials;            /* trial starts seen (each resets the module to a cold start) */
    uint64_t fixes;             /* epochs with a fix (status FSW_OK) */
    uint64_t nmea_sentences;    /* sentences written to node->nmea */
} fsw_lcm_node_stats_t;

typedef struct fsw_lcm_node {
    lcm_t *lcm;
    fsw_nav_config_t cfg;
    fsw_nav_state_t nav;
    fsw_glo_node_t glo_nodes[FSW_GLO_EPH_SLOTS]; /* lent to nav: GLONASS states from the last integration node */
    fsw_nav_output_t out;
    int32_t trial;
    int64_t last_epoch;         /* -1 before the first epoch of a trial */
    int verbose;
    FILE *nmea;                 /* when set, GGA and RMC of every epoch are written here (NMEA 0183) */
    int leap_s;                 /* GPS - UTC for the NMEA time fields, s */
    fsw_lcm_node_stats_t stats;
    lcm_subscription_t *subs[4];
} fsw_lcm_node_t;

/* Initialises node with cfg on lc (not owned) and subscribes. Returns 0, or the fsw_status_t of a bad cfg. */
int fsw_lcm_node_start(fsw_lcm_node_t *node, lcm_t *lc, const fsw_nav_config_t *cfg);
void fsw_lcm_node_stop(fsw_lcm_node_t *node);

#endif
