#!/usr/bin/env python3
"""Writes python_csv_module.csv with Python's csv module (its defaults: CR LF line ends,
QUOTE_NONNUMERIC here so every label and header name is quoted), as an independent producer
for the CSV importer's round-trip test. The values are chosen so the SI values are easy to
check by hand: v in km/h is 3.6 times m/s, p_ft in bar is 1e-5 times Pa, lat only at fixes.

Run from this folder: python3 make_python_csv_module.py
"""
import csv

rows = [
    # t [s], v [km/h], p_ft [bar], lat [deg], true_event, throttle [%]
    (0.00, 36.0, 2.0, 48.137154, "none", 12.5),
    (0.01, 54.0, 1.5, "", "mild", 13.0),
    (0.02, 72.0, 0.0, "", "severe", 13.5),
    (0.03, 90.0, 0.25, 48.137200, "none", 14.0),
]

with open("python_csv_module.csv", "w", newline="", encoding="utf-8") as f:
    w = csv.writer(f, quoting=csv.QUOTE_NONNUMERIC)
    w.writerow(["t", "v[km/h]", "p_ft[bar]", "lat", "true_event", "throttle[%]"])
    for r in rows:
        w.writerow(r)
