#!/usr/bin/env python3
"""Writes the RPC III reference files of the importer tests, from the format description
(MTS RPC III time history: a header of 512-byte blocks of 128-byte keyword/value records,
then the data demultiplexed in groups), with nothing but the standard library.

    python3 make_reference_rpc.py [--out FOLDER]   (default: the folder of this script)

short_integer.rsp -- FORMAT BINARY (little-endian), DATA_TYPE SHORT_INTEGER, 3 channels,
    PTS_PER_FRAME 256, PTS_PER_GROUP 1024 (4 frames a group), FRAMES 5: the second group
    holds one frame and three frames of zeros. The signals have 1200 points; the rest of
    frame 5 repeats each channel's last integer. Integer of channel c (1-based) at point i:
        raw(c, i) = (i * (c + 6) * 131) % 65501 - 32750
    value = raw * SCALE.CHAN_c.
float_big_endian.tim -- FORMAT BINARY_IEEE_BIG_END, DATA_TYPE FLOATING_POINT, 2 channels,
    PTS_PER_FRAME 128, PTS_PER_GROUP 256 (2 frames a group), FRAMES 3, SAMPLES 300 (the
    number of real points, a keyword some writers add), the rest of the last group zeros;
    DATE in MTS's form and RIDESCOPE_START_TIME (ISO 8601 UTC, the first point's time, to
    a tenth of a second: "2000-02-22T10:20:11.5Z").
    Value of channel c at point i: (c * 1000 + i) / 8 (exact in float32).
"""

import argparse
import os
import struct

RECORD = 128
KEY = 32
BLOCK = 512


def record(key, value):
    k = key.encode("ascii")
    v = str(value).encode("ascii")
    assert len(k) < KEY and len(v) < RECORD - KEY, (key, value)
    return k + b"\0" * (KEY - len(k)) + v + b"\0" * (RECORD - KEY - len(v))


def header(fmt, params):
    """fmt: the FORMAT value; params: (key, value) pairs after the three fixed records."""
    n = len(params) + 3
    blocks = (n + 3) // 4
    out = record("FORMAT", fmt) + record("NUM_HEADER_BLOCKS", blocks) + record("NUM_PARAMS", n)
    for k, v in params:
        out += record(k, v)
    return out + b"\0" * (blocks * BLOCK - len(out))


def raw(c, i):
    return (i * (c + 6) * 131) % 65501 - 32750


def short_integer():
    channels = [("v", "km/h", 0.0125), ("ax", "m/s^2", 0.0005), ("Fz front", "N", 0.5)]
    ppf, ppg, frames, points = 256, 1024, 5, 1200
    params = [("FILE_TYPE", "TIME_HISTORY"), ("TIME_TYPE", "RESPONSE"), ("DELTA_T", "5.000000E-03"),
              ("CHANNELS", len(channels)), ("DATA_TYPE", "SHORT_INTEGER"), ("INT_FULL_SCALE", 32752),
              ("PTS_PER_FRAME", ppf), ("PTS_PER_GROUP", ppg), ("FRAMES", frames), ("HALF_FRAMES", 0),
              ("REPEATS", 1), ("BYPASS_FILTER", 0)]
    for c, (name, unit, scale) in enumerate(channels, 1):
        params += [("DESC.CHAN_%d" % c, name), ("UNITS.CHAN_%d" % c, unit), ("SCALE.CHAN_%d" % c, "%.6E" % scale),
                   ("LOWER_LIMIT.CHAN_%d" % c, "%.6E" % (-32752 * scale)),
                   ("UPPER_LIMIT.CHAN_%d" % c, "%.6E" % (32752 * scale))]
    data = b""
    groups = (frames * ppf + ppg - 1) // ppg
    for g in range(groups):
        for c in range(1, len(channels) + 1):
            group = []
            for j in range(ppg):
                i = g * ppg + j
                if i < points:
                    group.append(raw(c, i))
                elif i < frames * ppf:
                    group.append(raw(c, points - 1))  # the rest of the last frame
                else:
                    group.append(0)  # frames of the last group beyond FRAMES
            data += struct.pack("<%dh" % ppg, *group)
    return header("BINARY", params), data


def float_big_endian():
    ppf, ppg, frames, points = 128, 256, 3, 300
    params = [("FILE_TYPE", "TIME_HISTORY"), ("TIME_TYPE", "DRIVE"), ("DELTA_T", "1.0D-02"), ("CHANNELS", 2),
              ("DATA_TYPE", "FLOATING_POINT"), ("PTS_PER_FRAME", ppf), ("PTS_PER_GROUP", ppg),
              ("FRAMES", frames), ("SAMPLES", points), ("DATE", "22-Feb-2000  10:20:11"),
              ("RIDESCOPE_START_TIME", "2000-02-22T10:20:11.5Z"),
              ("DESC.CHAN_1", '"Left longitudinal axis"'), ("UNITS.CHAN_1", "mm"), ("SCALE.CHAN_1", 1),
              ("DESC.CHAN_2", "s_ft"), ("UNITS.CHAN_2", "mm"), ("SCALE.CHAN_2", 1)]
    data = b""
    for g in range((frames * ppf + ppg - 1) // ppg):
        for c in (1, 2):
            values = [(c * 1000 + g * ppg + j) / 8.0 if g * ppg + j < points else 0.0 for j in range(ppg)]
            data += struct.pack(">%df" % ppg, *values)
    return header("BINARY_IEEE_BIG_END", params), data


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    out = parser.parse_args().out
    for name, make in (("short_integer.rsp", short_integer), ("float_big_endian.tim", float_big_endian)):
        head, data = make()
        with open(os.path.join(out, name), "wb") as f:
            f.write(head + data)


if __name__ == "__main__":
    main()
