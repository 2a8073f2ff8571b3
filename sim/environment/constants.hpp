// Physical and geodetic constants used by the simulator, each with its source.
// WGS-84 and IS-GPS-200 values as collected in docs/dynamics.md (reference: NIMA TR8350.2, IS-GPS-200N,
// GLONASS ICD edition 5.1 for PZ-90, the Galileo OS SIS ICD and BDS-SIS-ICD-B1I 3.0).
#pragma once

namespace sepnav::constants {

// WGS-84 (NIMA TR8350.2)
inline constexpr double kWgs84A = 6378137.0;                  // semi-major axis, m
inline constexpr double kWgs84InvF = 298.257223563;           // inverse flattening
inline constexpr double kWgs84F = 1.0 / kWgs84InvF;
inline constexpr double kWgs84E2 = kWgs84F * (2.0 - kWgs84F); // first eccentricity squared
inline constexpr double kEarthGm = 3.986004418e14;            // m^3/s^2 (WGS-84 / EGM)
inline constexpr double kEarthJ2 = 1.0826298e-3;              // second zonal harmonic (WGS-84)
inline constexpr double kEarthRate = 7.2921151467e-5;         // rad/s (WGS-84, IS-GPS-200)

// IS-GPS-200 user-algorithm values (20.3.3.4.3)
inline constexpr double kGpsGm = 3.986005e14;                 // m^3/s^2
inline constexpr double kGpsF = -4.442807633e-10;             // relativistic constant F, s/m^0.5

// PZ-90 (GLONASS ICD 5.1, 3.1.3)
inline constexpr double kPz90Gm = 398600.4418e9;              // m^3/s^2
inline constexpr double kPz90A = 6378136.0;                   // m
inline constexpr double kPz90J2 = 1082625.75e-9;              // (C20 = -J2)
inline constexpr double kPz90Rate = 7.292115e-5;              // rad/s

// Galileo user-algorithm values (Galileo OS SIS ICD 5.1.1; F as in its satellite clock correction)
inline constexpr double kGalGm = 3.986004418e14;              // m^3/s^2
inline constexpr double kGalEarthRate = 7.2921151467e-5;      // rad/s
inline constexpr double kGalF = -4.442807309e-10;             // relativistic constant F = -2 sqrt(mu) / c^2, s/m^0.5

// BeiDou CGCS2000 (BDS-SIS-ICD-B1I 5.2.4.10); the ellipsoid differs from WGS-84 only in f (0.1 mm in b).
inline constexpr double kBdsGm = 3.986004418e14;              // m^3/s^2
inline constexpr double kBdsEarthRate = 7.2921150e-5;         // rad/s (1.467e-12 rad/s below the WGS-84 value)
inline constexpr double kBdsF = -4.442807309e-10;             // -2 sqrt(mu) / c^2, s/m^0.5
inline constexpr double kCgcs2000A = 6378137.0;               // semi-major axis, m
inline constexpr double kCgcs2000InvF = 298.257222101;        // inverse flattening
inline constexpr double kCgcs2000F = 1.0 / kCgcs2000InvF;

inline constexpr double kSpeedOfLight = 299792458.0;          // m/s
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

// Signals (IS-GPS-200 3.3.1.6, GLONASS ICD 3.3.1.6; E1 and B1I carriers: Galileo OS SIS ICD 2, BDS-SIS-ICD-B1I 3)
inline constexpr double kGpsL1Hz = 1575.42e6;
inline constexpr double kGalE1Hz = 1575.42e6;
inline constexpr double kBdsB1IHz = 1561.098e6;
inline constexpr double kBdsB1CHz = 1575.42e6;  // BDS-SIS-ICD-B1C 1.0: GPS L1's carrier
inline constexpr double kGloL1BaseHz = 1602.0e6;
inline constexpr double kGloL1StepHz = 0.5625e6;
inline constexpr double kSecondsPerWeek = 604800.0;

// System time scales against GPS time (the simulator's internal scale), whole weeks and seconds by definition;
// the broadcast sub-microsecond offsets (GGTO, A0GPS) come on top.
// GST (Galileo OS SIS ICD 5.1.2): starts 1999-08-22 00:00:00 GPS time (GPS week 1024), steered to GPST with no
// offset in seconds of week, so GST week = GPS week - 1024 and the seconds of week are GPS's.
inline constexpr int kGstWeekOffset = 1024;
// BDT (BDS-SIS-ICD-B1I, time system): starts 2006-01-01 00:00:00 UTC, when GPS - UTC was 14 s (GPS week 1356,
// 14 s of week), has no leap seconds, so BDT = GPST - 14 s and BDT week = GPS week - 1356.
inline constexpr int kBdtWeekOffset = 1356;
inline constexpr double kGpstMinusBdtS = 14.0;

}  // namespace sepnav::constants
