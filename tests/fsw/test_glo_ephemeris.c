/* GLONASS ephemeris against an independent integration made here in inertial axes (the same forces written in a
 * non-rotating frame, 1 s RK4 steps) and the ICD clock convention. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <math.h>
#include <cmocka.h>

#include "fsw/fsw_constants.h"
#include "fsw/fsw_ephemeris.h"

static fsw_glo_ephemeris_t base_eph(void)
{
    fsw_glo_ephemeris_t e = {0};
    e.slot = 5;
    e.freq_channel = 1;
    e.week = 2300;
    e.tb_tow_s = 302400.0;
    /* A plausible GLONASS state: radius 25508 km, inclination ~64.8 deg, ECEF velocity. */
    const double r = 25508.0e3, vi = sqrt(FSW_PZ90_GM / r), inc = 64.8 * 3.14159265358979 / 180.0;
    e.pos_m[0] = r * 0.6;
    e.pos_m[1] = r * 0.8;
    e.pos_m[2] = 0.0;
    /* inertial velocity perpendicular to r in the inclined plane, then minus w x r */
    const double vin[3] = {-0.8 * vi * cos(inc), 0.6 * vi * cos(inc), vi * sin(inc)};
    e.vel_m_s[0] = vin[0] + FSW_PZ90_OMEGA_E * e.pos_m[1];
    e.vel_m_s[1] = vin[1] - FSW_PZ90_OMEGA_E * e.pos_m[0];
    e.vel_m_s[2] = vin[2];
    e.acc_m_s2[0] = 1.86264514923096e-6;
    e.acc_m_s2[1] = -9.31322574615479e-7;
    e.acc_m_s2[2] = -2.79396772384644e-6;
    e.tau_n_s = 1.2e-5;
    e.gamma_n = 9.09494701772928e-13;
    e.tau_gps_s = -3.5e-8;
    return e;
}

typedef struct {
    double y[6];
} istate_t;

static void inertial_deriv(double t, const double y[6], const double acc_e[3], double dy[6])
{
    const double r2 = y[0] * y[0] + y[1] * y[1] + y[2] * y[2], r = sqrt(r2);
    const double mu = FSW_PZ90_GM;
    const double k = 1.5 * FSW_PZ90_J2 * mu * FSW_PZ90_A * FSW_PZ90_A / (r2 * r2 * r);
    const double zz = 5.0 * y[2] * y[2] / r2;
    /* The broadcast acceleration is constant in the Earth-fixed axes, so it turns with the Earth here. */
    const double th = FSW_PZ90_OMEGA_E * t;
    const double ai[3] = {cos(th) * acc_e[0] - sin(th) * acc_e[1], sin(th) * acc_e[0] + cos(th) * acc_e[1], acc_e[2]};
    dy[0] = y[3];
    dy[1] = y[4];
    dy[2] = y[5];
    dy[3] = -mu / (r2 * r) * y[0] - k * y[0] * (1.0 - zz) + ai[0];
    dy[4] = -mu / (r2 * r) * y[1] - k * y[1] * (1.0 - zz) + ai[1];
    dy[5] = -mu / (r2 * r) * y[2] - k * y[2] * (3.0 - zz) + ai[2];
}

/* Reference ECEF state at tb + dt: to inertial axes (coinciding with Earth-fixed at tb), integrate, back. */
static void reference_state(const fsw_glo_ephemeris_t *e, double dt, double pos[3], double vel[3])
{
    const double w = FSW_PZ90_OMEGA_E;
    double y[6] = {e->pos_m[0], e->pos_m[1], e->pos_m[2], e->vel_m_s[0] - w * e->pos_m[1],
                   e->vel_m_s[1] + w * e->pos_m[0], e->vel_m_s[2]};
    const double acc[3] = {(double)(float)e->acc_m_s2[0], (double)(float)e->acc_m_s2[1], (double)(float)e->acc_m_s2[2]};
    const int n = (int)fabs(dt);
    const double h = (n > 0) ? dt / n : 0.0;
    double t = 0.0;
    for (int s = 0; s < n; ++s) {
        double k1[6], k2[6], k3[6], k4[6], yt[6];
        inertial_deriv(t, y, acc, k1);
        for (int i = 0; i < 6; ++i) yt[i] = y[i] + 0.5 * h * k1[i];
        inertial_deriv(t + 0.5 * h, yt, acc, k2);
        for (int i = 0; i < 6; ++i) yt[i] = y[i] + 0.5 * h * k2[i];
        inertial_deriv(t + 0.5 * h, yt, acc, k3);
        for (int i = 0; i < 6; ++i) yt[i] = y[i] + h * k3[i];
        inertial_deriv(t + h, yt, acc, k4);
        for (int i = 0; i < 6; ++i) y[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
        t += h;
    }
    const double th = w * dt;
    pos[0] = cos(th) * y[0] + sin(th) * y[1];
    pos[1] = -sin(th) * y[0] + cos(th) * y[1];
    pos[2] = y[2];
    const double vi[3] = {cos(th) * y[3] + sin(th) * y[4], -sin(th) * y[3] + cos(th) * y[4], y[5]};
    vel[0] = vi[0] + w * pos[1];
    vel[1] = vi[1] - w * pos[0];
    vel[2] = vi[2];
}

static void test_glo_state_matches_inertial_integration(void **state)
{
    (void)state;
    fsw_glo_ephemeris_t e = base_eph();
    assert_int_equal(fsw_glo_eph_check(&e), FSW_OK);
    fsw_glo_eph_slot_t s;
    fsw_glo_eph_pack(&e, &s);
    const double dts[] = {-900.0, -317.5, 0.0, 45.0, 600.0, 900.0};
    for (unsigned k = 0; k < sizeof dts / sizeof dts[0]; ++k) {
        fsw_gps_time_t t = {2300, e.tb_tow_s + dts[k]};
        fsw_sat_state_t st;
        double p[3], v[3];
        assert_int_equal(fsw_glo_sat_state(&s, t, &st), FSW_OK);
        reference_state(&e, dts[k], p, v);
        for (int c = 0; c < 3; ++c) {
            assert_true(fabs(st.pos_m[c] - p[c]) < 0.01);
            assert_true(fabs(st.vel_m_s[c] - v[c]) < 1e-5);
        }
        /* Clock: satellite minus GPS time = -tau_n + gamma_n (t - tb) - tau_gps (ICD 3.3.3, contract sign). */
        const double clk = -e.tau_n_s + (double)(float)e.gamma_n * dts[k] - e.tau_gps_s;
        assert_true(fabs(st.clock_s - clk) < 1e-15);
    }
}

static void test_glo_age_window_is_configurable(void **state)
{
    (void)state;
    fsw_glo_ephemeris_t e = base_eph();
    fsw_glo_eph_slot_t s;
    fsw_glo_eph_pack(&e, &s);
    double age;
    fsw_gps_time_t t = {2300, e.tb_tow_s + 900.0};
    assert_int_equal(fsw_glo_eph_age(&s, t, 900.0, &age), FSW_OK);
    t.tow_s += 0.5;
    assert_int_equal(fsw_glo_eph_age(&s, t, 900.0, &age), FSW_E_EPH_STALE);
    assert_int_equal(fsw_glo_eph_age(&s, t, 1800.0, &age), FSW_OK);
    assert_true(fabs(age - 900.5) < 1e-9);
    /* Far outside any window the integration itself refuses instead of running for hours. */
    fsw_gps_time_t far = {2301, e.tb_tow_s};
    fsw_sat_state_t st;
    assert_int_equal(fsw_glo_sat_state(&s, far, &st), FSW_E_EPH_STALE);
    assert_int_equal(fsw_glo_sat_state(0, far, &st), FSW_E_NULL);
    assert_int_equal(fsw_glo_eph_age(0, far, 900.0, &age), FSW_E_NULL);
}

static void test_glo_check_rejects_each_bad_field(void **state)
{
    (void)state;
    fsw_glo_ephemeris_t e = base_eph();
    assert_int_equal(fsw_glo_eph_check(0), FSW_E_NULL);
    e.pos_m[1] = NAN;
    assert_int_equal(fsw_glo_eph_check(&e), FSW_E_NOT_FINITE);
    e = base_eph();
    e.tau_n_s = INFINITY;
    assert_int_equal(fsw_glo_eph_check(&e), FSW_E_NOT_FINITE);
    e = base_eph();
    e.slot = 25;
    assert_int_equal(fsw_glo_eph_check(&e), FSW_E_RANGE);
    e = base_eph();
    e.freq_channel = 7;
    assert_int_equal(fsw_glo_eph_check(&e), FSW_E_RANGE);
    e = base_eph();
    e.health = 1;
    assert_int_equal(fsw_glo_eph_check(&e), FSW_E_EPH_UNHEALTHY);
    e = base_eph();
    e.pos_m[0] = 1.0e6; /* radius about 20 000 km: no GLONASS orbit */
    e.pos_m[1] = 1.0e6;
    assert_int_equal(fsw_glo_eph_check(&e), FSW_E_RANGE);
    e = base_eph();
    e.vel_m_s[2] = 9000.0;
    assert_int_equal(fsw_glo_eph_check(&e), FSW_E_RANGE);
    e = base_eph();
    e.acc_m_s2[2] = 1.0;
    assert_int_equal(fsw_glo_eph_check(&e), FSW_E_RANGE);
    e = base_eph();
    e.tau_n_s = 0.01;
    assert_int_equal(fsw_glo_eph_check(&e), FSW_E_RANGE);
    e = base_eph();
    e.tb_tow_s = -1.0;
    assert_int_equal(fsw_glo_eph_check(&e), FSW_E_RANGE);
}

/* The optional integration node changes the cost, never the answer: any sequence of times (forward at 1 Hz,
 * backwards, jumps across tb, another ephemeris in the same node, a garbage node) gives bit-identical states. */
static void test_glo_node_gives_bit_identical_states(void **state)
{
    (void)state;
    fsw_glo_ephemeris_t e = base_eph();
    fsw_glo_eph_slot_t a, b;
    fsw_glo_eph_pack(&e, &a);
    e.slot = 6;
    e.pos_m[0] += 1000.0;
    fsw_glo_eph_pack(&e, &b);
    fsw_glo_node_t node;
    unsigned char *raw = (unsigned char *)&node;
    for (size_t i = 0; i < sizeof node; ++i) {
        raw[i] = (unsigned char)(0xA5u ^ i); /* any content is safe */
    }
    static const double offsets[] = {-900.0, -899.3, -600.0, -59.99, -60.0, 0.0, 0.4, 1.4, 59.9, 60.0, 61.0,
                                     300.0, 299.0, 900.0, -120.0, 120.0, 842.25};
    int evaluations = 0, steps_saved = 0;
    for (int pass = 0; pass < 3; ++pass) {
        for (size_t i = 0; i < sizeof offsets / sizeof offsets[0]; ++i) {
            for (int j = 0; j < 40; ++j) { /* 1 Hz runs from each offset */
                const fsw_glo_eph_slot_t *s = (pass == 1 && (j % 7) == 3) ? &b : &a;
                const fsw_gps_time_t t = {s->week, s->tb_tow_s + offsets[i] + (double)j};
                fsw_sat_state_t plain, cached;
                const int32_t before = node.k;
                assert_int_equal(fsw_glo_sat_state(s, t, &plain), FSW_OK);
                assert_int_equal(fsw_glo_sat_state_node(s, t, &node, &cached), FSW_OK);
                assert_memory_equal(&plain, &cached, sizeof plain);
                if (node.k == before && before != 0) {
                    ++steps_saved;
                }
                ++evaluations;
            }
        }
    }
    assert_true(evaluations > 2000);
    assert_true(steps_saved > evaluations / 2); /* the node is actually reused */
    fsw_sat_state_t st;
    assert_int_equal(fsw_glo_sat_state_node(0, (fsw_gps_time_t){a.week, a.tb_tow_s}, &node, &st), FSW_E_NULL);
}

static void test_glo_carrier_follows_the_fdma_channel(void **state)
{
    (void)state;
    assert_true(fabs(fsw_glo_l1_hz(0) - 1602.0e6) < 1e-3);
    assert_true(fabs(fsw_glo_l1_hz(-7) - (1602.0e6 - 7 * 562.5e3)) < 1e-3);
    assert_true(fabs(fsw_glo_l1_hz(6) - (1602.0e6 + 6 * 562.5e3)) < 1e-3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_glo_state_matches_inertial_integration),
        cmocka_unit_test(test_glo_age_window_is_configurable),
        cmocka_unit_test(test_glo_check_rejects_each_bad_field),
        cmocka_unit_test(test_glo_node_gives_bit_identical_states),
        cmocka_unit_test(test_glo_carrier_follows_the_fdma_channel),
    };
    return cmocka_run_group_tests_name("fsw_glo_ephemeris", tests, NULL, NULL);
}
