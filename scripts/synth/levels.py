#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Longest register-to-register path, in logic levels, of a Yosys synth_xilinx
netlist (write_json). Yosys's own `ltp -noff` treats every non-flop cell as
combinational, so a path would run through block RAMs, registered DSP48s and
a LUTRAM's write port; this walks the same netlist with each cell's real
timing arcs:

  LUT1..6, MUXF7/8, INV, CARRY4, a DSP48E1 without registers: one level
    (a CARRY4 is four bits of a carry chain: one level, as vendor reports
    count it; the multiplier counts as one level, as the issue asks)
  FD*, RAMB*, a DSP48E1 with any register: path ends at its inputs and
    starts at its outputs
  RAM32M/RAM64M/RAM*X1D (LUTRAM), SRL16E/SRLC32E: the read address to the
    output is one level; data, write address and enable end a path

Usage: levels.py NETLIST.json TOP [--json OUT]
"""
import argparse
import json
import sys
from collections import defaultdict

COMB = {"LUT1", "LUT2", "LUT3", "LUT4", "LUT5", "LUT6", "MUXF7", "MUXF8", "INV", "CARRY4"}
BREAK_PREFIX = ("FD", "RAMB")
DSP_REGS = ("AREG", "BREG", "CREG", "DREG", "ADREG", "MREG", "PREG", "ACASCREG", "BCASCREG")


def param_int(v):
    if isinstance(v, int):
        return v
    try:
        return int(str(v), 2)
    except ValueError:
        return int(str(v))


def arcs(cell):
    """(inputs, outputs) port-name lists of the cell's combinational arcs, or None
    when every input ends and every output starts a path."""
    t = cell["type"]
    dirs = cell.get("port_directions", {})
    ins = [p for p, d in dirs.items() if d == "input"]
    outs = [p for p, d in dirs.items() if d == "output"]
    if t in COMB:
        return ins, outs
    if t.startswith(BREAK_PREFIX):
        return None
    if t == "DSP48E1":
        if any(param_int(cell.get("parameters", {}).get(r, 0)) for r in DSP_REGS):
            return None
        return [p for p in ins if p not in ("CLK",)], outs
    if t.startswith("RAM") and (t.endswith("M") or "X1D" in t or t.startswith("RAM32X1") or
                                t.startswith("RAM64X1") or t.startswith("RAM128X1")):
        # read address ports: ADDRA..ADDRD (RAM*M), DPRA/A (RAM*X1D)
        rd = [p for p in ins if p.startswith("ADDR") or p.startswith("DPRA") or p == "A"
              or (len(p) == 2 and p[0] == "A" and p[1].isdigit())]
        return rd, outs
    if t in ("SRL16E", "SRLC32E"):
        return [p for p in ins if p.startswith("A")], [p for p in outs if p == "Q"]
    return None  # anything else (constants, unknown): no arc through it


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("netlist")
    ap.add_argument("top")
    ap.add_argument("--json")
    a = ap.parse_args()
    mod = json.load(open(a.netlist))["modules"][a.top]
    cells = mod["cells"]

    # net bit -> driving (cell, port) for combinational outputs; edges in -> out
    succ = defaultdict(list)  # net -> [(cell name, out net)]
    indeg = defaultdict(int)
    comb_cells = {}
    for name, c in cells.items():
        r = arcs(c)
        if r is None:
            continue
        ins, outs = r
        conns = c["connections"]
        in_bits = [b for p in ins for b in conns.get(p, []) if isinstance(b, int)]
        out_bits = [b for p in outs for b in conns.get(p, []) if isinstance(b, int)]
        comb_cells[name] = (in_bits, out_bits)
        for ob in out_bits:
            for ib in set(in_bits):
                succ[ib].append((name, ob))
                indeg[ob] += 1

    # Longest path (levels) ending at each net, over the DAG of combinational
    # arcs; nets with no combinational driver (flop outputs, inputs) are 0.
    nets = set(succ) | set(indeg)
    depth = {n: 0 for n in nets}
    prev = {}
    order = [n for n in nets if indeg[n] == 0]
    remaining = dict(indeg)
    seen = 0
    while order:
        n = order.pop()
        seen += 1
        for cname, ob in succ[n]:
            if depth[n] + 1 > depth[ob]:
                depth[ob] = depth[n] + 1
                prev[ob] = (n, cname)
            remaining[ob] -= 1
            if remaining[ob] == 0:
                order.append(ob)
    if seen != len(nets):
        print(f"levels.py: a combinational loop ({len(nets) - seen} nets on or after it)",
              file=sys.stderr)
        return 1

    end = max(depth, key=lambda n: depth[n]) if depth else None
    path = []
    n = end
    while n in prev:
        n, cname = prev[n]
        path.append(cname)
    path.reverse()
    types = defaultdict(int)
    for cname in path:
        types[cells[cname]["type"]] += 1
    names = {}
    for nname, nd in mod["netnames"].items():
        for b in nd["bits"]:
            if isinstance(b, int) and (b not in names or names[b].startswith("$")):
                names[b] = nname
    res = {
        "levels": depth[end] if end is not None else 0,
        "by_type": dict(sorted(types.items())),
        "from_net": names.get(n, str(n)),
        "to_net": names.get(end, str(end)),
    }
    mix = ", ".join(f"{v} {k}" for k, v in res["by_type"].items())
    print(f"  longest register-to-register path: {res['levels']} logic levels ({mix})")
    print(f"    from {res['from_net']}  to {res['to_net']}")
    if a.json:
        json.dump(res, open(a.json, "w"), indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
