// Shared helpers for the sim/gnss tests: error-message checks, tolerances, data paths.
// Include this header LAST: cmocka.h defines a macro fail() that clashes with std::basic_ios::fail, so every
// standard and Eigen header must be seen before it.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "gnss/constellation_glonass_nominal.hpp"
#include "gnss/constellation_gps_nominal.hpp"
#include "gnss/ephemeris_store.hpp"
#include "gnss/input_error.hpp"
#include <memory>

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
extern "C" {
#include <cmocka.h>
}

namespace gnss_test {

inline std::string data_path(const std::string& file) { return std::string(SEPNAV_GNSS_DATA_DIR) + "/" + file; }

// Nominal GPS and GLONASS with drawn satellite clocks, and their ephemerides over [t0 + from_s, t0 + to_s].
struct GnssWorld {
    sepnav::Constellation gps, glo;
    std::unique_ptr<sepnav::EphemerisStore> store;
};

inline GnssWorld make_world(const sepnav::GpsTime& t0, double from_s, double to_s, std::uint64_t gps_clock_seed,
                            std::uint64_t glo_clock_seed, const sepnav::EphemerisStoreOptions& opt = {})
{
    GnssWorld x;
    x.gps = sepnav::load_gps_nominal(data_path("gps-nominal-24-slots.csv"));
    sepnav::draw_satellite_clocks(x.gps, gps_clock_seed);
    x.glo = sepnav::make_glonass_nominal();
    sepnav::draw_satellite_clocks(x.glo, glo_clock_seed);
    x.store = std::make_unique<sepnav::EphemerisStore>(x.gps, x.glo, sepnav::gps_add_s(t0, from_s),
                                                       sepnav::gps_add_s(t0, to_s), opt);
    return x;
}

// Runs f, which must throw GnssInputError whose message contains every one of `parts`.
inline void expect_input_error(const std::function<void()>& f, std::initializer_list<std::string> parts)
{
    try {
        f();
    } catch (const sepnav::GnssInputError& e) {
        const std::string msg = e.what();
        for (const std::string& p : parts) {
            if (msg.find(p) == std::string::npos) {
                std::fprintf(stderr, "error message '%s' lacks '%s'\n", msg.c_str(), p.c_str());
                fail();
            }
        }
        return;
    }
    std::fprintf(stderr, "expected a GnssInputError containing '%s'\n", parts.begin()->c_str());
    fail();
}

inline void assert_near(double actual, double expected, double tol, const char* what)
{
    if (!(std::fabs(actual - expected) <= tol)) {
        std::fprintf(stderr, "%s: got %.12g, expected %.12g (tol %.3g)\n", what, actual, expected, tol);
        fail();
    }
}

}  // namespace gnss_test
