/* Ionosphere (Klobuchar) and troposphere delay models. */
#include "fsw_atmosphere.h"
#include "fsw/fsw_config.h"
#include "fsw/fsw_constants.h"
#include "fsw/fsw_lsq.h"
#include "fsw_math.h"

/* cos and sin of 1.617 semicircles (the geomagnetic pole's longitude), and cos of the pierce point's latitude
 * clamp 0.416 semicircles, with IS-GPS-200's pi (FSW_PI). */
#define COS_POLE_LON 0.3593453960059009
#define SIN_POLE_LON (-0.9332046326338946)
#define COS_PHI_I_MAX 0.2608415062898942

double fsw_klobuchar_site_m(const fsw_iono_site_t *u, double sin_az, double cos_az, double el, double tow_s,
                            const double alpha[4], const double beta[4])
{
    /* IS-GPS-200 works in semicircles. */
    const double phi_u = u->lat / FSW_PI;
    const double lam_u = u->lon / FSW_PI;
    const double e_sc = (el > 0.0 ? el : 0.0) / FSW_PI;
    const double psi = 0.0137 / (e_sc + 0.11) - 0.022; /* Earth-centred angle to the pierce point */
    double phi_i = phi_u + psi * cos_az;
    /* cos(phi_i pi) = cos(lat + eps), eps = pi psi cos az (|eps| <= 0.33 rad): by the angle sum from the site's
     * sin/cos lat and the series of eps; at the clamp the constant. */
    double cos_phi_i;
    if (phi_i > 0.416) {
        phi_i = 0.416;
        cos_phi_i = COS_PHI_I_MAX;
    } else if (phi_i < -0.416) {
        phi_i = -0.416;
        cos_phi_i = COS_PHI_I_MAX;
    } else {
        double se, ce;
        fsw_sincos_series(FSW_PI * psi * cos_az, &se, &ce);
        cos_phi_i = u->cos_lat * ce - u->sin_lat * se;
    }
    const double dlam = psi * sin_az / cos_phi_i; /* semicircles */
    const double lam_i = lam_u + dlam;
    /* cos((lam_i - 1.617) pi) = cos(A + delta), A = lon - 1.617 pi, delta = pi dlam: A's sine and cosine from the
     * site's and the pole's, delta's from the series (|delta| <= 0.5 rad below about 60 deg of latitude, libm beyond). */
    const double cos_a = u->cos_lon * COS_POLE_LON + u->sin_lon * SIN_POLE_LON;
    const double sin_a = u->sin_lon * COS_POLE_LON - u->cos_lon * SIN_POLE_LON;
    double sd, cd;
    fsw_sincos_series(FSW_PI * dlam, &sd, &cd);
    const double phi_m = phi_i + 0.064 * (cos_a * cd - sin_a * sd); /* geomagnetic latitude */
    double t = 4.32e4 * lam_i + tow_s;
    t -= 86400.0 * fsw_floor(t / 86400.0);
    const double f = 1.0 + 16.0 * (0.53 - e_sc) * (0.53 - e_sc) * (0.53 - e_sc); /* obliquity */
    double amp = alpha[0] + phi_m * (alpha[1] + phi_m * (alpha[2] + phi_m * alpha[3]));
    double per = beta[0] + phi_m * (beta[1] + phi_m * (beta[2] + phi_m * beta[3]));
    if (amp < 0.0) {
        amp = 0.0;
    }
    if (per < 72000.0) {
        per = 72000.0;
    }
    const double x = 2.0 * FSW_PI * (t - 50400.0) / per;
    double delay_s = f * 5.0e-9;
    if (fsw_fabs(x) < 1.57) {
        const double x2 = x * x;
        delay_s = f * (5.0e-9 + amp * (1.0 - x2 / 2.0 + x2 * x2 / 24.0));
    }
    return delay_s * FSW_C_M_S;
}

double fsw_klobuchar_m(double lat, double lon, double az, double el, double tow_s, const double alpha[4],
                       const double beta[4])
{
    const fsw_iono_site_t u = {lat, lon, fsw_sin(lat), fsw_cos(lat), fsw_sin(lon), fsw_cos(lon)};
    return fsw_klobuchar_site_m(&u, fsw_sin(az), fsw_cos(az), el, tow_s, alpha, beta);
}

double fsw_tropo_zenith_m(int model, double sin_lat, double height_m, double max_height_m)
{
    const double h = height_m > 0.0 ? height_m : 0.0;
    if (height_m >= max_height_m) {
        return 0.0;
    }
    if (model != FSW_TROPO_SAASTAMOINEN) {
        return 2.3 * fsw_exp(-h / 7000.0);
    }
    const double base = 1.0 - 2.2557e-5 * h;
    if (base <= 0.0) {
        return 0.0;
    }
    const double p_hpa = 1013.25 * fsw_exp(5.2568 * fsw_log(base));
    double t_k = 288.15 - 6.5e-3 * h;
    if (t_k < 216.65) {
        t_k = 216.65;
    }
    /* the same humidity at every height, as RTKLIB's standard atmosphere (fsw_atmosphere.h) */
    const double e_hpa = 6.108 * FSW_TROPO_REL_HUMIDITY * fsw_exp((17.15 * t_k - 4684.0) / (t_k - 38.45));
    const double cos_2lat = 1.0 - 2.0 * sin_lat * sin_lat;
    const double zhd = 0.0022768 * p_hpa / (1.0 - 0.00266 * cos_2lat - 0.00028e-3 * h);
    const double zwd = 0.002277 * (1255.0 / t_k + 0.05) * e_hpa;
    return zhd + zwd;
}

double fsw_tropo_slant_m(int model, double zenith_m, double sin_el)
{
    if (model != FSW_TROPO_SAASTAMOINEN) {
        const double s = sin_el > 0.0 ? sin_el : 0.0;
        return zenith_m * 1.001 / fsw_sqrt(0.002001 + s * s);
    }
    return zenith_m / (sin_el > FSW_SIN_3_DEG ? sin_el : FSW_SIN_3_DEG);
}

double fsw_tropo_saastamoinen_m(double lat, double height_m, double el, double max_height_m)
{
    const double el_min = 3.0 * FSW_PI_DOUBLE / 180.0;
    return fsw_tropo_slant_m(FSW_TROPO_SAASTAMOINEN,
                             fsw_tropo_zenith_m(FSW_TROPO_SAASTAMOINEN, fsw_sin(lat), height_m, max_height_m),
                             fsw_sin(el > el_min ? el : el_min));
}

double fsw_tropo_m(double height_m, double el, double max_height_m)
{
    return fsw_tropo_slant_m(FSW_TROPO_SIMPLE, fsw_tropo_zenith_m(FSW_TROPO_SIMPLE, 0.0, height_m, max_height_m),
                             fsw_sin(el > 0.0 ? el : 0.0));
}
