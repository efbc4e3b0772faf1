#!/usr/bin/env python3
"""Writes short_ride.csv: one minute of a plain ride log as a logger would write it
(channels.md units in the header, GPS at 10 Hz with empty cells between fixes), for the
application's tests and for a first look without a display. Deterministic: the same file
every run.

Kinematics: the speed rises from 0 to 50 km/h with a constant 2.5 m/s^2 in ~5.6 s, holds
50 km/h, then rides a 40 m left curve at constant speed (roll = atan(v^2 / (g r))), and
brakes to a stop at the end with 3 m/s^2.
"""
import math
import random

RATE = 100
DURATION = 60.0
G = 9.80665
random.seed(1)

rows = []
v = 0.0
heading = 0.0
x = y = 0.0
lat0, lon0 = 48.18, 11.56
for k in range(int(DURATION * RATE) + 1):
    t = k / RATE
    if t < 50.0 / 3.6 / 2.5:
        a = 2.5
    elif t > DURATION - 50.0 / 3.6 / 3.0:
        a = -3.0 if v > 0 else 0.0
    else:
        a = 0.0
    radius = 40.0 if 25.0 <= t < 35.0 else math.inf
    kappa = 0.0 if math.isinf(radius) else 1.0 / radius
    roll = math.atan(v * v * kappa / G)
    yaw_rate = v * kappa
    s_ft = 0.030 + 0.004 * math.sin(2 * math.pi * 1.7 * t) + 0.0005 * random.gauss(0, 1)
    s_rr = 0.025 + 0.003 * math.sin(2 * math.pi * 1.3 * t + 0.4) + 0.0005 * random.gauss(0, 1)
    p_ft = 12.0 if a < 0 else 0.0
    p_rr = 4.0 if a < 0 else 0.0
    gear = 0 if v < 0.5 else min(6, 1 + int(v / 4.0))
    te = 60.0 if a > 0 else (15.0 if a == 0 and v > 0 else 0.0)
    n_engine = 1200.0 + 300.0 * v / max(gear, 1)
    row = [
        f"{t:.2f}", f"{v * 3.6:.3f}", f"{a + 0.02 * random.gauss(0, 1):.4f}",
        f"{v * yaw_rate:.4f}", f"{G + 0.05 * random.gauss(0, 1):.4f}", f"{math.degrees(roll):.3f}",
        f"{yaw_rate:.5f}", f"{s_ft * 1000:.2f}", f"{s_rr * 1000:.2f}", f"{p_ft:.1f}", f"{p_rr:.1f}",
        f"{te:.1f}", str(gear), f"{n_engine:.0f}",
    ]
    if k % 10 == 0:
        lat = lat0 + y / 111_195.0
        lon = lon0 + x / (111_195.0 * math.cos(math.radians(lat0)))
        row += [f"{lat:.7f}", f"{lon:.7f}", f"{520.0 + 0.01 * x:.2f}"]
    else:
        row += ["", "", ""]
    row.append(f"{85.0 + t / 60.0:.2f}")
    rows.append(",".join(row))
    # integrate
    x += v * math.cos(heading) / RATE
    y += v * math.sin(heading) / RATE
    heading += yaw_rate / RATE
    v = max(0.0, v + a / RATE)

header = ("t,v[km/h],ax,ay,az,roll[deg],yaw_rate,s_ft[mm],s_rr[mm],p_ft[bar],p_rr[bar],Te[Nm],gear,"
          "n_engine[rpm],lat,lon,alt,coolant_temp[degC]")
with open("short_ride.csv", "w", newline="\n") as f:
    f.write(header + "\n")
    f.write("\n".join(rows) + "\n")
