#include "gnss/gps_time.hpp"

#include <cmath>
#include <string>

#include "environment/constants.hpp"
#include "gnss/input_error.hpp"

namespace sepnav {

namespace {


struct LeapStep {
    int year, month, day, gps_minus_utc;
};
// Dates at which GPS-UTC stepped (IERS Bulletin C). GPS-UTC was 0 at the GPS epoch 1980-01-06.
constexpr LeapStep kLeaps[] = {
    {1981, 7, 1, 1},  {1982, 7, 1, 2},  {1983, 7, 1, 3},  {1985, 7, 1, 4},  {1988, 1, 1, 5},  {1990, 1, 1, 6},
    {1991, 1, 1, 7},  {1992, 7, 1, 8},  {1993, 7, 1, 9},  {1994, 7, 1, 10}, {1996, 1, 1, 11}, {1997, 7, 1, 12},
    {1999, 1, 1, 13}, {2006, 1, 1, 14}, {2009, 1, 1, 15}, {2012, 7, 1, 16}, {2015, 7, 1, 17}, {2017, 1, 1, 18},
};

void check_calendar(int year, int month, int day, int hour, int minute, double second)
{
    if (month < 1 || month > 12 || day < 1 || day > 31 || hour < 0 || hour > 23 || minute < 0 || minute > 59 ||
        !(second >= 0.0 && second < 61.0))
        throw GnssInputError("calendar date " + std::to_string(year) + "-" + std::to_string(month) + "-" +
                             std::to_string(day) + " " + std::to_string(hour) + ":" + std::to_string(minute) +
                             ":" + std::to_string(second) + " is not a valid date/time");
}

}  // namespace

// Era/day-of-era decomposition of the proleptic Gregorian calendar (400-year eras of 146097 days).
long days_since_1970(int y, int m, int d)
{
    y -= m <= 2 ? 1 : 0;
    const long era = (y >= 0 ? y : y - 399) / 400;
    const long yoe = y - era * 400;
    const long doy = (153L * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + doe - 719468;
}


namespace {
// GPS-UTC on the UTC day d (days since 1970-01-01).
int gps_minus_utc_on_day(long d)
{
    int offset = 0;
    for (const LeapStep& s : kLeaps)
        if (d >= days_since_1970(s.year, s.month, s.day)) offset = s.gps_minus_utc;
    return offset;
}
}  // namespace

int gps_minus_utc_s(int year, int month, int day) { return gps_minus_utc_on_day(days_since_1970(year, month, day)); }

int gps_minus_utc_at(const GpsTime& t)
{
    // At the GPS date first, then at the UTC date that offset gives (they differ only in the seconds after a
    // leap second's midnight).
    auto day_of = [](const GpsTime& g) {
        return static_cast<long>(g.week) * 7 + static_cast<long>(std::floor(g.tow_s / 86400.0)) +
               days_since_1970(1980, 1, 6);
    };
    const int first = gps_minus_utc_on_day(day_of(t));
    return gps_minus_utc_on_day(day_of(gps_add_s(t, -first)));
}

GpsTime gps_from_calendar(int year, int month, int day, int hour, int minute, double second)
{
    check_calendar(year, month, day, hour, minute, second);
    const long days = days_since_1970(year, month, day) - days_since_1970(1980, 1, 6);
    if (days < 0)
        throw GnssInputError("date " + std::to_string(year) + "-" + std::to_string(month) + "-" +
                             std::to_string(day) + " is before the GPS epoch 1980-01-06");
    GpsTime t;
    t.week = static_cast<int>(days / 7);
    t.tow_s = static_cast<double>(days % 7) * 86400.0 + hour * 3600.0 + minute * 60.0 + second;
    return t;
}

GpsTime gps_from_utc(int year, int month, int day, int hour, int minute, double second)
{
    const GpsTime t = gps_from_calendar(year, month, day, hour, minute, second);
    return gps_add_s(t, static_cast<double>(gps_minus_utc_s(year, month, day)));
}

double gps_julian_date(const GpsTime& t)
{
    return 2444244.5 + static_cast<double>(t.week) * 7.0 + t.tow_s / 86400.0;
}

}  // namespace sepnav
