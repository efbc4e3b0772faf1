#!/usr/bin/env python3
"""An RPC III time-history reader written for the tests from the format description (MTS
RPC III: a header of 512-byte blocks of 128-byte keyword/value records, then the data
demultiplexed in groups), with nothing but the standard library and nothing of ridescope's
own reader. It checks the files ridescope writes from the outside.

    python3 read_rpc.py FILE

prints one JSON object: "header" (every keyword and its value, in file order) and
"channels" (per channel its DESC, UNITS, SCALE and the values of the first SAMPLES points,
or of all FRAMES × PTS_PER_FRAME points without SAMPLES). SHORT_INTEGER values are the
integer times SCALE.CHAN_n; FLOATING_POINT values are the float32 as read. Exits 1 with a
message on a file it cannot read.
"""

import json
import struct
import sys

RECORD = 128
KEY = 32
BLOCK = 512


def text(raw):
    return raw.split(b"\0", 1)[0].decode("ascii").strip()


def read(path):
    with open(path, "rb") as f:
        data = f.read()

    def record(i):
        r = data[i * RECORD:(i + 1) * RECORD]
        if len(r) < RECORD:
            raise ValueError("header record %d lies beyond the end of the file" % (i + 1))
        return text(r[:KEY]), text(r[KEY:])

    fixed = [record(i) for i in range(3)]
    if [k for k, _ in fixed] != ["FORMAT", "NUM_HEADER_BLOCKS", "NUM_PARAMS"]:
        raise ValueError("the first three records are not FORMAT, NUM_HEADER_BLOCKS, NUM_PARAMS: %r" % fixed)
    blocks = int(fixed[1][1])
    params = int(fixed[2][1])
    if params > blocks * BLOCK // RECORD:
        raise ValueError("NUM_PARAMS %d records do not fit in %d header blocks" % (params, blocks))
    header = [record(i) for i in range(params)]
    h = dict(header)

    order = {"BINARY": "<", "BINARY_IEEE_LITTLE_END": "<", "BINARY_IEEE_BIG_END": ">"}[h["FORMAT"]]
    channels = int(h["CHANNELS"])
    ppf = int(h["PTS_PER_FRAME"])
    ppg = int(h["PTS_PER_GROUP"])
    frames = int(h["FRAMES"])
    points = int(h.get("SAMPLES", frames * ppf))
    if h["DATA_TYPE"] == "SHORT_INTEGER":
        code, size = "h", 2
    elif h["DATA_TYPE"] == "FLOATING_POINT":
        code, size = "f", 4
    else:
        raise ValueError("DATA_TYPE %s" % h["DATA_TYPE"])
    groups = (frames * ppf + ppg - 1) // ppg
    start = blocks * BLOCK
    if len(data) < start + groups * channels * ppg * size:
        raise ValueError("%d bytes of data for %d groups of %d channels × %d points"
                         % (len(data) - start, groups, channels, ppg))

    out = []
    for c in range(channels):
        n = c + 1
        scale = float(h.get("SCALE.CHAN_%d" % n, "1")) if code == "h" else 1.0
        values = []
        for g in range(groups):
            offset = start + (g * channels + c) * ppg * size
            values.extend(struct.unpack_from(order + "%d%s" % (ppg, code), data, offset))
        values = values[:points]
        if code == "h":
            values = [v * scale for v in values]
        out.append({"desc": h.get("DESC.CHAN_%d" % n, ""), "units": h.get("UNITS.CHAN_%d" % n, ""),
                    "scale": scale, "values": values})
    return {"header": header, "channels": out}


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: read_rpc.py FILE")
    try:
        result = read(sys.argv[1])
    except KeyError as e:
        sys.exit("%s: no keyword %s" % (sys.argv[1], e.args[0]))
    except (OSError, ValueError, struct.error) as e:
        sys.exit("%s: %s" % (sys.argv[1], e))
    json.dump(result, sys.stdout)


if __name__ == "__main__":
    main()
