#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Synthesis of the RTL: Yosys for Xilinx 7-series (out of context, resource
# counts) and Yosys + nextpnr for a Lattice iCE40 UP5K at 40 MHz (fit, use,
# fmax). Not part of CI: atmd_core takes about 20 minutes of CPU (32 minutes
# wall on a loaded 2-core machine); atmd_fast_path alone about 2 minutes.
#
#   bash scripts/synth.sh                    synthesize, print the figures
#   bash scripts/synth.sh --check            also fail if a count grew > 10 % over
#                                            scripts/synth/baseline.json
#   bash scripts/synth.sh --update-baseline  record this run as the baseline
#   bash scripts/synth.sh --blocks           also each submodule alone (not checked)
#   --top "A [B ...]"  top module(s); default atmd_core if rtl/atmd_core.sv
#                      exists, else atmd_fast_path (or SYNTH_TOP)
#   --param N=V        a top's parameter (repeatable; or SYNTH_PARAMS "N=V ...");
#                      default for atmd_core TracePorts=0, the production
#                      build (the trace ports tied off; see rtl/atmd_core.sv)
#   --files "F ..."    RTL files; default rtl/*.sv (or SYNTH_FILES), included
#                      files from rtl/ and rtl/generated/ (or SYNTH_INCDIRS)
#   --no-ice40 / --no-xilinx   skip one flow
#   --out DIR          outputs there instead of build/synth/
#   --reuse            report (and --check / --update-baseline) the last run's
#                      outputs in build/synth/ without synthesizing again
#
# Logs, netlists and results.json go to build/synth/ (not committed).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
py=/usr/bin/python3

mode=run
blocks=0
reuse=0
out_arg=build/synth
do_ice40=1
do_xilinx=1
if [ -f rtl/atmd_core.sv ]; then top_default=atmd_core; else top_default=atmd_fast_path; fi
tops=${SYNTH_TOP:-$top_default}
files=${SYNTH_FILES:-}
params=${SYNTH_PARAMS:-}
params_set=${SYNTH_PARAMS:+1}
while [ $# -gt 0 ]; do
  case "$1" in
    --check) mode=check ;;
    --update-baseline) mode=update ;;
    --blocks) blocks=1 ;;
    --reuse) reuse=1 ;;
    --top) tops=$2; shift ;;
    --files) files=$2; shift ;;
    --param) params+=" $2"; params_set=1; shift ;;
    --out) out_arg=$2; shift ;;
    --no-ice40) do_ice40=0 ;;
    --no-xilinx) do_xilinx=0 ;;
    -h|--help) sed -n '2,21p' "$0"; exit 0 ;;
    *) echo "synth.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
if [ -z "$files" ]; then files=$(ls "$root"/rtl/*.sv); fi
if [ -z "$params_set" ] && [ "$tops" = atmd_core ]; then params="TracePorts=0"; fi
# Yosys commands that set the parameters on every top that has them.
chparams=""
for nv in $params; do
  case "$nv" in *=*) ;; *) echo "synth.sh: --param wants NAME=VALUE, got '$nv'" >&2; exit 2 ;; esac
  chparams+="chparam -set ${nv%%=*} ${nv#*=} ${tops};"
done
abs_files=""
# The generated package first (the modules name its constants), unless given.
pkg="$root/rtl/generated/atmd_pkg.sv"
case " $files " in *atmd_pkg.sv*) ;; *) [ -f "$pkg" ] && abs_files=" $(realpath "$pkg")" ;; esac
for f in $files; do abs_files+=" $(realpath "$f")"; done
# `include search path: rtl/ and the generated register map (SYNTH_INCDIRS).
incdirs=${SYNTH_INCDIRS:-rtl rtl/generated}
for d in $incdirs; do [ -d "$d" ] && abs_files="-I$(realpath "$d") $abs_files"; done

for tool in yosys nextpnr-ice40; do
  command -v "$tool" >/dev/null || { echo "synth.sh: $tool missing (bash scripts/setup.sh)" >&2; exit 2; }
done

mkdir -p "$out_arg"
out=$(realpath "$out_arg")
start=$(date +%s)

# synth_ice40's coarse stage without the ice40_dsp pass: Yosys 0.23's
# ice40_dsp asserts (nusers(O.extract_end(i)) <= 1, upstream issue 4155, fixed
# after 0.49) on these wide multiplies. The multiplies still map to SB_MAC16;
# only the packing of neighbouring adders and registers into the MAC is lost.
ice40_coarse() {
  cat <<'EOF'
opt_expr
opt_clean
check
opt -nodffe -nosdff
fsm
opt
wreduce
peepopt
opt_clean
share
techmap -map +/cmp2lut.v -D LUT_WIDTH=4
opt_expr
opt_clean
memory_dff
wreduce t:$mul
techmap -map +/mul2dsp.v -map +/ice40/dsp_map.v -D DSP_A_MAXWIDTH=16 -D DSP_B_MAXWIDTH=16 -D DSP_A_MINWIDTH=2 -D DSP_B_MINWIDTH=2 -D DSP_Y_MINWIDTH=11 -D DSP_NAME=$__MUL16X16
select a:mul2dsp
setattr -unset mul2dsp
opt_expr -fine
wreduce
select -clear
chtype -set $mul t:$__soft_mul
alumacc
opt
memory -nomap
opt_clean
EOF
}

# run_flow DIR "TOP ..." : both flows for one set of tops, results in DIR.
run_flow() {
  local dir=$1 tset=$2
  local -a tl
  read -r -a tl <<< "$tset"
  mkdir -p "$dir"
  local t0
  t0=$(date +%s)

  # Port lists of the tops, for the wrappers (hierarchy -top keeps one top:
  # one dump per top, merged).
  local t
  for t in "${tl[@]}"; do
    yosys -q -l "$dir/ports_$t.log" -p "read_verilog -sv $abs_files; $chparams hierarchy -top $t; proc; \
      write_json $dir/ports_$t.json" >/dev/null 2>&1 ||
      { echo "synth.sh: Yosys could not read the RTL for $t (see $dir/ports_$t.log)" >&2; return 1; }
  done
  $py - "$dir" "${tl[@]}" <<'EOF2'
import json, sys
d, tops = sys.argv[1], sys.argv[2:]
merged = {"modules": {}}
for t in tops:
    merged["modules"].update(json.load(open(f"{d}/ports_{t}.json"))["modules"])
json.dump(merged, open(f"{d}/ports.json", "w"))
EOF2

  local xtop=${tl[0]} xfiles=$abs_files
  if [ ${#tl[@]} -gt 1 ]; then
    $py "$root/scripts/synth/gen_wrapper.py" --ports "$dir/ports.json" --tops "${tl[@]}" --mode pass \
      --out "$dir/wrapper_pass.sv"
    xtop=atmd_synth_wrapper
    xfiles+=" $dir/wrapper_pass.sv"
  fi
  $py "$root/scripts/synth/gen_wrapper.py" --ports "$dir/ports.json" --tops "${tl[@]}" --mode pins \
    --out "$dir/wrapper_pins.sv" --info "$dir/wrapper.json"

  if [ $do_xilinx = 1 ]; then
    # Out of context (-noiopad): the core inside a larger design, no pins.
    cat > "$dir/xilinx.ys" <<EOF
read_verilog -sv $xfiles
$chparams
synth_xilinx -top $xtop -flatten -noiopad
tee -q -o $dir/xilinx_stat.txt stat
tee -q -o $dir/xilinx_stat.json stat -json
write_json $dir/xilinx.json
EOF
    echo "synth: Xilinx 7-series (synth_xilinx) of $tset ..."
    yosys -q -l "$dir/xilinx.log" "$dir/xilinx.ys" >/dev/null 2>&1 ||
      { echo "synth.sh: synth_xilinx failed (see $dir/xilinx.log)" >&2; return 1; }
    # Logic levels of the longest register-to-register path (scripts/synth/levels.py).
    $py "$root/scripts/synth/levels.py" "$dir/xilinx.json" "$xtop" --json "$dir/xilinx_levels.json" \
      > "$dir/xilinx_levels.txt" ||
      { echo "synth.sh: levels.py failed (see $dir/xilinx_levels.txt)" >&2; return 1; }
  fi

  if [ $do_ice40 = 1 ]; then
    # The cores keep their own level of hierarchy until after mapping, so
    # stat counts them apart from the wrapper; flattened for nextpnr.
    {
      echo "read_verilog -sv $abs_files $dir/wrapper_pins.sv"
      echo "$chparams"
      echo "setattr -mod -set keep_hierarchy 1 ${tl[*]}"
      echo "synth_ice40 -top atmd_synth_wrapper -device u -dsp -run :coarse"
      ice40_coarse
      echo "synth_ice40 -top atmd_synth_wrapper -device u -dsp -run map_ram:blif"
      echo "tee -q -o $dir/ice40_stat.txt stat"
      echo "tee -q -o $dir/ice40_stat.json stat -json"
      echo "setattr -mod -unset keep_hierarchy ${tl[*]}"
      echo "flatten"
      echo "opt_clean"
      echo "write_json $dir/ice40.json"
    } > "$dir/ice40.ys"
    echo "synth: iCE40 (synth_ice40 -dsp) of $tset ..."
    yosys -q -l "$dir/ice40.log" "$dir/ice40.ys" >/dev/null 2>&1 ||
      { echo "synth.sh: synth_ice40 failed (see $dir/ice40.log)" >&2; return 1; }
    echo "synth: nextpnr-ice40 --up5k --package sg48 --freq 40 ..."
    rm -f "$dir/nextpnr_report.json"
    # Exit status kept in the results: a design that does not fit is a result.
    set +e
    # The committed constraints: the 40 MHz clock, and the wrapper's pins
    # when it has all eight output lanes (a small block's wrapper has fewer).
    local -a cons=(--pre-pack "$root/rtl/constraints/atmd_clocks.py")
    grep -q '\[7:0\] *fold_o' "$dir/wrapper_pins.sv" &&
      cons+=(--pcf "$root/rtl/constraints/atmd_up5k_sg48.pcf")
    nextpnr-ice40 --up5k --package sg48 --freq 40 --timing-allow-fail --seed 1 "${cons[@]}" \
      --json "$dir/ice40.json" --asc "$dir/ice40.asc" --report "$dir/nextpnr_report.json" \
      > "$dir/nextpnr.log" 2>&1
    echo $? > "$dir/nextpnr.rc"
    # Placed: two more seeds, each seed's fmax (timing is checked on all three).
    if [ "$(cat "$dir/nextpnr.rc")" = 0 ]; then
      local seed
      for seed in 2 3; do
        nextpnr-ice40 --up5k --package sg48 --freq 40 --timing-allow-fail --seed $seed "${cons[@]}" \
          --json "$dir/ice40.json" --report "$dir/nextpnr_report_seed$seed.json" \
          > "$dir/nextpnr_seed$seed.log" 2>&1
      done
      $py - "$dir" <<'EOF3'
import json, sys
d = sys.argv[1]
for seed, f in ((1, "nextpnr_report.json"), (2, "nextpnr_report_seed2.json"),
                (3, "nextpnr_report_seed3.json")):
    try:
        r = json.load(open(f"{d}/{f}"))
        fm = min(v["achieved"] for v in r["fmax"].values())
        print(f"  seed {seed}: fmax {fm:.1f} MHz (40 MHz constraint {'met' if fm >= 40 else 'MISSED'})")
    except (OSError, KeyError, ValueError):
        print(f"  seed {seed}: no timing report")
EOF3
    fi
    set -e
  fi
  echo $(( $(date +%s) - t0 )) > "$dir/seconds"
  echo "$tset" > "$dir/tops"
}

if [ $reuse = 1 ]; then
  [ -f "$out/tops" ] || { echo "synth.sh: --reuse: no previous run in build/synth/" >&2; exit 2; }
  tops=$(cat "$out/tops")
  params=$(cat "$out/params" 2>/dev/null || true)
else
  echo "synth: top $tops, parameters: ${params:-(defaults)}"
  mkdir -p "$out"
  echo "$params" > "$out/params"
  run_flow "$out" "$tops"
fi
[ -n "$params" ] && echo "synth: $tops built with $params"

report_args=(--dir "$out" --tops $tops --baseline "$root/scripts/synth/baseline.json")
[ $mode = check ] && report_args+=(--check)
[ $mode = update ] && report_args+=(--update-baseline)
rc=0
$py "$root/scripts/synth/report.py" "${report_args[@]}" || rc=$?

if [ $blocks = 1 ]; then
  # Every module under the top(s), each alone through both flows (with its
  # default parameters).
  mods=$($py "$root/scripts/synth/report.py" --list-modules "$out/ports.json" --tops $tops)
  block_dirs=()
  for m in $mods; do
    run_flow "$out/blocks/$m" "$m"
    block_dirs+=("$out/blocks/$m")
  done
  $py "$root/scripts/synth/report.py" --blocks "${block_dirs[@]}"
fi

# Wall time depends on the machine's load; the tools' CPU time less so.
times > "$out/times.txt"  # not in a subshell: it must see this shell's children
cpu=$(tail -1 "$out/times.txt")
echo "synth: done in $(( $(date +%s) - start )) s wall, tools' CPU user/sys ${cpu} (logs in ${out#$root/}/)"
exit $rc
