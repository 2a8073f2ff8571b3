/* The fsw node's configuration text: good files apply, every bad line is an error naming file:line, key and value
 * (binary bytes escaped), rules between fields name both keys, a refused text leaves the configuration as it was,
 * --print-config reads back to the same configuration, and a directory is no configuration file. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "fsw/fsw_config_table.h"
#include "fsw_node_config.h"

static const char *write_file(const char *text)
{
    static char path[64];
    snprintf(path, sizeof path, "/tmp/sepnav_node_cfg_%d.conf", (int)sizeof(path));
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    return path;
}

static void test_config_good_file_sets_fields(void **state)
{
    (void)state;
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    char err[256] = "";
    const char *p = write_file("# thresholds\nhot_s = 20\n  cold_s=200   # comment\n\nacq_epochs = 3\ngdop_max = 20.5\n"
                                 "iono_enable = 2\niono_alpha1 = -7.451e-09\ntropo_model = 1\nelev_mask_rad = 0.1745\n"
                                 "channels = 12\n");
    assert_int_equal(fsw_node_config_load(p, &cfg, err, sizeof err), 0);
    assert_true(cfg.mode_threshold_s[0] == 20.0);
    assert_true(cfg.mode_threshold_s[1] == 90.0);
    assert_true(cfg.mode_threshold_s[2] == 200.0);
    assert_int_equal(cfg.tracking.acq_epochs, 3);
    assert_true(cfg.lsq.gdop_max == 20.5);
    assert_int_equal(cfg.lsq.iono_enable, 2);
    assert_true(cfg.lsq.iono_alpha[1] == -7.451e-09);
    assert_int_equal(cfg.lsq.tropo_model, 1);
    assert_true(cfg.elev_mask_rad == 0.1745);
    assert_int_equal(cfg.tracking.channels, 12);
    fsw_nav_state_t st;
    assert_int_equal(fsw_nav_init(&st, &cfg), FSW_OK);
}

static void expect_error(const char *text, const char *needle)
{
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    char err[256] = "";
    const char *p = write_file(text);
    assert_int_equal(fsw_node_config_load(p, &cfg, err, sizeof err), -1);
    if (!strstr(err, needle)) {
        print_error("error '%s' lacks '%s'\n", err, needle);
        fail();
    }
}

static void test_config_errors_name_line_key_and_value(void **state)
{
    (void)state;
    expect_error("hot_s = 30\nwarp_s = 90\n", ":2: unknown key 'warp_s'");
    expect_error("hot_s = thirty\n", ":1: key 'hot_s': value 'thirty' is not a finite number");
    expect_error("hot_s = nan\n", ":1: key 'hot_s': value 'nan' is not a finite number");
    expect_error("\n\nacq_epochs = 2.5\n", ":3: key 'acq_epochs': value '2.5' is not an integer");
    expect_error("gdop_max = 0.5\n", ":1: key 'gdop_max': value 0.5 outside [1, 1e+10]");
    expect_error("just words\n", ":1: expected 'key = value'");
    expect_error("hot_s =\n", ":1: key 'hot_s': value '' is not a finite number");
    expect_error("tropo_model = 2\n", ":1: key 'tropo_model': value 2 outside [0, 1]");
    expect_error("max_gap_s = 0\n", ":1: key 'max_gap_s': value 0 outside (0, 1e+06]");
    expect_error("elev_mask_rad = 1.5707963267948966\n",
                 ":1: key 'elev_mask_rad': value 1.5707963267948966 outside [0, 1.5625]");
    expect_error("tol_m = 0\n", ":1: key 'tol_m': value 0 outside (0, 1e+06]");
    expect_error("time_confirm_epochs = 1\n", ":1: key 'time_confirm_epochs': value 1 outside [2, 255]");
    {
        char text[64], needle[96];
        snprintf(needle, sizeof needle, ":1: key 'channels': value 0 outside [1, %d]", FSW_MAX_CHANNELS);
        expect_error("channels = 0\n", needle);
        snprintf(text, sizeof text, "channels = %d\n", FSW_MAX_CHANNELS + 1);
        snprintf(needle, sizeof needle, ":1: key 'channels': value %d outside [1, %d]", FSW_MAX_CHANNELS + 1,
                 FSW_MAX_CHANNELS);
        expect_error(text, needle);
    }
    /* rules between fields name both keys and the line that broke them */
    expect_error("hot_s = 30\ntrk_cn0_dbhz = 35\n",
                 ":2: key 'trk_cn0_dbhz': value 35 must be <= acq_cn0_dbhz (33)");
    expect_error("cold_s = 60\n", ":1: key 'warm_s': value 90 must be <= cold_s (60)");
    expect_error("use_gps = 0\n\nuse_glonass = 0\nuse_galileo = 0\nuse_beidou = 0\n",
                 ":5: keys 'use_gps' to 'use_beidou' are all 0");
    /* raw bytes are escaped, never echoed */
    expect_error("hot\x01\xff_s = 3\n", ":1: unknown key 'hot\\x01\\xff_s'");
    expect_error("hot_s = 3\x1b[2J\n", ":1: key 'hot_s': value '3\\x1b[2J' is not a finite number");
}

static int parse(const char *text, size_t len, fsw_nav_config_t *cfg, char *err, size_t err_len)
{
    return fsw_node_config_parse(text, len, "t.conf", cfg, err, err_len);
}

static void test_config_text_of_any_bytes(void **state)
{
    (void)state;
    fsw_nav_config_t cfg, before;
    fsw_nav_config_default(&cfg);
    before = cfg;
    char err[256];
    /* a NUL inside a line */
    static const char nul[] = "hot_s = 2\0 0\n";
    assert_int_equal(parse(nul, sizeof nul - 1, &cfg, err, sizeof err), -1);
    assert_non_null(strstr(err, "t.conf:1: NUL byte in the line"));
    /* no terminator: the length decides; CRLF line ends */
    static const char crlf[] = "hot_s = 25\r\nwarm_s = 95\r\nfix_mode = 2";
    assert_int_equal(parse(crlf, sizeof crlf - 2, &cfg, err, sizeof err), -1); /* "fix_mode = " with no value */
    assert_memory_equal(&cfg, &before, sizeof cfg);                              /* refused: nothing applied */
    assert_int_equal(parse(crlf, sizeof crlf - 1, &cfg, err, sizeof err), 0);
    assert_true(cfg.mode_threshold_s[0] == 25.0 && cfg.mode_threshold_s[1] == 95.0 && cfg.fix_mode == 2);
    /* a line longer than the parser takes is an error, not cut */
    char longline[700];
    memset(longline, ' ', sizeof longline);
    memcpy(longline, "hot_s = 3", 9);
    assert_int_equal(parse(longline, sizeof longline, &cfg, err, sizeof err), -1);
    assert_non_null(strstr(err, "t.conf:1: line longer than 510 characters"));
    /* an empty text changes nothing and passes; a NULL text with a length does not */
    assert_int_equal(parse("", 0, &cfg, err, sizeof err), 0);
    assert_int_equal(parse(NULL, 3, &cfg, err, sizeof err), -1);
    assert_int_equal(fsw_node_config_parse("hot_s = 1", 9, NULL, &cfg, err, sizeof err), 0);
    assert_int_equal(fsw_node_config_parse("hot_s = x", 9, NULL, &cfg, err, sizeof err), -1);
    assert_non_null(strstr(err, "config:1: key 'hot_s'"));
    /* a tiny error buffer is still terminated */
    char small[8];
    assert_int_equal(parse("warp = 1", 8, &cfg, small, sizeof small), -1);
    assert_int_equal(strlen(small), 7);
}

static void test_config_print_reads_back(void **state)
{
    (void)state;
    fsw_nav_config_t cfg, back;
    fsw_nav_config_default(&cfg);
    cfg.mode_threshold_s[0] = 12.5;
    cfg.lsq.iono_alpha[2] = -5.960464477539063e-08;
    cfg.elev_mask_rad = 0.17453292519943295;
    cfg.clock_margin_m = 299792.458 / 3.0;
    cfg.lsq.tropo_model = 1;
    FILE *f = tmpfile();
    assert_non_null(f);
    fsw_node_config_print(f, &cfg);
    const long n = ftell(f);
    rewind(f);
    char *text = malloc((size_t)n);
    assert_non_null(text);
    assert_int_equal(fread(text, 1, (size_t)n, f), (size_t)n);
    fclose(f);
    char err[256] = "";
    /* start from a different configuration: every key is in the print */
    memset(&back, 0, sizeof back);
    fsw_nav_config_default(&back);
    back.max_alt_m = 1.0;
    back.lsq.gdop_max = 3.0;
    assert_int_equal(parse(text, (size_t)n, &back, err, sizeof err), 0);
    for (int i = 0; i < fsw_config_field_count(); ++i) {
        assert_true(fsw_config_field_get(&back, i) == fsw_config_field_get(&cfg, i));
    }
    assert_non_null(strstr(text, "hot_s = 12.5  # s, [0, 1e+06]: "));
    free(text);
}

static void test_config_directory_is_an_error(void **state)
{
    (void)state;
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    char err[256] = "";
    assert_int_equal(fsw_node_config_load("/tmp", &cfg, err, sizeof err), -1);
    assert_non_null(strstr(err, "/tmp: is a directory"));
}

static void test_config_missing_file_is_an_error(void **state)
{
    (void)state;
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    char err[256] = "";
    assert_int_equal(fsw_node_config_load("/nonexistent/sepnav.conf", &cfg, err, sizeof err), -1);
    assert_non_null(strstr(err, "/nonexistent/sepnav.conf: cannot open"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_config_good_file_sets_fields),
        cmocka_unit_test(test_config_errors_name_line_key_and_value),
        cmocka_unit_test(test_config_missing_file_is_an_error),
        cmocka_unit_test(test_config_text_of_any_bytes),
        cmocka_unit_test(test_config_print_reads_back),
        cmocka_unit_test(test_config_directory_is_an_error),
    };
    return cmocka_run_group_tests_name("fsw_node_config", tests, NULL, NULL);
}
