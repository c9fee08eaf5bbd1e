#!/usr/bin/env python3
"""Summaries for scripts/peers/uintah.sh's side-by-side mode (Uintah's sus beside BCF's ICE).

  uintah_compare.py rates COMPARE_TXT
      medians and ranges of the alternated rounds, per deck and code, and ours / Uintah's
  uintah_compare.py flow RUNS BW3D_JSON EXP2D_JSON
      the blast along the profile line after the last step: sus's lineExtract files
      (RUNS/<deck>_profile.line/i*_j*_k*) beside ice_bench's counters (its JSON output)

The flow figures are those bench/ice_uintah_decks.cpp computes for ours: the peak pressure on the
line outside the charge's initial extent, its distance from the charge's centre, and the front,
the outermost cell there whose pressure is at least halfway from the ambient pressure to that
peak.
"""
import glob
import json
import re
import statistics
import sys

# Per deck: the charge's centre on x, its extent along the line, and the ambient pressure
# (gamma - 1) rho c_v T of the deck (BwSmall.ups: hot spot [0.4, 0.6]^3, 0.3992215 x 0.1171984 x
# 721.8713 x 300 = 10132.5 Pa; explosion.ups: sphere of radius 0.4, 0.4 x 0.125 x 1.0 x 2.0 = 0.1).
DECKS = {"bw3d": (0.5, 0.1, 0.3992215173352451 * 0.11719839492715756 * 721.8712622036791 * 300.0),
         "exp2d": (0.0, 0.4, 0.4 * 0.125 * 1.0 * 2.0)}


def rates(path):
    rows = {}
    for line in open(path):
        f = line.split()
        rows.setdefault((f[2], f[3]), []).append((float(f[4]), float(f[5])))
    print("deck   code       runs  Mcells/s wall: median [range]   per CPU-s: median [range]   ours/Uintah (wall, CPU)")
    for (deck, code), v in sorted(rows.items()):
        wall = [a for a, _ in v]
        cpu = [b for _, b in v]
        ratio = ""
        ref = rows.get((deck, "uintah"))
        if code != "uintah" and ref:
            ratio = "%.2f, %.2f" % (statistics.median(wall) / statistics.median([a for a, _ in ref]),
                                    statistics.median(cpu) / statistics.median([b for _, b in ref]))
        print("%-6s %-10s %4d  %7.3f [%.3f-%.3f]            %7.3f [%.3f-%.3f]           %s" % (
            deck, code, len(v), statistics.median(wall) / 1e6, min(wall) / 1e6, max(wall) / 1e6,
            statistics.median(cpu) / 1e6, min(cpu) / 1e6, max(cpu) / 1e6, ratio))


def profile(x, p, centre, extent, ambient):
    outside = [i for i in range(len(p)) if x[i] - centre > extent]
    peak = max(outside, key=lambda i: p[i])
    front = max(i for i in outside if p[i] >= 0.5 * (ambient + p[peak]))
    return p[peak], x[peak] - centre, x[front] - centre


def uintah_line(directory):
    """The last row of each cell's file: (x, timestep, time, press_CC)."""
    cells = []
    for name in glob.glob(directory + "/i*_j*_k*"):
        last = [l for l in open(name) if l.strip() and not l.startswith("#")][-1].split()
        cells.append((float(last[0]), int(last[3]), float(last[4]), float(last[5])))
    if not cells:
        sys.exit("uintah_compare.py: no lineExtract files in " + directory)
    return sorted(cells)


def flow(runs, bw3d_json, exp2d_json):
    ours = {}
    for deck, path in (("bw3d", bw3d_json), ("exp2d", exp2d_json)):
        for b in json.load(open(path))["benchmarks"]:
            ours[(deck, re.search(r"time_centred:(\d)", b["name"]).group(1))] = b
    print("deck   code                    step  time [s]     peak p [Pa]   r_peak [m]  r_front [m]")
    for deck, run, label in (("bw3d", "bw3d_profile", "uintah (airNasa c_v)"),
                             ("bw3d", "bw3d_cv_profile", "uintah (constant c_v)"),
                             ("exp2d", "exp2d_profile", "uintah")):
        centre, extent, ambient = DECKS[deck]
        cells = uintah_line(runs + "/" + run + ".line")
        x = [c[0] for c in cells]
        p = [c[3] for c in cells]
        peak, r_peak, r_front = profile(x, p, centre, extent, ambient)
        print("%-6s %-22s %5d  %.6e  %.6e  %.4f      %.4f" % (deck, label, cells[0][1], cells[0][2], peak, r_peak, r_front))
        if run == "bw3d_profile":
            continue
        for tc in ("0", "1"):
            b = ours[(deck, tc)]
            print("%-6s %-22s %5d  %.6e  %.6e  %.4f      %.4f" % (
                deck, "bcf time_centred:" + tc, 40, b["sim_time_s"], b["peak_p_Pa"], b["r_peak_m"], b["r_front_m"]))


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "rates":
        rates(sys.argv[2])
    elif len(sys.argv) == 5 and sys.argv[1] == "flow":
        flow(*sys.argv[2:])
    else:
        sys.exit(__doc__)
