/* Configuration defaults, the validator of the configuration table, and state initialisation. */
#include <stddef.h>

#include "fsw/fsw_nav.h"
#include "fsw/fsw_constants.h"
#include "fsw_config_fields.h"
#include "fsw_math.h"
#include "fsw_nav_internal.h"

/* Radius band of GNSS orbits (GLONASS a ~25510 km, GPS ~26560 km, e up to ~0.02) used for the pseudorange band. */
#define GNSS_R_MIN_M 25.0e6
#define GNSS_R_MAX_M 27.2e6

void fsw_nav_config_default(fsw_nav_config_t *cfg)
{
    if (cfg == 0) {
        return;
    }
    fsw_nav_config_t c = {0};
    c.tracking.acq_cn0_dbhz = FSW_DEFAULT_ACQ_CN0_DBHZ;
    c.tracking.trk_cn0_dbhz = FSW_DEFAULT_TRK_CN0_DBHZ;
    c.tracking.acq_epochs = FSW_DEFAULT_ACQ_EPOCHS;
    c.tracking.lose_epochs = FSW_DEFAULT_LOSE_EPOCHS;
    c.tracking.channels = FSW_DEFAULT_CHANNELS;
    c.tracking.max_gap_s = FSW_DEFAULT_MAX_GAP_S;
    c.tracking.pr_jump_m = FSW_DEFAULT_PR_JUMP_M;
    c.tracking.max_doppler_rate_hz_s = FSW_DEFAULT_MAX_DOPPLER_RATE_HZ_S;
    c.tracking.doppler_jump_hz = FSW_DEFAULT_DOPPLER_JUMP_HZ;
    c.mode_threshold_s[FSW_MODE_HOT] = FSW_DEFAULT_HOT_S;
    c.mode_threshold_s[FSW_MODE_WARM] = FSW_DEFAULT_WARM_S;
    c.mode_threshold_s[FSW_MODE_COLD] = FSW_DEFAULT_COLD_S;
    c.fix_mode = FSW_MODE_HOT;
    c.use_gps = 1;
    c.use_glonass = 1;
    c.use_galileo = 1;
    c.use_beidou = 1;
    c.glo_max_age_s = FSW_DEFAULT_GLO_MAX_AGE_S;
    fsw_lsq_options_default(&c.lsq);
    c.sigma0_m = FSW_DEFAULT_SIGMA0_M;
    c.sigma_cn0_ref_dbhz = FSW_DEFAULT_SIGMA_CN0_REF_DBHZ;
    c.sigma_min_m = FSW_DEFAULT_SIGMA_MIN_M;
    c.sigma_glo_scale = FSW_DEFAULT_SIGMA_GLO_SCALE;
    c.cn0_min_dbhz = FSW_DEFAULT_CN0_MIN_DBHZ;
    c.cn0_max_dbhz = FSW_DEFAULT_CN0_MAX_DBHZ;
    c.max_doppler_hz = FSW_DEFAULT_MAX_DOPPLER_HZ;
    c.max_alt_m = FSW_DEFAULT_MAX_ALT_M;
    c.clock_margin_m = FSW_DEFAULT_CLOCK_MARGIN_M;
    c.clock_bias_sigma_m = FSW_DEFAULT_CLOCK_BIAS_SIGMA_M;
    c.clock_drift_sigma_m_s = FSW_DEFAULT_CLOCK_DRIFT_SIGMA_M_S;
    c.clock_wfm_m2_s = FSW_DEFAULT_CLOCK_WFM_M2_S;
    c.clock_rwfm_m2_s3 = FSW_DEFAULT_CLOCK_RWFM_M2_S3;
    c.limited_acc_max_m = FSW_DEFAULT_LIMITED_ACC_MAX_M;
    c.max_time_jump_s = FSW_DEFAULT_MAX_TIME_JUMP_S;
    c.time_confirm_epochs = FSW_DEFAULT_TIME_CONFIRM_EPOCHS;
    c.eph_max_offset_s = FSW_DEFAULT_EPH_MAX_OFFSET_S;
    *cfg = c;
}

/* The validator's view of the configuration table (fsw_config_fields.h): bounds and where each field is, no
 * strings. The bounds are exact floats (the table's rule), so float storage loses nothing. */
typedef struct field_bound {
    float lo, hi;
    uint16_t offset;
    uint8_t type, flags;
} field_bound_t;

#define FSW_BOUND_ROW(key, member, type, lo, hi, flags, unit, meaning) \
    {(float)(lo), (float)(hi), (uint16_t)offsetof(fsw_nav_config_t, member), FSW_FIELD_##type, FSW_CFG_##flags},
static const field_bound_t g_bounds[FSW_CFI_COUNT] = {FSW_CONFIG_FIELDS(FSW_BOUND_ROW)};

typedef struct field_rule {
    uint8_t a, b, kind;
} field_rule_t;

#define FSW_RULE_ROW(a, kind, b) {FSW_CFI_##a, FSW_CFI_##b, FSW_RULE_##kind},
static const field_rule_t g_rules[] = {FSW_CONFIG_RULES(FSW_RULE_ROW)};

/* Every member the table names lies inside fsw_nav_config_t and the offsets fit their uint16_t. */
typedef char fsw_config_check_size[(sizeof(fsw_nav_config_t) <= 65535u) ? 1 : -1];

fsw_status_t fsw_config_check_value(int index, double value)
{
    if (index < 0 || index >= FSW_CFI_COUNT) {
        return FSW_E_RANGE;
    }
    const field_bound_t *b = &g_bounds[index];
    if (!fsw_is_finite(value)) {
        return FSW_E_NOT_FINITE;
    }
    if (b->type == FSW_FIELD_INT && value != fsw_floor(value)) {
        return FSW_E_RANGE;
    }
    const double lo = (double)b->lo, hi = (double)b->hi;
    const int lo_ok = (b->flags & FSW_FIELD_LO_OPEN) ? (value > lo) : (value >= lo);
    const int hi_ok = (b->flags & FSW_FIELD_HI_OPEN) ? (value < hi) : (value <= hi);
    return (lo_ok && hi_ok) ? FSW_OK : FSW_E_RANGE;
}

/* Value of the table field b inside an object whose first byte is at offset `first` of fsw_nav_config_t. */
static double field_value(const void *base, const field_bound_t *b, unsigned long first)
{
    const unsigned char *p = (const unsigned char *)base + (b->offset - first);
    return (b->type == FSW_FIELD_INT) ? (double)*(const int *)(const void *)p : *(const double *)(const void *)p;
}

/* Checks the table fields lying in [first, first + size) of fsw_nav_config_t against their bounds, in an object
 * (the whole configuration, or one of its members such as lsq) that starts at `first`. A non-finite value anywhere
 * is reported before a value out of bounds. */
static fsw_status_t check_span(const void *base, unsigned long first, unsigned long size, int *field)
{
    fsw_status_t worst = FSW_OK;
    for (int i = 0; i < FSW_CFI_COUNT; ++i) {
        const field_bound_t *b = &g_bounds[i];
        if (b->offset < first || b->offset >= first + size) {
            continue;
        }
        const fsw_status_t s = fsw_config_check_value(i, field_value(base, b, first));
        if (s == FSW_E_NOT_FINITE || (s != FSW_OK && worst == FSW_OK)) {
            *field = i;
            worst = s;
            if (s == FSW_E_NOT_FINITE) {
                break;
            }
        }
    }
    return worst;
}

fsw_status_t fsw_nav_config_check(const fsw_nav_config_t *cfg, fsw_config_fault_t *fault)
{
    fsw_config_fault_t f = {-1, -1};
    fsw_status_t s = FSW_E_NULL;
    if (cfg != 0) {
        s = check_span(cfg, 0ul, (unsigned long)sizeof *cfg, &f.field);
        for (int r = 0; s == FSW_OK && r < (int)(sizeof g_rules / sizeof g_rules[0]); ++r) {
            const double a = field_value(cfg, &g_bounds[g_rules[r].a], 0ul);
            const double b = field_value(cfg, &g_bounds[g_rules[r].b], 0ul);
            int ok;
            if (g_rules[r].kind == FSW_RULE_ANY) {
                ok = 0;
                for (int k = g_rules[r].a; k <= g_rules[r].b; ++k) {
                    ok |= field_value(cfg, &g_bounds[k], 0ul) != 0.0;
                }
            } else {
                ok = (g_rules[r].kind == FSW_RULE_LE) ? (a <= b) : (a < b);
            }
            if (!ok) {
                f.field = g_rules[r].a;
                f.rule = r;
                s = FSW_E_RANGE;
            }
        }
    }
    if (fault != 0) {
        *fault = f;
    }
    return s;
}

fsw_status_t fsw_lsq_options_check(const fsw_lsq_options_t *opt)
{
    int field = -1;
    if (opt == 0) {
        return FSW_E_NULL;
    }
    return check_span(opt, (unsigned long)offsetof(fsw_nav_config_t, lsq), (unsigned long)sizeof *opt, &field);
}

fsw_status_t fsw_nav_init(fsw_nav_state_t *st, const fsw_nav_config_t *cfg)
{
    if (st == 0 || cfg == 0) {
        return FSW_E_NULL;
    }
    /* Zero the state byte by byte: no <string.h>, no 8 KiB zero object in flash or on the stack; all-bits-zero is
     * 0.0 for IEEE 754 doubles. */
    unsigned char *bytes = (unsigned char *)st;
    for (unsigned long i = 0; i < (unsigned long)sizeof *st; ++i) {
        bytes[i] = 0u;
    }
    const fsw_status_t s = fsw_nav_config_check(cfg, 0);
    if (s != FSW_OK) {
        return s;
    }
    st->cfg = *cfg;
    /* Pseudorange band: nearest satellite straight overhead of the highest receiver, farthest one at the limb
     * seen from the highest receiver (both tangent lengths), widened by the receiver clock margin. */
    const double r_rx_max = FSW_WGS84_A + cfg->max_alt_m;
    st->pr_min_m = GNSS_R_MIN_M - r_rx_max - cfg->clock_margin_m;
    st->pr_max_m = fsw_sqrt(GNSS_R_MAX_M * GNSS_R_MAX_M - FSW_WGS84_B * FSW_WGS84_B) +
                   fsw_sqrt(r_rx_max * r_rx_max - FSW_WGS84_B * FSW_WGS84_B) + cfg->clock_margin_m;
    st->init_magic = FSW_NAV_MAGIC;
    return FSW_OK;
}
