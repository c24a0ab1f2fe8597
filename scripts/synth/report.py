#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Reads the outputs of scripts/synth.sh in build/synth/, prints the figures,
writes results.json, and checks or updates scripts/synth/baseline.json.

--check fails when any resource count in the baseline's entry for these tops
grew by more than 10 % (a count that was 0 and is no longer 0 counts as grown).
"""
import argparse
import json
import os
import re
import sys

TOLERANCE = 0.10

XILINX_FF = ("FDRE", "FDSE", "FDCE", "FDPE", "LDCE", "LDPE")
XILINX_LUTRAM = ("RAM32X1D", "RAM32X1S", "RAM64X1D", "RAM64X1S", "RAM128X1D", "RAM128X1S",
                 "RAM256X1S", "RAM32M", "RAM64M")
XILINX_SRL = ("SRL16E", "SRLC32E")


def load(path):
    with open(path) as f:
        return json.load(f)


def cells_of(stat, modules):
    """Cell counts of the given modules, from Yosys 'stat -json'."""
    total = {}
    for name, m in stat["modules"].items():
        if name.lstrip("\\") in modules:
            for cell, n in m["num_cells_by_type"].items():
                total[cell] = total.get(cell, 0) + n
    return total


def xilinx_counts(cells):
    n = lambda names: sum(cells.get(c, 0) for c in names)
    return {
        "LUT": n([f"LUT{i}" for i in range(1, 7)]) + n(["LUT6_2"]),
        "FF": n(XILINX_FF),
        "DSP48": n(["DSP48E1"]),
        # RAMB36 equivalents: a RAMB18 is half of one.
        "BRAM": n(["RAMB36E1"]) + n(["RAMB18E1"]) / 2,
        "CARRY4": n(["CARRY4"]),
        "LUTRAM": n(XILINX_LUTRAM),
        "SRL": n(XILINX_SRL),
    }


def ice40_counts(cells):
    return {
        "LUT4": cells.get("SB_LUT4", 0),
        "FF": sum(v for k, v in cells.items() if k.startswith("SB_DFF")),
        "SB_MAC16": cells.get("SB_MAC16", 0),
        "BRAM": sum(v for k, v in cells.items() if k.startswith("SB_RAM40_4K")),
        "SPRAM": cells.get("SB_SPRAM256KA", 0),
        "SB_CARRY": cells.get("SB_CARRY", 0),
    }


UTIL = re.compile(r"^Info:\s+(\w+):\s+(\d+)/\s*(\d+)\s+(\d+)%")
FMAX = re.compile(r"Max frequency for clock\s+'([^']+)': ([\d.]+) MHz \((PASS|FAIL) at ([\d.]+) MHz\)")


def nextpnr_result(d):
    log = open(os.path.join(d, "nextpnr.log")).read().splitlines()
    rc = int(open(os.path.join(d, "nextpnr.rc")).read())
    util, fmax, errors = {}, {}, []
    for line in log:
        m = UTIL.match(line)
        if m:
            # The first utilisation block is the one after packing; keep it.
            util.setdefault(m.group(1), [int(m.group(2)), int(m.group(3))])
        m = FMAX.search(line)
        if m:
            fmax[m.group(1)] = float(m.group(2))  # the last figure is post-route
        if line.startswith("ERROR:"):
            errors.append(line[len("ERROR:"):].strip())
    over = {k: v for k, v in util.items() if v[0] > v[1]}
    res = {
        "device": "iCE40 UP5K (sg48)",
        "target_mhz": 40.0,
        "routed": rc == 0,
        "utilisation": util,
        "over_capacity": over,
        "fmax_mhz": min(fmax.values()) if fmax else None,
        "errors": errors,
    }
    rep = os.path.join(d, "nextpnr_report.json")
    if rc == 0 and os.path.exists(rep):
        paths = load(rep).get("critical_paths", [])
        if paths and paths[0].get("path"):
            segs = paths[0]["path"]
            routing = sum(s["delay"] for s in segs if s["type"] == "routing")
            res["critical_path"] = {
                "source": segs[0]["to"]["cell"], "sink": segs[-1]["to"]["cell"],
                "ns": round(sum(s["delay"] for s in segs), 2), "routing_ns": round(routing, 2),
                "logic_cells": sum(1 for s in segs if s["type"] == "logic")}
    return res


def collect(d, tops):
    res = {"tops": tops, "seconds": int(open(os.path.join(d, "seconds")).read())}
    pf = os.path.join(d, "params")
    res["params"] = open(pf).read().split() if os.path.exists(pf) else []
    if os.path.exists(os.path.join(d, "xilinx_stat.json")):
        stat = load(os.path.join(d, "xilinx_stat.json"))
        # Flattened into the top (several tops: into the pass-through wrapper).
        xtop = tops[0] if len(tops) == 1 else "atmd_synth_wrapper"
        res["xilinx"] = xilinx_counts(cells_of(stat, {xtop}))
        lv = os.path.join(d, "xilinx_levels.json")
        if os.path.exists(lv):
            res["xilinx"]["levels"] = load(lv)
    if os.path.exists(os.path.join(d, "ice40_stat.json")):
        stat = load(os.path.join(d, "ice40_stat.json"))
        res["ice40"] = {
            "core": ice40_counts(cells_of(stat, set(tops))),
            "wrapper": ice40_counts(cells_of(stat, {"atmd_synth_wrapper"})),
            "wrapper_bits": load(os.path.join(d, "wrapper.json")),
            "pnr": nextpnr_result(d),
        }
    return res


def pct(used, avail):
    return f"{100.0 * used / avail:.0f} %" if avail else "-"


def print_results(r):
    print(f"\n=== {' + '.join(r['tops'])} ===")
    if "xilinx" in r:
        x = r["xilinx"]
        print("Xilinx 7-series, Yosys synth_xilinx, out of context (no IO buffers):")
        print(f"  LUT {x['LUT']}  FF {x['FF']}  DSP48E1 {x['DSP48']}  BRAM (RAMB36 eq.) {x['BRAM']:g}"
              f"  | CARRY4 {x['CARRY4']}  LUTRAM {x['LUTRAM']}  SRL {x['SRL']}")
        if "levels" in x:
            lv = x["levels"]
            mix = ", ".join(f"{v} {k}" for k, v in lv["by_type"].items())
            print(f"  longest register-to-register path: {lv['levels']} logic levels ({mix}),"
                  f" {lv['from_net']} -> {lv['to_net']}")
    if "ice40" in r:
        i, p = r["ice40"]["core"], r["ice40"]["pnr"]
        w, wb = r["ice40"]["wrapper"], r["ice40"]["wrapper_bits"]
        print("iCE40, Yosys synth_ice40 -dsp, the core alone (yosys stat):")
        print(f"  LUT4 {i['LUT4']}  FF {i['FF']}  SB_MAC16 {i['SB_MAC16']}  BRAM {i['BRAM']}"
              f"  SPRAM {i['SPRAM']}  | SB_CARRY {i['SB_CARRY']}")
        print(f"  pin wrapper adds LUT4 {w['LUT4']}  FF {w['FF']} ({wb['input_bits']} input bits shifted in, "
              f"{wb['output_bits']} output bits XOR-folded to {wb['lanes']} pins)")
        u = p["utilisation"]
        print(f"nextpnr-ice40 {p['device']} at {p['target_mhz']:g} MHz, core + wrapper:")
        for k in ("ICESTORM_LC", "ICESTORM_DSP", "ICESTORM_RAM", "ICESTORM_SPRAM", "SB_IO", "SB_GB"):
            if k in u:
                flag = "  <-- over capacity" if k in p["over_capacity"] else ""
                print(f"  {k:15} {u[k][0]:6} / {u[k][1]:5}  {pct(*u[k]):>7}{flag}")
        if p["routed"]:
            verdict = "meets" if p["fmax_mhz"] >= p["target_mhz"] else "FAILS"
            print(f"  fits; routed; max frequency {p['fmax_mhz']:.2f} MHz ({verdict} {p['target_mhz']:g} MHz)")
            if "critical_path" in p:
                c = p["critical_path"]
                print(f"  critical path {c['ns']} ns ({c['routing_ns']} ns routing, {c['logic_cells']} logic"
                      f" cells): {c['source']} -> {c['sink']}")
        elif p["over_capacity"]:
            lim = ", ".join(f"{k} {v[0]}/{v[1]}" for k, v in p["over_capacity"].items())
            print(f"  DOES NOT FIT the UP5K: {lim}; no placement, so no fmax")
        else:
            print(f"  place and route FAILED: {'; '.join(p['errors']) or 'see nextpnr.log'}")
    print(f"  ({r['seconds']} s)")


def checked_counts(r):
    """The counts the baseline holds, flat: {'xilinx.LUT': n, ...}."""
    out = {}
    for k in ("LUT", "FF", "DSP48", "BRAM", "CARRY4", "LUTRAM", "SRL"):
        if "xilinx" in r:
            out[f"xilinx.{k}"] = r["xilinx"][k]
    if "xilinx" in r and "levels" in r["xilinx"]:
        out["xilinx.logic_levels"] = r["xilinx"]["levels"]["levels"]
    if "ice40" in r:
        for k in ("LUT4", "FF", "SB_MAC16", "BRAM", "SPRAM", "SB_CARRY"):
            out[f"ice40.{k}"] = r["ice40"]["core"][k]
        u = r["ice40"]["pnr"]["utilisation"]
        for k in ("ICESTORM_LC", "ICESTORM_DSP", "ICESTORM_RAM"):
            if k in u:
                out[f"ice40.pnr.{k}"] = u[k][0]
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir")
    ap.add_argument("--tops", nargs="+")
    ap.add_argument("--baseline")
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--update-baseline", action="store_true")
    ap.add_argument("--blocks", nargs="+", help="per-module result folders: print a table")
    ap.add_argument("--list-modules", help="Yosys dump: print the modules under --tops")
    a = ap.parse_args()

    if a.list_modules:
        # $paramod$<hash>\name -> name: blocks are synthesized with default parameters.
        # ($paramod\name\P=value: the name is the second field.)
        names = {m.split("\\")[1] if m.startswith("$paramod") else m
                 for m in load(a.list_modules)["modules"]}
        print(" ".join(sorted(names - set(a.tops))))
        return 0

    if a.blocks:
        print("\n=== each module alone (Xilinx out of context; iCE40 UP5K core + pin wrapper) ===")
        print(f"{'module':22} {'LUT':>6} {'FF':>5} {'DSP48':>5} | {'LUT4':>6} {'FF':>5} {'MAC16':>5} "
              f"{'LC used':>8} {'fit':>4} {'fmax MHz':>9}")
        for d in a.blocks:
            name = os.path.basename(d)
            r = collect(d, [name])
            row = f"{name:22} "
            if "xilinx" in r:  # a flow skipped (--no-xilinx / --no-ice40) prints "-"
                x = r["xilinx"]
                row += f"{x['LUT']:6} {x['FF']:5} {x['DSP48']:5} | "
            else:
                row += f"{'-':>6} {'-':>5} {'-':>5} | "
            if "ice40" in r:
                i, p = r["ice40"]["core"], r["ice40"]["pnr"]
                lc = p["utilisation"].get("ICESTORM_LC", [0, 0])[0]
                fmax = f"{p['fmax_mhz']:.2f}" if p["routed"] and p["fmax_mhz"] else "-"
                row += (f"{i['LUT4']:6} {i['FF']:5} {i['SB_MAC16']:5} {lc:8} "
                        f"{'yes' if p['routed'] else 'no':>4} {fmax:>9}")
            else:
                row += f"{'-':>6} {'-':>5} {'-':>5} {'-':>8} {'-':>4} {'-':>9}"
            print(row)
            with open(os.path.join(d, "results.json"), "w") as f:
                json.dump(r, f, indent=2)
        return 0

    r = collect(a.dir, a.tops)
    with open(os.path.join(a.dir, "results.json"), "w") as f:
        json.dump(r, f, indent=2)
        f.write("\n")
    print_results(r)

    key = "+".join(a.tops)
    base = load(a.baseline) if os.path.exists(a.baseline) else {}
    now = checked_counts(r)
    if a.update_baseline:
        base[key] = {"counts": now, "fmax_mhz": r.get("ice40", {}).get("pnr", {}).get("fmax_mhz"),
                     "fits_up5k": r.get("ice40", {}).get("pnr", {}).get("routed"),
                     "params": r.get("params", []), "seconds": r["seconds"]}
        with open(a.baseline, "w") as f:
            json.dump(base, f, indent=2, sort_keys=True)
            f.write("\n")
        print(f"synth: baseline for {key} written to {os.path.relpath(a.baseline)}")
        return 0
    if a.check:
        if key not in base:
            print(f"synth: no baseline for {key}: run bash scripts/synth.sh --update-baseline")
            return 1
        grown = []
        for k, old in base[key]["counts"].items():
            if k not in now:
                continue  # flow skipped in this run
            new = now[k]
            if new > old * (1 + TOLERANCE) and new > old:
                grown.append(f"{k}: {old:g} -> {new:g}")
        if grown:
            print("synth: check FAILED, grown more than 10 % over the baseline:\n  " + "\n  ".join(grown))
            return 1
        print(f"synth: check passed ({len(base[key]['counts'])} counts within 10 % of the baseline)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
