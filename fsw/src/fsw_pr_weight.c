/* Elevation-dependent pseudorange variance (ground receivers).
 *
 *   sigma^2(el) = a^2 + b^2 / sin(el) + (t / (sin(el) + 0.1))^2 + (k I)^2
 *
 * a^2 + b^2 / sin(el) is the shape of RTKLIB 2.4.2's code error model (its `err` settings, with the ephemeris URA
 * and the code bias in a); (t / (sin(el) + 0.1))^2 the error of the Saastamoinen model it applies (RTKLIB's
 * ERR_SAAS, 0.3 m at the zenith), only while that troposphere is applied; (k I)^2 is the error of the
 * broadcast ionosphere model, a fraction k of the delay I it applies (RTKLIB's ERR_BRDCI, 0.5), so it follows the
 * time of day, the latitude and the obliquity as the delay does. Single point positioning with broadcast orbits is
 * dominated by an elevation-independent part (orbit and clock of the broadcast ephemeris, code noise: a), terms
 * that grow with the slant path (troposphere mapping, multipath: b) and the ionosphere's residual. GLONASS code
 * terms are FSW_GROUND_GLO_SIGMA_SCALE times larger (half the chip rate, as sigma_glo_scale). fsw_config.h
 * states the defaults' budget, docs/fsw.md when to use the model. */
#include "fsw_pr_weight.h"
#include "fsw/fsw_config.h"
#include "fsw_atmosphere.h"

double fsw_pr_variance_elevation(double a_m, double b_m, double sin_el, double iono_m, int glonass,
                                 int saastamoinen)
{
    const double s = sin_el > FSW_SIN_3_DEG ? sin_el : FSW_SIN_3_DEG;
    const double di = FSW_KLOBUCHAR_ERR_FRAC * iono_m;
    const double g = glonass ? FSW_GROUND_GLO_SIGMA_SCALE * FSW_GROUND_GLO_SIGMA_SCALE : 1.0;
    const double dt = saastamoinen ? FSW_SAAS_ERR_M / (s + 0.1) : 0.0;
    return g * (a_m * a_m + (b_m * b_m) / s) + dt * dt + di * di;
}
