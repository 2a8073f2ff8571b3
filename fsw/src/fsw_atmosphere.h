/* Signal delays of the atmosphere for the least-squares model.
 *
 * Each model comes in two forms: the per-site and per-satellite parts the least squares uses (what depends on the
 * receiver alone is evaluated once per iteration, the satellite enters through the sine and cosine of its elevation
 * and azimuth, so no trigonometry of the look angles: issue 15), and the classic angle form, which is those parts
 * composed (tests, and callers with angles at hand). */
#ifndef FSW_ATMOSPHERE_H
#define FSW_ATMOSPHERE_H

#define FSW_SIN_3_DEG 0.052335956242943835 /* sin(3 deg): the floor of the 1/sin mapping and of the elevation weights */

/* Klobuchar L1 ionospheric delay in metres (IS-GPS-200 20.3.3.5.2.5). lat/lon of the user and az/el of the
 * satellite in radians, tow_s GPS seconds of week, alpha/beta the broadcast coefficients (s, s/semicircle^n). */
double fsw_klobuchar_m(double lat, double lon, double az, double el, double tow_s, const double alpha[4],
                       const double beta[4]);

/* The receiver's side of the Klobuchar model: geodetic latitude and longitude (rad) with their sines and cosines. */
typedef struct fsw_iono_site {
    double lat, lon, sin_lat, cos_lat, sin_lon, cos_lon;
} fsw_iono_site_t;

/* The same delay from the site and the azimuth by its sine and cosine (the model uses no other function of it). The
 * pierce point's cos(phi_i) and the geomagnetic cos((lam_i - 1.617) pi) come by the angle-sum identities from the
 * site's sines and cosines and short series of the pierce point's offsets (fsw_sincos_series), not by libm. */
double fsw_klobuchar_site_m(const fsw_iono_site_t *u, double sin_az, double cos_az, double el, double tow_s,
                            const double alpha[4], const double beta[4]);

/* Tropospheric delay in metres: 2.3 m zenith delay at sea level scaled by an exponential atmosphere (7 km scale
 * height) and the Black-Eisner mapping 1.001 / sqrt(0.002001 + sin^2 el) (RTCA DO-229 A.4.2.4); zero at or above
 * max_height_m, where the residual atmosphere delays the signal by well under a millimetre. */
double fsw_tropo_m(double height_m, double el, double max_height_m);

/* Saastamoinen tropospheric delay in metres: hydrostatic zenith delay 0.0022768 P / (1 - 0.00266 cos 2 lat -
 * 0.00028 h_km) and wet zenith delay 0.002277 (1255 / T + 0.05) e (Saastamoinen 1972; P, e in hPa, T in K) of the
 * standard atmosphere at the receiver height (P = 1013.25 (1 - 2.2557e-5 h)^5.2568, T = 288.15 - 0.0065 h held at
 * 216.65 K above the tropopause, relative humidity FSW_TROPO_REL_HUMIDITY (70 %) at every height as
 * RTKLIB's tropmodel takes it (no exp(-6.396e-4 h) decay: on the GEONET hour the decay left SepNav 17 mm above
 * RTKLIB in height), water vapour pressure by the Magnus-type formula), mapped by 1 / sin el (el held at >= 3 deg). Zero at or above max_height_m or where
 * the standard atmosphere has no pressure left (44.3 km). */
double fsw_tropo_saastamoinen_m(double lat, double height_m, double el, double max_height_m);

/* The two parts of either troposphere model (model FSW_TROPO_SIMPLE or FSW_TROPO_SAASTAMOINEN): the zenith delay of
 * the site (sin_lat: sine of the geodetic latitude, which Saastamoinen's cos 2 lat = 1 - 2 sin^2 lat needs; zero at
 * or above max_height_m), and the slant delay of a satellite at elevation sine sin_el from it (the model's mapping,
 * with its elevation floor). */
double fsw_tropo_zenith_m(int model, double sin_lat, double height_m, double max_height_m);
double fsw_tropo_slant_m(int model, double zenith_m, double sin_el);

#endif
