#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Writes the seed inputs of fuzz_hls_core (fuzz/corpus/hls_core/) in the
harness's byte layout (see fuzz_hls_core.cpp): op byte, u16 length, params."""
import os
import struct

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "hls_core")


def unit(x, lo=0.0, hi=1.0):  # the harness's b.in(lo, hi) for value x
    return struct.pack("<H", round((x - lo) / (hi - lo) * 65535))


def sine(n, fe, ref=0.8, a1=0.1, a2=0.3, noise=0.001, seed=1, wide=False):
    lo, hi = (5.0, 200.0) if wide else (40.0, 60.0)
    return (bytes([2 if wide else 0]) + struct.pack("<H", n - 1) + unit(fe, lo, hi) +
            unit(ref, 0, 1.2) + unit(a1, 0, 1.2) + unit(a2, 0, 1.2) + unit(0.5, 0, 6.3) +
            unit(2.0, 0, 6.3) + unit(noise, 1e-6, 0.1) + struct.pack("<H", seed))


def config(engine=0, modes=0, average=0, ramp_s=0.01, limit=1.0):
    b = bytes([engine, modes, average]) + unit(1.0, 0.5, 2.0) + unit(1.0, 0.8, 1.25)
    b += bytes([1]) + unit(-7.0, -20, 20) + unit(0.3, -20, 20)  # two beta terms
    b += unit(2.5, 0.2, 5) + unit(0.1, 0, 2) + unit(0.1, 0.01, 0.5) + unit(20, 5, 45)
    b += unit(100, 55, 200) + unit(45, 20, 60) + unit(10, 0.1, 30) + unit(0.02, 0, 0.5)
    b += unit(0.18, 0, 1) + unit(ramp_s, 0, 0.05) + unit(limit, 0.02, 5) + unit(1, 0.02, 5)
    b += unit(1, 0, 3) + unit(1, 0, 2) + bytes([1])
    return b


def op(code, n=1):
    return bytes([code]) + struct.pack("<H", n - 1)


seeds = {
    # lock on 50 Hz, ramp up and control; then a step to 52 Hz
    "lock-50hz": b"\x00" + sine(16384, 50.0) * 4 + sine(16384, 52.0, seed=2) * 2,
    # a valid write in mid-run (acceleration feedback, fast ramp), an invalid one, a reset
    "writes": b"\x00" + sine(16384, 48.0) * 2 + op(5) + config(modes=1, ramp_s=0.002) +
              sine(16384, 48.0) + op(6) + b"\x03" + sine(8000, 48.0) + op(7) + sine(16384, 48.0),
    # random and railed codes, then a stuck reference, then a reference far outside
    "noise-stuck": b"\x00" + op(3, 12000) + b"\x05\x00" + op(4, 9000) + unit(0.99, -1, 1) * 3 +
                   sine(16384, 150.0, wide=True),
    # engine defaults with the ideal force actuator and a high current limit
    "engine": b"\x01" + config(engine=1, modes=4, limit=4.0) + sine(16384, 50.5, a1=1.0) * 3,
}
os.makedirs(here, exist_ok=True)
for name, data in seeds.items():
    with open(os.path.join(here, name), "wb") as f:
        f.write(data)
