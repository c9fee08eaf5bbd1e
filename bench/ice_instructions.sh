#!/usr/bin/env bash
# ice_instructions.sh — instructions per material-cell update of an ICE step, counted, not timed.
#
# Why: on a shared or virtual machine the rate of the same binary scatters by tens of percent
# between minutes (docs/performance.md), while the number of instructions a step executes is
# exact and repeatable; set beside the rate it separates the work a step does from how fast the
# core gets through it (instructions per cycle, memory stalls). Not a rate: it says nothing of
# cache misses, vector width or latency chains.
#
# What it runs: bench/ice_step_driver.cpp (ice_bench's explosion problem on one thread: the same
# grid, materials, vortex, patches and options) under callgrind, K and K + 10 steps; the
# difference over 10 steps, cells and materials is the steady step's count (set-up, first-touch
# and the warm-up steps cancel). Per function: every function above 1 % of the step.
# With CLOVERLEAF=<path to a built clover_leaf>, the same K / K + 10 difference for CloverLeaf
# (UK-MAC/CloverLeaf_ref, built outside the project, e.g. scripts/peers/cloverleaf.sh) on an n²
# copy of its benchmark deck (clover_bm.in's states, test_problem off), OMP_NUM_THREADS=1 (with
# more threads callgrind serialises them and counts the spin-waits of OpenMP barriers).
#
# Usage: bench/ice_instructions.sh [dim:n:materials ...]     (default: 2:256:1 3:48:1 2:128:3)
#   env BUILD (build/release), K (5), KEEP (a folder: keep the driver and callgrind files),
#       CLOVERLEAF (a clover_leaf binary; run for each 2D size given)
# About 20-60 s per configuration (callgrind runs 50-100 times slower than native).
# Needs valgrind (Debian package valgrind).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/bench/valgrind_common.sh"
build=${BUILD:-$root/build/release}
K=${K:-5}
configs=("$@")
[ ${#configs[@]} -eq 0 ] && configs=(2:256:1 3:48:1 2:128:3)
command -v valgrind >/dev/null || { echo "ice_instructions: valgrind not found (apt-get install valgrind)" >&2; exit 1; }
for lib in libbcf_mpmice_ice.a libbcf_mpmice_eos.a; do
  [ -f "$build/plugins/mpmice/$lib" ] || { echo "ice_instructions: $build/plugins/mpmice/$lib missing: build it first" >&2; exit 1; }
done
if [ -n "${CLOVERLEAF:-}" ] && [ ! -x "$CLOVERLEAF" ]; then
  echo "ice_instructions: CLOVERLEAF=$CLOVERLEAF is not an executable" >&2; exit 1
fi
prepare_ice_driver ice_instructions

# The self counts (instructions in the function itself) of a callgrind file, "count<TAB>name" lines.
self_counts() {
  callgrind_annotate --threshold=100 "$1" 2>/dev/null |
    awk '/PROGRAM TOTALS/ { next }
         match($0, /^ *[0-9,]+ \( *[0-9.]+%\)  /) {
           count = substr($0, 1, RLENGTH); sub(/\(.*/, "", count); gsub(/[ ,]/, "", count)
           name = substr($0, RLENGTH + 1); sub(/ \[[^]]*\]$/, "", name); sub(/^\?\?\?:/, "", name)
           print count "\t" name }'
}

# Prints the total and the functions above 1 % of the difference of two callgrind files, per
# unit (material-cell updates over the 10 steps).
report() {  # label short long units
  join -t $'\t' -a 1 -a 2 -e 0 -o 0,1.1,2.1 -1 2 -2 2 <(self_counts "$2" | sort -t $'\t' -k2,2) \
    <(self_counts "$3" | sort -t $'\t' -k2,2) |
    awk -F '\t' -v label="$1" -v u="$4" '{ d = ($3 - $2) / u; total += d; name[NR] = $1; v[NR] = d }
      END { printf "%s: %.0f instructions per material-cell update\n", label, total
            for (i = 1; i <= NR; ++i) if (v[i] > 0.01 * total) printf "  %8.1f  %s\n", v[i], substr(name[i], 1, 110) }' |
    { read -r head; echo "$head"; sort -k1,1 -g -r; }
}

for config in "${configs[@]}"; do
  IFS=: read -r dim n materials <<< "$config"
  [[ "$dim" =~ ^[123]$ && "$n" =~ ^[0-9]+$ && "$materials" =~ ^[1-4]$ ]] ||
    { echo "ice_instructions: '$config' is not dim:n:materials (dim 1-3, materials 1-4)" >&2; exit 2; }
  for steps in "$K" $((K + 10)); do
    OMP_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$work/ice.$config.$steps.out" \
      "$work/driver" "$dim" "$n" "$materials" "$steps" 0 > "$work/ice.$config.$steps.log" 2>&1 ||
      { echo "ice_instructions: the run failed, see $work/ice.$config.$steps.log" >&2; exit 1; }
  done
  report "ICE $config" "$work/ice.$config.$K.out" "$work/ice.$config.$((K + 10)).out" $((10 * n ** dim * materials))
  if [ -n "${CLOVERLEAF:-}" ] && [ "$dim" = 2 ] && [ "$materials" = 1 ]; then
    for steps in "$K" $((K + 10)); do
      deck="$work/clover.$n.$steps"
      write_cloverleaf_deck "$deck" "$n" "$steps"
      (cd "$deck" && OMP_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$deck/callgrind.out" \
        "$CLOVERLEAF" > run.log 2>&1) || { echo "ice_instructions: CloverLeaf failed, see $deck/run.log" >&2; exit 1; }
    done
    report "CloverLeaf ${n}x$n" "$work/clover.$n.$K/callgrind.out" "$work/clover.$n.$((K + 10))/callgrind.out" $((10 * n * n))
  fi
done
