/* Physical and system constants, each with its source. Plain macros: no storage, usable in constant expressions. */
#ifndef FSW_CONSTANTS_H
#define FSW_CONSTANTS_H

#define FSW_C_M_S 299792458.0                 /* speed of light, m/s (IS-GPS-200 20.3.4.3) */
#define FSW_SECONDS_PER_WEEK 604800.0

/* GPS broadcast orbit (IS-GPS-200 Table 20-IV) */
#define FSW_GPS_GM 3.986005e14                /* m^3/s^2 */
#define FSW_GPS_OMEGA_E 7.2921151467e-5       /* WGS-84 Earth rotation rate, rad/s */
#define FSW_GPS_F (-4.442807633e-10)          /* relativistic clock constant F = -2 sqrt(GM)/c^2, s/m^0.5 */
#define FSW_GPS_L1_HZ 1575.42e6

/* WGS-84 ellipsoid (NIMA TR8350.2) */
#define FSW_WGS84_A 6378137.0
#define FSW_WGS84_F (1.0 / 298.257223563)
#define FSW_WGS84_B 6356752.3142              /* polar semi-minor axis, m: the lowest ground */

/* PZ-90 (GLONASS ICD edition 5.1, section 3.1.3 / Appendix A.3.1.2) */
#define FSW_PZ90_GM 398600.4418e9             /* m^3/s^2 */
#define FSW_PZ90_A 6378136.0                  /* m */
#define FSW_PZ90_J2 1082625.75e-9             /* second zonal harmonic */
#define FSW_PZ90_OMEGA_E 7.292115e-5          /* rad/s */
#define FSW_GLO_L1_BASE_HZ 1602.0e6           /* L1 FDMA: f = 1602 MHz + k * 562.5 kHz */
#define FSW_GLO_L1_STEP_HZ 562.5e3

/* Galileo (OS SIS ICD issue 2.0, 5.1.1 and Table 59; E1 carrier 2.3) */
#define FSW_GAL_GM 3.986004418e14             /* m^3/s^2 */
#define FSW_GAL_OMEGA_E 7.2921151467e-5       /* rad/s */
#define FSW_GAL_F (-4.442807309e-10)          /* -2 sqrt(GM)/c^2, s/m^0.5 */
#define FSW_GAL_E1_HZ 1575.42e6
#define FSW_GST_WEEK_OFFSET 1024              /* GST week = GPS week - 1024; GST seconds = GPS seconds (5.1.2) */

/* BeiDou (BDS-SIS-ICD-B1I 3.0, 3.2 CGCS2000, 5.2.4.12 user algorithm, B1I carrier 4.2) */
#define FSW_BDS_GM 3.986004418e14             /* m^3/s^2 */
#define FSW_BDS_OMEGA_E 7.2921150e-5          /* rad/s */
#define FSW_BDS_F (-4.442807309e-10)          /* -2 sqrt(GM)/c^2, s/m^0.5 */
#define FSW_BDS_B1I_HZ 1561.098e6
#define FSW_BDS_B1C_HZ 1575.42e6 /* BDS-SIS-ICD-B1C 1.0: GPS L1's carrier */
#define FSW_BDT_WEEK_OFFSET 1356              /* BDT week = GPS week - 1356 (BDT epoch 2006-01-01 UTC) */
#define FSW_BDT_GPST_S 14.0                   /* BDT = GPST - 14 s (the leap seconds between the two epochs) */
#define FSW_BDS_GEO_INCL_RAD (-0.0872664625997164788) /* -5 deg: R_X of the GEO satellites' broadcast frame */

#endif
