#include "fsw_lcm_convert.h"

#include <string.h>

int fsw_lcm_to_epoch(const sepnav_gnss_measurements_t *m, fsw_epoch_t *e, int *dropped)
{
    int n = m->num_obs < 0 ? 0 : m->num_obs;
    *dropped = 0;
    if (n > FSW_MAX_OBS) {
        *dropped = n - FSW_MAX_OBS;
        n = FSW_MAX_OBS;
    }
    memset(e, 0, sizeof *e);
    e->week = m->week;
    e->tow_s = m->tow_s;
    e->num_obs = (int16_t)n;
    for (int i = 0; i < n; ++i) {
        e->obs[i].system = m->obs[i].system;
        e->obs[i].signal = m->obs[i].signal;
        e->obs[i].prn = m->obs[i].prn;
        e->obs[i].pseudorange_m = m->obs[i].pseudorange_m;
        e->obs[i].doppler_hz = m->obs[i].doppler_hz;
        e->obs[i].cn0_dbhz = m->obs[i].cn0_dbhz;
    }
    return *dropped ? -1 : 0;
}

void fsw_lcm_to_gps_eph(const sepnav_gps_ephemeris_t *m, fsw_gps_ephemeris_t *e)
{
    memset(e, 0, sizeof *e);
    e->prn = m->prn;
    e->week = m->week;
    e->toe_s = m->toe_s;
    e->toc_s = m->toc_s;
    e->sqrt_a = m->sqrt_a;
    e->e = m->e;
    e->i0 = m->i0;
    e->omega0 = m->omega0;
    e->omega = m->omega;
    e->m0 = m->m0;
    e->delta_n = m->delta_n;
    e->idot = m->idot;
    e->omega_dot = m->omega_dot;
    e->cuc = m->cuc;
    e->cus = m->cus;
    e->cic = m->cic;
    e->cis = m->cis;
    e->crc = m->crc;
    e->crs = m->crs;
    e->af0 = m->af0;
    e->af1 = m->af1;
    e->af2 = m->af2;
    e->tgd_s = m->tgd_s;
    e->iode = m->iode;
    e->health = m->health;
    e->ura_m = m->ura_m;
    e->fit_interval_s = m->fit_interval_s;
}

void fsw_lcm_to_glo_eph(const sepnav_glonass_ephemeris_t *m, fsw_glo_ephemeris_t *e)
{
    memset(e, 0, sizeof *e);
    e->slot = m->slot;
    e->freq_channel = m->freq_channel;
    e->week = m->week;
    e->tb_tow_s = m->tb_tow_s;
    for (int k = 0; k < 3; ++k) {
        e->pos_m[k] = m->pos_m[k];
        e->vel_m_s[k] = m->vel_m_s[k];
        e->acc_m_s2[k] = m->acc_m_s2[k];
    }
    e->tau_n_s = m->tau_n_s;
    e->gamma_n = m->gamma_n;
    e->tau_gps_s = m->tau_gps_s;
    e->health = m->health;
}

void fsw_lcm_to_kep_eph(const sepnav_kepler_ephemeris_t *m, fsw_kepler_ephemeris_t *e)
{
    memset(e, 0, sizeof *e);
    e->system = m->system;
    e->nav_type = m->nav_type;
    e->prn = m->prn;
    e->week = m->week;
    e->toe_s = m->toe_s;
    e->toc_s = m->toc_s;
    e->sqrt_a = m->sqrt_a;
    e->e = m->e;
    e->i0 = m->i0;
    e->omega0 = m->omega0;
    e->omega = m->omega;
    e->m0 = m->m0;
    e->delta_n = m->delta_n;
    e->idot = m->idot;
    e->omega_dot = m->omega_dot;
    e->cuc = m->cuc;
    e->cus = m->cus;
    e->cic = m->cic;
    e->cis = m->cis;
    e->crc = m->crc;
    e->crs = m->crs;
    e->af0 = m->af0;
    e->af1 = m->af1;
    e->af2 = m->af2;
    e->tgd1_s = m->tgd1_s;
    e->tgd2_s = m->tgd2_s;
    e->iod = m->iod;
    e->iodc = m->iodc;
    e->health = m->health;
    e->accuracy_m = m->accuracy_m;
}

void fsw_lcm_to_time_offset(const sepnav_system_time_offset_t *m, fsw_time_offset_t *o)
{
    memset(o, 0, sizeof *o);
    o->system = m->system;
    o->week = m->week;
    o->t_ref_s = m->t_ref_s;
    o->a0_s = m->a0_s;
    o->a1 = m->a1;
}

void fsw_lcm_from_output(const sepnav_gnss_measurements_t *m, fsw_nav_output_t *out, sepnav_nav_solution_t *sol)
{
    memset(sol, 0, sizeof *sol);
    sol->utime = m->utime;
    sol->trial = m->trial;
    sol->epoch = m->epoch;
    sol->status = (int16_t)out->status;
    sol->problem = out->problem;
    for (int k = 0; k < FSW_MODE_COUNT; ++k) {
        sol->limited_feasible[k] = (int8_t)(out->limited_feasible[k] != 0);
        sol->full_feasible[k] = (int8_t)(out->full_feasible[k] != 0);
    }
    sol->num_used = out->num_used;
    sol->used_system = out->used_system;
    sol->used_prn = out->used_prn;
    for (int k = 0; k < 3; ++k) {
        sol->pos_ecef_m[k] = out->pos_ecef_m[k];
        sol->vel_ecef_m_s[k] = out->vel_valid ? out->vel_ecef_m_s[k] : 0.0;
    }
    sol->clock_bias_m = out->clock_bias_m;
    sol->gdop = out->gdop;
    sol->pdop = out->pdop;
    sol->residual_rms_m = out->residual_rms_m;
    sol->iterations = out->iterations;
    sol->h_acc_m = out->h_acc_m;
    sol->v_acc_m = out->v_acc_m;
    for (int k = 0; k < 6; ++k) {
        sol->pos_cov_enu_m2[k] = out->pos_cov_enu_m2[k];
    }
    sol->clock_sigma_m = out->clock_sigma_m;
}

void fsw_lcm_channels_from_output(const sepnav_gnss_measurements_t *m, const fsw_nav_output_t *out,
                                  sepnav_channel_state_t chans[FSW_MAX_CHANNELS], sepnav_channel_status_t *cs)
{
    int n = out->num_channels;
    if (n < 0) n = 0;
    if (n > FSW_MAX_CHANNELS) n = FSW_MAX_CHANNELS;
    for (int c = 0; c < n; ++c) {
        chans[c].system = out->channels[c].system;
        chans[c].prn = out->channels[c].prn;
        chans[c].state = out->channels[c].state;
        chans[c].lock_time_s = out->channels[c].lock_time_s;
        chans[c].cn0_dbhz = out->channels[c].cn0_dbhz;
    }
    cs->utime = m->utime;
    cs->trial = m->trial;
    cs->epoch = m->epoch;
    cs->num_channels = (int16_t)n;
    cs->channels = chans;
}
