/* The elevation weight model of ground receivers (fsw_lsq_options_t.weight_model = FSW_WEIGHT_ELEVATION). */
#ifndef FSW_PR_WEIGHT_H
#define FSW_PR_WEIGHT_H

/* Pseudorange variance at elevation el, from sin(el), with the broadcast ionosphere delay iono_m applied to it and
 * (saastamoinen != 0) the Saastamoinen troposphere:
 *   sigma^2 = g (a^2 + b^2 / sin(el)) + [saastamoinen] (FSW_SAAS_ERR_M / (sin(el) + 0.1))^2
 *             + (FSW_KLOBUCHAR_ERR_FRAC iono_m)^2,
 * g = FSW_GROUND_GLO_SIGMA_SCALE^2 for a GLONASS satellite (glonass != 0), else 1; el held at >= 3 deg (the
 * Saastamoinen mapping's floor: below it the receiver would not track, and the variance stays finite). */
double fsw_pr_variance_elevation(double a_m, double b_m, double sin_el, double iono_m, int glonass,
                                 int saastamoinen);

#endif
