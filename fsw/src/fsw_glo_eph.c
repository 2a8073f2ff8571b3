/* GLONASS ephemeris: checks, storage, and the ICD (edition 5.1) Appendix A.3.1.2 method: fourth-order Runge-Kutta
 * integration of the PZ-90 Earth-fixed equations of motion (central field, J2, centrifugal and Coriolis terms) with
 * the broadcast luni-solar acceleration held constant; clock from tau_n and gamma_n (section 3.3.3). */
#include "fsw/fsw_ephemeris.h"
#include "fsw/fsw_constants.h"
#include "fsw_math.h"
#include "fsw_time.h"

/* Plausibility: GLONASS orbit radius ~25510 km, ECEF speed a few km/s; tau_n is 22 bits x 2^-30 s (< 2 ms),
 * gamma_n 11 bits x 2^-40, luni-solar acceleration 5 bits x 2^-30 km/s^2 (ICD Table 4.5). */
#define GLO_R_MIN_M 2.3e7
#define GLO_R_MAX_M 2.8e7
#define GLO_V_MAX_M_S 6.0e3
#define GLO_ACC_MAX_M_S2 1.0e-4
#define GLO_TAU_MAX_S 2.0e-3
#define GLO_GAMMA_MAX 1.0e-9
#define GLO_TAU_GPS_MAX_S 1.0
#define GLO_MAX_SPAN_S 86400.0

fsw_status_t fsw_glo_eph_check(const fsw_glo_ephemeris_t *eph)
{
    if (eph == 0) {
        return FSW_E_NULL;
    }
    double r2 = 0.0, v2 = 0.0;
    for (int k = 0; k < 3; ++k) {
        if (!fsw_is_finite(eph->pos_m[k]) || !fsw_is_finite(eph->vel_m_s[k]) || !fsw_is_finite(eph->acc_m_s2[k])) {
            return FSW_E_NOT_FINITE;
        }
        r2 += eph->pos_m[k] * eph->pos_m[k];
        v2 += eph->vel_m_s[k] * eph->vel_m_s[k];
    }
    if (!fsw_is_finite(eph->tb_tow_s) || !fsw_is_finite(eph->tau_n_s) || !fsw_is_finite(eph->gamma_n) ||
        !fsw_is_finite(eph->tau_gps_s)) {
        return FSW_E_NOT_FINITE;
    }
    if (eph->slot < 1 || eph->slot > FSW_MAX_GLO_SATS || eph->freq_channel < -7 || eph->freq_channel > 6 ||
        eph->week < 0) {
        return FSW_E_RANGE;
    }
    if (eph->health != 0) {
        return FSW_E_EPH_UNHEALTHY;
    }
    if (r2 < GLO_R_MIN_M * GLO_R_MIN_M || r2 > GLO_R_MAX_M * GLO_R_MAX_M || v2 > GLO_V_MAX_M_S * GLO_V_MAX_M_S) {
        return FSW_E_RANGE;
    }
    for (int k = 0; k < 3; ++k) {
        if (fsw_fabs(eph->acc_m_s2[k]) > GLO_ACC_MAX_M_S2) {
            return FSW_E_RANGE;
        }
    }
    if (eph->tb_tow_s < 0.0 || eph->tb_tow_s >= FSW_SECONDS_PER_WEEK || fsw_fabs(eph->tau_n_s) > GLO_TAU_MAX_S ||
        fsw_fabs(eph->gamma_n) > GLO_GAMMA_MAX || fsw_fabs(eph->tau_gps_s) > GLO_TAU_GPS_MAX_S) {
        return FSW_E_RANGE;
    }
    return FSW_OK;
}

void fsw_glo_eph_pack(const fsw_glo_ephemeris_t *eph, fsw_glo_eph_slot_t *s)
{
    for (int k = 0; k < 3; ++k) {
        s->pos_m[k] = eph->pos_m[k];
        s->vel_m_s[k] = eph->vel_m_s[k];
        s->acc_m_s2[k] = (float)eph->acc_m_s2[k];
    }
    s->tb_tow_s = eph->tb_tow_s;
    s->tau_n_s = eph->tau_n_s;
    s->tau_gps_s = eph->tau_gps_s;
    s->gamma_n = (float)eph->gamma_n;
    s->slot = eph->slot;
    s->week = eph->week;
    s->freq_channel = eph->freq_channel;
}

double fsw_glo_l1_hz(int freq_channel)
{
    return FSW_GLO_L1_BASE_HZ + (double)freq_channel * FSW_GLO_L1_STEP_HZ;
}

fsw_status_t fsw_glo_eph_age(const fsw_glo_eph_slot_t *s, fsw_gps_time_t t, double max_age_s, double *age_s)
{
    if (s == 0 || age_s == 0) {
        return FSW_E_NULL;
    }
    *age_s = fsw_time_diff(t, s->week, s->tb_tow_s);
    if (fsw_fabs(*age_s) > max_age_s) {
        return FSW_E_EPH_STALE;
    }
    return FSW_OK;
}

/* Right-hand side of the ICD A.3.1.2 equations, state y = (x, y, z, vx, vy, vz) in PZ-90 axes. */
static void glo_deriv(const double y[6], const float acc[3], double dy[6])
{
    const double r2 = y[0] * y[0] + y[1] * y[1] + y[2] * y[2];
    const double r = fsw_sqrt(r2);
    const double mu_r3 = FSW_PZ90_GM / (r2 * r);
    const double j2 = 1.5 * FSW_PZ90_J2 * FSW_PZ90_GM * FSW_PZ90_A * FSW_PZ90_A / (r2 * r2 * r);
    const double z2r2 = 5.0 * y[2] * y[2] / r2;
    const double w2 = FSW_PZ90_OMEGA_E * FSW_PZ90_OMEGA_E;
    dy[0] = y[3];
    dy[1] = y[4];
    dy[2] = y[5];
    dy[3] = -mu_r3 * y[0] - j2 * y[0] * (1.0 - z2r2) + w2 * y[0] + 2.0 * FSW_PZ90_OMEGA_E * y[4] + (double)acc[0];
    dy[4] = -mu_r3 * y[1] - j2 * y[1] * (1.0 - z2r2) + w2 * y[1] - 2.0 * FSW_PZ90_OMEGA_E * y[3] + (double)acc[1];
    dy[5] = -mu_r3 * y[2] - j2 * y[2] * (3.0 - z2r2) + (double)acc[2];
}

static void glo_rk4(double y[6], const float acc[3], double h)
{
    double k1[6], k2[6], k3[6], k4[6], yt[6];
    glo_deriv(y, acc, k1);
    for (int i = 0; i < 6; ++i) {
        yt[i] = y[i] + 0.5 * h * k1[i];
    }
    glo_deriv(yt, acc, k2);
    for (int i = 0; i < 6; ++i) {
        yt[i] = y[i] + 0.5 * h * k2[i];
    }
    glo_deriv(yt, acc, k3);
    for (int i = 0; i < 6; ++i) {
        yt[i] = y[i] + h * k3[i];
    }
    glo_deriv(yt, acc, k4);
    for (int i = 0; i < 6; ++i) {
        y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

static int node_matches(const fsw_glo_node_t *n, const fsw_glo_eph_slot_t *s, int32_t k)
{
    /* Same ephemeris, same side of tb, and not beyond the target node: it lies on the path from tb to node k. */
    return n != 0 && n->slot == s->slot && n->week == s->week && n->tb_tow_s == s->tb_tow_s &&
           n->pos0_m == s->pos_m[0] && ((k >= 0 && n->k >= 0 && n->k <= k) || (k < 0 && n->k <= 0 && n->k >= k));
}

fsw_status_t fsw_glo_sat_state_node(const fsw_glo_eph_slot_t *s, fsw_gps_time_t t, fsw_glo_node_t *node,
                                    fsw_sat_state_t *out)
{
    if (s == 0 || out == 0) {
        return FSW_E_NULL;
    }
    const double dt = fsw_time_diff(t, s->week, s->tb_tow_s);
    const double span = fsw_fabs(dt);
    if (span > GLO_MAX_SPAN_S) {
        return FSW_E_EPH_STALE; /* bounds the work: the integration never runs for more than a day of steps */
    }
    /* Grid tb + k h, k toward t: full steps of exactly +-h to node k, then the remainder. The result depends only on
     * (ephemeris, t), whichever node the integration continues from. */
    const double h = (dt >= 0.0) ? FSW_GLO_RK4_STEP_S : -FSW_GLO_RK4_STEP_S;
    const int32_t nsteps = (int32_t)fsw_floor(span / FSW_GLO_RK4_STEP_S);
    const int32_t k = (dt >= 0.0) ? nsteps : -nsteps;
    double y[6];
    int32_t done;
    if (node_matches(node, s, k)) {
        for (int i = 0; i < 6; ++i) {
            y[i] = node->y[i];
        }
        done = (node->k >= 0) ? node->k : -node->k;
    } else {
        for (int i = 0; i < 3; ++i) {
            y[i] = s->pos_m[i];
            y[i + 3] = s->vel_m_s[i];
        }
        done = 0;
    }
    for (int32_t j = done; j < nsteps; ++j) {
        glo_rk4(y, s->acc_m_s2, h);
    }
    if (node != 0) {
        for (int i = 0; i < 6; ++i) {
            node->y[i] = y[i];
        }
        node->tb_tow_s = s->tb_tow_s;
        node->pos0_m = s->pos_m[0];
        node->k = k;
        node->week = s->week;
        node->slot = s->slot;
    }
    const double rest = dt - (double)k * FSW_GLO_RK4_STEP_S;
    if (rest != 0.0) {
        glo_rk4(y, s->acc_m_s2, rest);
    }
    for (int i = 0; i < 3; ++i) {
        out->pos_m[i] = y[i];
        out->vel_m_s[i] = y[i + 3];
    }
    /* Satellite time minus GPS time: t_glo = t_sv + tau_n - gamma_n (t - tb) and t_gps = t_glo + tau_gps. */
    out->clock_s = -s->tau_n_s + (double)s->gamma_n * dt - s->tau_gps_s;
    out->clock_drift = (double)s->gamma_n;
    return FSW_OK;
}

fsw_status_t fsw_glo_sat_state(const fsw_glo_eph_slot_t *s, fsw_gps_time_t t, fsw_sat_state_t *out)
{
    return fsw_glo_sat_state_node(s, t, 0, out);
}
