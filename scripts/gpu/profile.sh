#!/usr/bin/env bash
# profile: Nsight Compute counters of the cuda kernel, one frame a scene and math mode
#
# Why the cuda kernel does not reach its floor (docs/design.md "Floors"), measured with Nsight
# Compute (ncu, on the host with the CUDA toolkit) rather than guessed. For each scene one frame
# of `isotrace render --path cuda` at 1920x1080 in the display set, after two warm-up frames, is
# profiled for the counters that tell the candidate causes apart:
#   - the share of the kernel's time the SMs were busy at all (sm__cycles_active / elapsed):
#     low means ramp-up, tail or too few waves, not the arithmetic;
#   - issue-slot use and IPC: what share of the SMs' issue bandwidth the kernel used;
#   - achieved occupancy against the registers' limit;
#   - the lanes active per issued instruction (32 = no divergence);
#   - the FMA and XU (SFU) pipes' use, DRAM throughput;
#   - per issued instruction, the cycles a warp spent stalled, by reason (long scoreboard =
#     waiting on memory, wait / short scoreboard = dependent arithmetic latency, math pipe
#     throttle = pipe saturated, no instruction = instruction cache, branch resolving, ...).
# Prints one table a scene and a stall table; the raw CSVs go to $OUT. PROFILE_SCENES overrides
# the scenes, PROFILE_MATH the cuda math modes (default fmad fmad-outline fast), PROFILE_SIZE
# the size.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 2
out="${OUT:-$PWD/gpu-out/profile}"
mkdir -p "$out"
# shellcheck source=/dev/null  # the bundle's (scripts/make-bundle.sh writes it)
source bundle/env.sh
ISOTRACE_CACHE_DIR="$(mktemp -d)"
export ISOTRACE_CACHE_DIR
ncu="$(command -v ncu || ls /usr/local/cuda*/bin/ncu 2>/dev/null | head -n 1)"
[[ -x "$ncu" ]] || { echo "profile: no ncu on this host"; exit 1; }
size="${PROFILE_SIZE:-1920x1080}"
read -r -a scenes <<<"${PROFILE_SCENES:-scenes/poster/three-spheres.toml scenes/poster/torus.toml scenes/poster/blobby.toml scenes/heavy/chmutov-50.toml scenes/heavy/ripples-8.toml scenes/heavy/blobby-75.toml}"
# fast beside fmad: how much of fmad's cost on the transcendental scenes is instruction fetch;
# MODE-outline is MODE with --cuda-libm outline (docs/cuda-kernel.md "Out-of-line libm").
read -r -a maths <<<"${PROFILE_MATH:-fmad fmad-outline fast}"

stalls=(long_scoreboard short_scoreboard wait math_pipe_throttle mio_throttle lg_throttle
  not_selected selected barrier no_instruction branch_resolving dispatch_stall drain misc)
metrics=(gpu__time_duration.sum sm__cycles_active.avg.pct_of_peak_sustained_elapsed
  smsp__issue_active.avg.pct_of_peak_sustained_active sm__inst_executed.avg.per_cycle_active
  sm__warps_active.avg.pct_of_peak_sustained_active
  smsp__thread_inst_executed_per_inst_executed.ratio
  sm__pipe_fma_cycles_active.avg.pct_of_peak_sustained_active
  sm__inst_executed_pipe_xu.avg.pct_of_peak_sustained_active
  dram__throughput.avg.pct_of_peak_sustained_elapsed launch__registers_per_thread
  launch__occupancy_limit_registers launch__waves_per_multiprocessor
  smsp__average_warp_latency_per_inst_issued.ratio)
for s in "${stalls[@]}"; do metrics+=("smsp__average_warps_issue_stalled_${s}_per_issue_active.ratio"); done
joined="$(IFS=,; echo "${metrics[*]}")"

for scene in "${scenes[@]}"; do
  for math in "${maths[@]}"; do
    name="$(basename "$scene" .toml)-$math"
    libm=inline
    [[ "$math" == *-outline ]] && libm=outline
    render=(bundle/isotrace render "$scene" --path cuda --cuda-math "${math%-outline}"
      --cuda-libm "$libm" --size "$size"
      --channels display --warmup 2 --frames 1 -o "$(mktemp -d)/frame.png")
    profile=("$ncu" --target-processes all -k isotrace_render --launch-skip 2 --launch-count 1 --csv)
    timeout 120 "${profile[@]}" --metrics "$joined" --page raw "${render[@]}" \
      >"$out/$name.csv" 2>"$out/$name.log" ||
      { echo "$name: ncu failed:"; tail -n 5 "$out/$name.log"; }
    # A metric this ncu does not know fails the whole list: then the standard sections, whose
    # tables name the same quantities (no stall breakdown), into NAME.details.csv.
    if (($(grep -c '^"' "$out/$name.csv") < 3)); then
      timeout 120 "${profile[@]}" --section SpeedOfLight --section Occupancy --section LaunchStats \
        --section SchedulerStats --section WarpStateStats --page details "${render[@]}" \
        >"$out/$name.details.csv" 2>>"$out/$name.log" ||
        { echo "$name: ncu's sections failed too:"; tail -n 5 "$out/$name.log"; }
      grep -E '"(Duration|Compute \(SM\) Throughput|Memory Throughput|Achieved Occupancy|Registers Per Thread|Waves Per SM|Issue Slots Busy|No Eligible|Eligible Warps Per Scheduler|Warp Cycles Per Issued Instruction)"' \
        "$out/$name.details.csv" | awk -F'","' -v n="$name" '{print n ": " $(NF-2) " = " $NF " " $(NF-1)}' | tr -d '"'
    fi
  done
done

# The table of every kernel profiled (scripts/ncu-table.py reads the CSVs).
python3 scripts/ncu-table.py "$out"
