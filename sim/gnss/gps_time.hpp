// GPS system time as (full week, seconds of week). Differences are taken week and seconds apart so that a
// 1e-9 s resolution survives decades after the GPS epoch (a single double of seconds since 1980 would only
// resolve ~0.2 microseconds, i.e. ~1 mm of satellite motion).
#pragma once

#include <cmath>

namespace sepnav {

struct GpsTime {
    int week = 0;        // full GPS week number since 1980-01-06
    double tow_s = 0.0;  // seconds of week, [0, 604800)
};

inline constexpr double kSecondsPerGpsWeek = 604800.0;

// a - b in seconds. (Inline: the measurement generator calls these millions of times per trial.)
inline double gps_diff_s(const GpsTime& a, const GpsTime& b)
{
    return static_cast<double>(a.week - b.week) * kSecondsPerGpsWeek + (a.tow_s - b.tow_s);
}

// t + dt seconds, normalised so that 0 <= tow < 604800.
inline GpsTime gps_add_s(const GpsTime& t, double dt_s)
{
    GpsTime r = t;
    // Split dt into whole weeks first so tow stays small and exact.
    const double weeks = std::floor(dt_s / kSecondsPerGpsWeek);
    r.week += static_cast<int>(weeks);
    r.tow_s += dt_s - weeks * kSecondsPerGpsWeek;
    while (r.tow_s >= kSecondsPerGpsWeek) {
        r.tow_s -= kSecondsPerGpsWeek;
        ++r.week;
    }
    while (r.tow_s < 0.0) {
        r.tow_s += kSecondsPerGpsWeek;
        --r.week;
    }
    return r;
}

// GPS time of a UTC calendar instant, with the leap-second table GPS-UTC (IERS Bulletin C, 1981-2017: 18 s
// since 2017-01-01). Dates before 1980-01-06 are rejected with GnssInputError.
GpsTime gps_from_utc(int year, int month, int day, int hour, int minute, double second);
// GPS time of a calendar instant already in the GPS time scale (no leap seconds).
GpsTime gps_from_calendar(int year, int month, int day, int hour, int minute, double second);
// GPS-UTC in whole seconds at a UTC calendar date.
int gps_minus_utc_s(int year, int month, int day);
// GPS-UTC in whole seconds at a GPS time (the UTC date of that instant).
int gps_minus_utc_at(const GpsTime& t);
// Days from 1970-01-01 to a proleptic Gregorian calendar date.
long days_since_1970(int year, int month, int day);
// Julian date (days) of a GPS time expressed in the GPS scale (JD 2444244.5 at the GPS epoch).
double gps_julian_date(const GpsTime& t);

}  // namespace sepnav
