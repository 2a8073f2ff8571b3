"""Python decodes a log written by the C++ side through a file:// LCM URL, with the generated Python types."""
import subprocess

import pytest

from sepnav_tools.lcmlog import LogDecodeError, read_log


def write_log(build_dir, path, epochs):
    ping = build_dir / "tests" / "bin" / "roundtrip_ping"
    subprocess.run([str(ping), "--lcm", f"file://{path}?mode=w", "--epochs", str(epochs), "--no-reply"],
                   check=True, timeout=60)


def test_decodes_every_logged_measurement_epoch(build_dir, tmp_path):
    log = tmp_path / "run.lcmlog"
    write_log(build_dir, log, 6)
    events = list(read_log(str(log), {"SEPNAV_GNSS_MEAS"}))
    assert [e.message.epoch for e in events] == list(range(6))
    m = events[3].message
    assert m.trial == 7 and m.week == 2345
    assert m.tow_s == pytest.approx(345603.0, abs=0.0)
    assert m.num_obs == 4 + 3 % 5 == len(m.obs)
    assert [o.prn for o in m.obs] == [1, 2, 3, 4, 5, 6, 7]
    assert m.obs[2].pseudorange_m == 2.0e7 + 1234.5678 * 2 + 0.001 * 3
    assert {o.system for o in m.obs} == {1, 2}


def test_trial_end_is_logged_with_its_parameters(build_dir, tmp_path):
    log = tmp_path / "run.lcmlog"
    write_log(build_dir, log, 2)
    trials = [e.message for e in read_log(str(log), {"SEPNAV_TRIAL"})]
    assert len(trials) == 3
    assert trials[0].event == trials[0].EVENT_END
    assert list(trials[0].param_name) == ["epochs"] and list(trials[0].param_value) == [2.0]


def test_corrupt_event_is_reported_with_its_position(build_dir, tmp_path):
    import lcm

    log = tmp_path / "bad.lcmlog"
    w = lcm.EventLog(str(log), "w", overwrite=True)
    w.write_event(0, "SEPNAV_GNSS_MEAS", b"\x00\x01garbage")
    w.close()
    with pytest.raises(LogDecodeError, match=r"event 0 on SEPNAV_GNSS_MEAS"):
        list(read_log(str(log)))
    assert list(read_log(str(log), strict=False)) == []


def test_a_log_before_the_signal_field_is_named_as_such(tmp_path):
    # gnss_measurements_t's fingerprint before gnss_obs_t had its signal field (docs/icd.md, "Old logs"): named, even
    # when not strict, instead of skipped as an undecodable event.
    import lcm

    log = tmp_path / "old.lcmlog"
    w = lcm.EventLog(str(log), "w", overwrite=True)
    w.write_event(0, "SEPNAV_GNSS_MEAS", bytes.fromhex("32b48d5009403c5a") + bytes(40))
    w.close()
    for strict in (True, False):
        with pytest.raises(LogDecodeError, match=r"written before gnss_obs_t had its signal field"):
            list(read_log(str(log), strict=strict))
