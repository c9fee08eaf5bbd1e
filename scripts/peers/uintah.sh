#!/usr/bin/env bash
# Build Uintah's `sus` (Uintah/Uintah, the University of Utah's ICE/MPM framework) and time it
# on ICE problems as a peer for the ICE solver's cell-update rate (docs/performance.md, "ICE solver").
#
# Usage: scripts/peers/uintah.sh CHECKOUT [WORKDIR] [STEPS]
#   CHECKOUT  an unpacked Uintah tree (the directory holding src/configure; fetched beforehand,
#             nothing is downloaded)
#   WORKDIR   where to build and run, outside the project (default /tmp/peers/uintah-build)
#   STEPS     time steps per problem (default 40)
# Build: autoconf configure, optimised (-O2, assertions off), ICE and MPM only, no hypre, no
# PETSc, OpenMPI wrappers, then `make -j2 sus`. Runs (one MPI rank, no threads, output off):
#   bw3d   inputs/ICE/BwSmall.ups as shipped: 50^3 single-material blast wave, 2 patches
#   exp2d  inputs/ICE/explosion.ups (Toro's 2D explosion) with AMR off, 256x256x1 cells on 4x4
#          patches
# Rate = cells x steps / wall seconds over the steps after the first SKIP (default 5), from the
# "Wall Time=" column sus prints each step; one rank, so that is also the rate per core.
#
# Side by side with BCF's ICE on the same two decks (bench/ice_uintah_decks.cpp, in ice_bench):
#   ICE_BENCH=build/release/bin/ice_bench ROUNDS=3 scripts/peers/uintah.sh CHECKOUT
# runs ROUNDS alternated rounds (sus bw3d, ice_bench bw3d, sus exp2d, ice_bench exp2d; the load
# average printed with each), then the flow check: sus once more on each deck with a lineExtract
# of press_CC along the ice_bench profile line (and bw3d once with constant c_v, the deck without
# its airNasa model, the physics BCF's ideal gas has), and prints the peak pressure, its radius
# and the blast front of both codes at step STEPS (scripts/peers/uintah_compare.py). sus's rate
# per CPU-second: cells x (STEPS - SKIP) / (user + sys of a STEPS-step run - user + sys of a
# SKIP-step run), so that start-up and the first steps cancel.
set -euo pipefail
checkout=${1:?usage: uintah.sh CHECKOUT [WORKDIR] [STEPS]}
work=${2:-/tmp/peers/uintah-build}
steps=${3:-40}
skip=${SKIP:-5}
src=$checkout/src
[[ -x "$src/configure" && -f "$src/StandAlone/inputs/ICE/BwSmall.ups" ]] ||
  { echo "uintah.sh: $checkout is not a Uintah checkout (no src/configure)" >&2; exit 2; }
src=$(cd "$src" && pwd)

# Debian installs gfortran-12 without the plain 'gfortran' name; configure insists on a F77.
fc=$(command -v gfortran || command -v gfortran-12 || true)
[[ -n "$fc" ]] || { echo "uintah.sh: no Fortran compiler (apt-get install gfortran)" >&2; exit 2; }
export OMPI_FC=$fc

mkdir -p "$work"
sus=$work/StandAlone/sus
if [[ ! -x "$sus" ]]; then
  (cd "$work" && "$src/configure" --enable-optimize --enable-ice --enable-mpm --enable-64bit \
     --with-mpi=built-in CC=mpicc CXX=mpicxx F77="$fc" >configure.log 2>&1) ||
    { tail -20 "$work/configure.log" >&2; exit 1; }
  if grep -qiE "^checking for HYPRE.*\.\.\. yes" "$work/configure.log"; then
    echo "uintah.sh: configure found hypre; this comparison is meant without it" >&2; exit 1
  fi
  (cd "$work" && make -j2 sus >make.log 2>&1) || { tail -30 "$work/make.log" >&2; exit 1; }
fi

# Inputs: the shipped decks with output and checkpoints off and a fixed number of steps; for the
# side-by-side mode also SKIP-step copies (the CPU time of start-up) and *_profile copies.
runs=$work/runs
mkdir -p "$runs"
python3 - "$src/StandAlone/inputs/ICE" "$runs" "$steps" "$skip" <<'EOF'
import re, sys
inp, out, steps, skip = sys.argv[1:5]
def common(t, steps):
    t = re.sub(r"(<Time>)", r"\1\n       <max_Timesteps> %s </max_Timesteps>" % steps, t, count=1)
    t = re.sub(r"<outputInterval>[^<]*</outputInterval>", "<outputInterval>0</outputInterval>", t)
    t = re.sub(r"<checkpoint[^>]*/>", "", t)
    t = re.sub(r"<outputInitTimestep/>", "", t)
    return t
def line_extract(t, start, end, step):
    # press_CC along the cells of ice_bench's profile line (bench/ice_uintah_decks.cpp), every step
    # (the line ends on the x+ face: lineExtract's cell range excludes the end point's cell).
    block = (
        '<DataAnalysis><Module name="lineExtract"><material>0</material>'
        "<samplingFrequency> 1e10 </samplingFrequency><timeStart> 0 </timeStart>"
        '<timeStop> 100 </timeStop><Variables><analyze label="press_CC" matl="0"/></Variables>'
        '<lines><line name="profile"><startingPt> %s </startingPt><endingPt> %s </endingPt>'
        "<stepSize> %s </stepSize></line></lines></Module></DataAnalysis>" % (start, end, step))
    t = t.replace("</Uintah_specification>", block + "\n</Uintah_specification>")
    # lineExtract writes into the uda, which sus makes only when some output is on: one output
    # step far beyond the last step.
    return t.replace("<outputInterval>0</outputInterval>",
                     "<outputTimestepInterval>100000</outputTimestepInterval>")
def write(name, t, n=steps, post=lambda t: t):
    open(out + "/" + name + ".ups", "w").write(post(common(t, n)))
t = open(inp + "/BwSmall.ups").read()
write("bw3d", t)
write("bw3d_skip", t, skip)
bw = lambda t: line_extract(t, "[0.51,0.51,0.51]", "[1.0,0.51,0.51]", "0.02")
write("bw3d_profile", t, post=bw)
write("bw3d_cv_profile", t.replace('<SpecificHeatModel type="airNasa"/>', ""), post=bw)
t = open(inp + "/explosion.ups").read()
t = t.replace('<Grid doAMR="true">', "<Grid>")
t = re.sub(r"<AMR>.*?</AMR>", "", t, flags=re.S)
t = re.sub(r"<patches>[^<]*</patches>", "<patches> [4,4,1] </patches>", t)
t = re.sub(r"<resolution>[^<]*</resolution>", "<resolution> [256,256,1] </resolution>", t)
t = re.sub(r'<save label="(mag_grad_[A-Za-z_]+|refineFlag)"/>', "", t)
write("exp2d", t)
write("exp2d_skip", t, skip)
write("exp2d_profile", t, post=lambda t: line_extract(t, "[0.00390625,0.00390625,0]",
                                                    "[1.0,0.00390625,0]", "0.0078125"))
EOF

rate() {  # name cells
  local log=$runs/$1.log
  awk -v cells="$2" -v skip="$skip" '
    /^Timestep/ && match($0, /Wall Time= *[0-9.eE+-]+/) {
      w = substr($0, RSTART, RLENGTH); sub(/.*= */, "", w); n = $2 + 0; t[n] = w + 0; last = n }
    END { if (last <= skip || !(skip in t)) { print "  too few steps"; exit 1 }
          s = last - skip; dt = t[last] - t[skip];
          printf "  steps %d-%d: %.4f s per step, %.3f million cells/s (1 rank)\n",
                 skip, last, dt / s, cells * s / dt / 1e6 }' "$log"
}
sus_run() {  # name: runs runs/name.ups; user, sys and wall seconds in runs/name.cpu
  (cd "$runs" && /usr/bin/time -o "$1.cpu" -f "%U %S %e" \
     mpirun --allow-run-as-root -np 1 "$sus" "$1.ups" >"$1.log" 2>&1) ||
    { tail -20 "$runs/$1.log" >&2; exit 1; }
}
cpu_of() { awk '{ printf "%.3f", $1 + $2 }' "$runs/$1.cpu"; }
load() { cut -d' ' -f1-3 /proc/loadavg; }

if [[ -z "${ICE_BENCH:-}" ]]; then
  echo "sus: $sus; load average: $(load)"
  for case in "bw3d 125000" "exp2d 65536"; do
    set -- $case
    sus_run "$1"
    echo "$1 ($2 cells), $(awk '{ printf "%s s wall, %s s user, %s s sys", $3, $1, $2 }' "$runs/$1.cpu")"
    rate "$1" "$2"
  done
  echo "load average after: $(load)"
  exit 0
fi

# Alternated rounds with BCF's ICE on the same decks; one line per run:
#   round <r> <deck> <code> <cells/s, wall> <cells per CPU-s> <UTC> <load average>
[[ -x "$ICE_BENCH" ]] || { echo "uintah.sh: ICE_BENCH=$ICE_BENCH is not an executable" >&2; exit 2; }
[[ "$steps" == 40 && "$skip" == 5 ]] ||
  { echo "uintah.sh: ice_uintah_deck runs 40 steps and times the last 35: use STEPS=40, SKIP=5" >&2; exit 2; }
rounds=${ROUNDS:-3}
results=$work/compare.txt
: >"$results"
echo "sus: $sus; ours: $ICE_BENCH; $rounds rounds, $steps steps, rates over steps $((skip + 1))-$steps"
for ((r = 1; r <= rounds; ++r)); do
  for case in "bw3d 125000" "exp2d 65536"; do
    set -- $case
    l=$(load); when=$(date -u +%H:%M:%S)
    sus_run "$1_skip"; sus_run "$1"
    wall=$(rate "$1" "$2" | awk '{ print $(NF-4) * 1e6 }')
    cpu=$(awk -v c="$2" -v n=$((steps - skip)) -v a="$(cpu_of "$1")" -v b="$(cpu_of "$1_skip")" \
          'BEGIN { printf "%.0f", c * n / (a - b) }')
    echo "round $r $1 uintah $wall $cpu $when $l" | tee -a "$results"
    l=$(load); when=$(date -u +%H:%M:%S)
    "$ICE_BENCH" --benchmark_filter="^ice_uintah_deck/$1/" --benchmark_format=json \
      >"$runs/$1.bcf.json" 2>"$runs/$1.bcf.err" || { cat "$runs/$1.bcf.err" >&2; exit 1; }
    python3 - "$runs/$1.bcf.json" "$r" "$1" "$when" "$l" <<'EOF' | tee -a "$results"
import json, re, sys
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    code = "bcf_tc" + re.search(r"time_centred:(\d)", b["name"]).group(1)
    print("round", sys.argv[2], sys.argv[3], code, "%.0f" % b["cells_per_s"], "%.0f" % b["cells_per_cpu_s"],
          sys.argv[4], sys.argv[5])
EOF
  done
done
python3 "$(dirname "$0")/uintah_compare.py" rates "$results"

# The same flow: the profile along the line after the last step, both codes.
for name in bw3d_profile bw3d_cv_profile exp2d_profile; do
  rm -rf "$runs"/*.uda*
  sus_run "$name"
  line=$runs/$name.line
  mkdir -p "$line" && rm -f "$line"/* && cp "$(ls -d "$runs"/*.uda* | head -1)"/profile/L-0/* "$line/"
done
python3 "$(dirname "$0")/uintah_compare.py" flow "$runs" "$runs/bw3d.bcf.json" "$runs/exp2d.bcf.json"
