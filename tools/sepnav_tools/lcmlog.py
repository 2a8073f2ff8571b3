"""Read SepNav LCM log files (written by lcm-logger or a file:// LCM URL) into decoded messages.

The generated Python types live in build/lcmtypes/lcmtypes (package ``sepnav``); the Makefile puts that folder on
PYTHONPATH. Each channel maps to one type, as lcmtypes/include/lcmtypes/sepnav_channels.h says (channels.py reads
it) and docs/icd.md lists.
"""
from __future__ import annotations

import importlib
from collections.abc import Iterator
from dataclasses import dataclass

import lcm

from sepnav_tools.channels import contract


class LogDecodeError(ValueError):
    """A log event that does not decode as its channel's type."""


@dataclass
class Event:
    timestamp_us: int   # logger's receive time, microseconds
    channel: str
    message: object     # decoded sepnav.* instance


# gnss_measurements_t's fingerprint before gnss_obs_t gained its signal field (2026-12-17, docs/icd.md "Old logs").
MEASUREMENTS_BEFORE_SIGNAL = bytes.fromhex("32b48d5009403c5a")


def message_type(channel: str):
    """The generated class for a channel, or None for a channel outside the contract."""
    name = contract().channel_types.get(channel)
    if name is None:
        return None
    module = importlib.import_module(f"sepnav.{name}")
    return getattr(module, name)


def read_log(path: str, channels: set[str] | None = None, strict: bool = True) -> Iterator[Event]:
    """Yield decoded events of a log, in file order. Channels outside the contract are skipped.

    With strict=True an undecodable event raises LogDecodeError naming the event number and channel;
    otherwise it is skipped.
    """
    log = lcm.EventLog(path, "r")
    try:
        for index, ev in enumerate(log):
            if channels is not None and ev.channel not in channels:
                continue
            cls = message_type(ev.channel)
            if cls is None:
                continue
            try:
                msg = cls.decode(ev.data)
            except Exception as exc:  # the generated decoder raises ValueError or struct.error
                if ev.data[:8] == MEASUREMENTS_BEFORE_SIGNAL:
                    raise LogDecodeError(
                        f"{path}: event {index} on {ev.channel}: the log was written before gnss_obs_t had its signal "
                        "field (gnss_measurements_t fingerprint 0x32b48d5009403c5a; docs/icd.md, 'Old logs'): run "
                        "the trial again with this sepnav"
                    ) from exc
                if strict:
                    raise LogDecodeError(f"{path}: event {index} on {ev.channel}: {exc}") from exc
                continue
            yield Event(ev.timestamp, ev.channel, msg)
    finally:
        log.close()
