/* The configuration table (issue 13 item 2): one table drives the validator and the descriptions. Every member of
 * fsw_nav_config_t is in it, the defaults pass it, every field is refused just outside its bounds and accepted at
 * them, every rule between fields is enforced, the setters check like the validator, fsw_nav_init never rewrites the
 * caller's configuration (the fix's radius band is derived, not stored in it), and fsw_lsq_options_check applies the
 * same bounds to the solver's settings. Portable: host, qemu-arm, qemu-mips. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "fsw/fsw_config_table.h"
#include "fsw/fsw_constants.h"
#include "fsw/fsw_nav.h"

static fsw_nav_state_t g_st;

static void test_config_table_keys_bounds_and_defaults(void **state)
{
    (void)state;
    const int n = fsw_config_field_count();
    assert_true(n >= 45);
    fsw_nav_config_t d;
    fsw_nav_config_default(&d);
    fsw_config_fault_t fault = {7, 7};
    assert_int_equal(fsw_nav_config_check(&d, &fault), FSW_OK);
    assert_int_equal(fault.field, -1);
    assert_int_equal(fault.rule, -1);
    for (int i = 0; i < n; ++i) {
        const fsw_config_field_t *f = fsw_config_field(i);
        assert_non_null(f);
        assert_true(strlen(f->key) > 0 && f->meaning != NULL && strlen(f->meaning) > 10 && f->unit != NULL);
        for (const char *c = f->key; *c; ++c) {
            assert_true((*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '_');
        }
        for (int j = 0; j < i; ++j) {
            assert_string_not_equal(f->key, fsw_config_field(j)->key);
        }
        assert_true(f->lo < f->hi);
        assert_true((double)(float)f->lo == f->lo && (double)(float)f->hi == f->hi); /* the validator's floats */
        assert_true(f->type == FSW_FIELD_DOUBLE || f->type == FSW_FIELD_INT);
        assert_true(f->offset + (f->type == FSW_FIELD_INT ? sizeof(int) : sizeof(double)) <= sizeof(fsw_nav_config_t));
        /* the key finds the field, also without a terminator */
        char buf[64];
        const size_t len = strlen(f->key);
        memcpy(buf, f->key, len);
        buf[len] = 'x';
        assert_int_equal(fsw_config_field_index(buf, len), i);
        assert_int_equal(fsw_config_field_index(buf, len + 1), -1);
        const double v = fsw_config_field_get(&d, i);
        assert_true(v >= f->lo && v <= f->hi);
    }
    assert_null(fsw_config_field(-1));
    assert_null(fsw_config_field(n));
    assert_int_equal(fsw_config_field_index("warp_s", 6), -1);
    assert_int_equal(fsw_config_field_index(NULL, 0), -1);
    assert_int_equal(fsw_nav_config_check(NULL, &fault), FSW_E_NULL);
}

/* Sorted by offset, the fields leave no hole in fsw_nav_config_t bigger than alignment padding: a member added to
 * the struct without a row in the table fails here. */
static void test_config_table_covers_every_member(void **state)
{
    (void)state;
    const int n = fsw_config_field_count();
    unsigned long end = 0;
    for (int done = 0; done < n; ++done) {
        int next = -1;
        for (int i = 0; i < n; ++i) {
            const fsw_config_field_t *f = fsw_config_field(i);
            if (f->offset >= end && (next < 0 || f->offset < fsw_config_field(next)->offset)) {
                next = i;
            }
        }
        assert_true(next >= 0);
        const fsw_config_field_t *f = fsw_config_field(next);
        const unsigned long size = f->type == FSW_FIELD_INT ? sizeof(int) : sizeof(double);
        if (f->offset - end >= size) {
            print_error("hole of %lu bytes before '%s' (offset %u): a member without a table row\n",
                        (unsigned long)f->offset - end, f->key, (unsigned)f->offset);
            fail();
        }
        end = f->offset + size;
    }
    assert_true(sizeof(fsw_nav_config_t) - end < sizeof(double));
}

/* Every field: NaN refused as not finite, a value just outside either bound refused as out of range, each naming
 * the field; the bounds themselves (where closed) accepted. */
static void test_config_every_field_refused_outside_its_bounds(void **state)
{
    (void)state;
    for (int i = 0; i < fsw_config_field_count(); ++i) {
        const fsw_config_field_t *f = fsw_config_field(i);
        fsw_nav_config_t c;
        fsw_config_fault_t fault;
        fsw_nav_config_default(&c);
        const double step = f->type == FSW_FIELD_INT ? 1.0 : (fabs(f->lo) > 1.0 ? fabs(f->lo) : 1.0) * 1e-9;
        const double hstep = f->type == FSW_FIELD_INT ? 1.0 : (fabs(f->hi) > 1.0 ? fabs(f->hi) : 1.0) * 1e-9;
        const double below = (f->flags & FSW_FIELD_LO_OPEN) ? f->lo : f->lo - step;
        const double above = (f->flags & FSW_FIELD_HI_OPEN) ? f->hi : f->hi + hstep;
        const double outside[2] = {below, above};
        for (int k = 0; k < 2; ++k) {
            unsigned char *p = (unsigned char *)&c + f->offset;
            if (f->type == FSW_FIELD_INT) {
                *(int *)(void *)p = (int)outside[k];
            } else {
                *(double *)(void *)p = outside[k];
            }
            assert_int_equal(fsw_nav_config_check(&c, &fault), FSW_E_RANGE);
            assert_int_equal(fault.field, i);
            assert_int_equal(fault.rule, -1);
            assert_int_equal(fsw_nav_init(&g_st, &c), FSW_E_RANGE);
            fsw_nav_config_t before = c;
            assert_int_equal(fsw_config_field_set(&c, i, outside[k]), FSW_E_RANGE);
            assert_memory_equal(&before, &c, sizeof c);
            if (f->type == FSW_FIELD_DOUBLE) {
                *(double *)(void *)p = NAN;
                assert_int_equal(fsw_nav_config_check(&c, &fault), FSW_E_NOT_FINITE);
                assert_int_equal(fault.field, i);
                assert_int_equal(fsw_config_field_set(&c, i, INFINITY), FSW_E_NOT_FINITE);
            }
            fsw_nav_config_default(&c);
        }
        if (f->type == FSW_FIELD_INT) {
            assert_int_equal(fsw_config_field_set(&c, i, f->lo + 0.5), FSW_E_RANGE);
        }
        /* a closed end is a valid value for the field itself (rules between fields aside) */
        fsw_nav_config_default(&c);
        if (!(f->flags & FSW_FIELD_HI_OPEN)) {
            assert_int_equal(fsw_config_field_set(&c, i, f->hi), FSW_OK);
            assert_true(fsw_config_field_get(&c, i) == f->hi);
        }
        if (!(f->flags & FSW_FIELD_LO_OPEN)) {
            assert_int_equal(fsw_config_field_set(&c, i, f->lo), FSW_OK);
            assert_true(fsw_config_field_get(&c, i) == f->lo);
        }
    }
}

static void test_config_rules_between_fields(void **state)
{
    (void)state;
    assert_int_equal(fsw_config_rule_count(), 5);
    for (int r = 0; r < fsw_config_rule_count(); ++r) {
        const fsw_config_rule_t *rule = fsw_config_rule(r);
        fsw_nav_config_t c;
        fsw_config_fault_t fault;
        fsw_nav_config_default(&c);
        if (rule->kind == FSW_RULE_ANY) {
            /* every field of the range off; one of them back on satisfies the rule again */
            for (int k = rule->a; k <= rule->b; ++k) {
                assert_int_equal(fsw_config_field_set(&c, k, 0.0), FSW_OK);
            }
            fsw_nav_config_t one = c;
            assert_int_equal(fsw_config_field_set(&one, rule->b, 1.0), FSW_OK);
            assert_int_equal(fsw_nav_config_check(&one, &fault), FSW_OK);
        } else {
            /* a just above b (LE), or equal to b (LT) */
            const double b = fsw_config_field_get(&c, rule->b);
            assert_int_equal(fsw_config_field_set(&c, rule->a, rule->kind == FSW_RULE_LT ? b : b + 1.0), FSW_OK);
        }
        assert_int_equal(fsw_nav_config_check(&c, &fault), FSW_E_RANGE);
        assert_int_equal(fault.rule, r);
        assert_int_equal(fault.field, rule->a);
        assert_int_equal(fsw_nav_init(&g_st, &c), FSW_E_RANGE);
    }
    assert_null(fsw_config_rule(5));
    assert_null(fsw_config_rule(-1));
}

static void test_config_set_by_key(void **state)
{
    (void)state;
    fsw_nav_config_t c;
    fsw_nav_config_default(&c);
    assert_int_equal(fsw_nav_config_set(&c, "gdop_max", 20.5), FSW_OK);
    assert_true(c.lsq.gdop_max == 20.5);
    assert_int_equal(fsw_nav_config_set(&c, "tropo_model", 1.0), FSW_OK);
    assert_int_equal(c.lsq.tropo_model, FSW_TROPO_SAASTAMOINEN);
    assert_int_equal(fsw_nav_config_set(&c, "cold_s", 200.0), FSW_OK);
    assert_true(c.mode_threshold_s[FSW_MODE_COLD] == 200.0);
    assert_int_equal(fsw_nav_config_set(&c, "gdop_max", 0.5), FSW_E_RANGE);
    assert_int_equal(fsw_nav_config_set(&c, "no_such_key", 1.0), FSW_E_RANGE);
    assert_int_equal(fsw_nav_config_set(&c, NULL, 1.0), FSW_E_RANGE);
    assert_int_equal(fsw_nav_config_set(NULL, "gdop_max", 2.0), FSW_E_NULL);
    assert_true(c.lsq.gdop_max == 20.5);
    assert_true(fsw_config_field_get(NULL, 0) == 0.0);
}

/* tracking.channels (key channels): 1..FSW_MAX_CHANNELS, default FSW_MAX_CHANNELS; 0 and FSW_MAX_CHANNELS + 1 are
 * refused naming the field, by the validator, fsw_nav_init and the setter. */
static void test_config_channels_bounds(void **state)
{
    (void)state;
    const int i = fsw_config_field_index("channels", 8);
    assert_true(i >= 0);
    const fsw_config_field_t *f = fsw_config_field(i);
    assert_int_equal(f->type, FSW_FIELD_INT);
    assert_true(f->lo == 1.0 && f->hi == (double)FSW_MAX_CHANNELS);
    assert_int_equal(f->offset, (unsigned)offsetof(fsw_nav_config_t, tracking.channels));
    fsw_nav_config_t c;
    fsw_config_fault_t fault;
    fsw_nav_config_default(&c);
    assert_int_equal(c.tracking.channels, FSW_MAX_CHANNELS);
    const int bad[2] = {0, FSW_MAX_CHANNELS + 1};
    for (int k = 0; k < 2; ++k) {
        fsw_nav_config_default(&c);
        c.tracking.channels = bad[k];
        assert_int_equal(fsw_nav_config_check(&c, &fault), FSW_E_RANGE);
        assert_int_equal(fault.field, i);
        assert_int_equal(fault.rule, -1);
        assert_int_equal(fsw_nav_init(&g_st, &c), FSW_E_RANGE);
        fsw_nav_config_default(&c);
        assert_int_equal(fsw_nav_config_set(&c, "channels", (double)bad[k]), FSW_E_RANGE);
        assert_int_equal(c.tracking.channels, FSW_MAX_CHANNELS);
    }
    assert_int_equal(fsw_nav_config_set(&c, "channels", 1.0), FSW_OK);
    assert_int_equal(fsw_nav_init(&g_st, &c), FSW_OK);
    assert_int_equal(fsw_nav_config_set(&c, "channels", 12.0), FSW_OK);
    assert_int_equal(c.tracking.channels, 12);
}

/* fsw_nav_init keeps the caller's configuration as given; the fix's radius band comes from max_alt_m into each
 * fix's prior (fsw_lsq_radius_band), so there is nothing for it to overwrite. */
static void test_config_init_never_rewrites_the_configuration(void **state)
{
    (void)state;
    fsw_nav_config_t c;
    fsw_nav_config_default(&c);
    c.max_alt_m = 800.0e3;
    c.lsq.gdop_max = 12.0;
    assert_int_equal(fsw_nav_init(&g_st, &c), FSW_OK);
    for (int i = 0; i < fsw_config_field_count(); ++i) {
        assert_true(fsw_config_field_get(&g_st.cfg, i) == fsw_config_field_get(&c, i));
    }
    double lo, hi;
    fsw_lsq_radius_band(800.0e3, &lo, &hi);
    assert_true(lo == FSW_WGS84_B - 1.5e5);
    assert_true(hi == FSW_WGS84_A + 800.0e3 + 5.0e5);
    fsw_lsq_prior_t pr;
    fsw_lsq_prior_default(&pr);
    fsw_lsq_radius_band(FSW_DEFAULT_MAX_ALT_M, &lo, &hi);
    assert_true(pr.min_radius_m == lo && pr.max_radius_m == hi);
    fsw_lsq_radius_band(0.0, 0, 0); /* tolerated */
}

/* The solver's own check reads the same table rows (lsq.*). */
static void test_config_lsq_options_check_uses_the_table(void **state)
{
    (void)state;
    for (int i = 0; i < fsw_config_field_count(); ++i) {
        const fsw_config_field_t *f = fsw_config_field(i);
        if (f->offset < offsetof(fsw_nav_config_t, lsq) ||
            f->offset >= offsetof(fsw_nav_config_t, lsq) + sizeof(fsw_lsq_options_t)) {
            continue;
        }
        fsw_lsq_options_t o;
        fsw_lsq_options_default(&o);
        assert_int_equal(fsw_lsq_options_check(&o), FSW_OK);
        unsigned char *p = (unsigned char *)&o + (f->offset - offsetof(fsw_nav_config_t, lsq));
        if (f->type == FSW_FIELD_INT) {
            *(int *)(void *)p = (int)f->hi + 1;
        } else {
            *(double *)(void *)p = f->hi * 2.0 + 1.0;
        }
        assert_int_equal(fsw_lsq_options_check(&o), FSW_E_RANGE);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_config_table_keys_bounds_and_defaults),
        cmocka_unit_test(test_config_table_covers_every_member),
        cmocka_unit_test(test_config_every_field_refused_outside_its_bounds),
        cmocka_unit_test(test_config_rules_between_fields),
        cmocka_unit_test(test_config_set_by_key),
        cmocka_unit_test(test_config_channels_bounds),
        cmocka_unit_test(test_config_init_never_rewrites_the_configuration),
        cmocka_unit_test(test_config_lsq_options_check_uses_the_table),
    };
    return cmocka_run_group_tests_name("fsw_config_table", tests, NULL, NULL);
}
