# Sourced by bench/ice_instructions.sh and bench/ice_traffic.sh, the two scripts that run ICE's
# step and CloverLeaf under valgrind.

# The work folder ($KEEP, kept, or a temporary one removed at exit; name: the script's) in $work,
# and the driver (bench/ice_step_driver.cpp) compiled there against $build's static libraries.
prepare_ice_driver() {  # script-name
  if [ -n "${KEEP:-}" ]; then
    work=$KEEP && mkdir -p "$work"
  else
    work=$(mktemp -d "/tmp/$1.XXXXXX") && trap 'rm -rf "$work"' EXIT
  fi
  g++ -std=c++20 -O3 -DNDEBUG -fopenmp -I"$root/bench" -I"$root/plugins/mpmice" -I"$root/framework/include" \
    -I"$build/framework/include" -isystem "$build/idl/generated" "$root/bench/ice_step_driver.cpp" -o "$work/driver" \
    -Wl,-rpath,"$build/lib" "$build/plugins/mpmice/libbcf_mpmice_ice.a" "$build/plugins/mpmice/libbcf_mpmice_eos.a" \
    "$build/lib/libbcf-sdk.so" -lbenchmark -lyaml-cpp
}

# Writes a CloverLeaf input deck
# (UK-MAC/CloverLeaf_ref's clover.in format) with the two states of its benchmark deck
# (clover_bm.in: a dense, energetic block in the corner of a 10 x 10 box) on an n x n grid, run
# for a given number of steps, so that CloverLeaf's per-step counts can be set beside ICE's on
# the same number of cells.
write_cloverleaf_deck() {  # directory cells_per_axis steps
  mkdir -p "$1"
  cat > "$1/clover.in" <<DECK
*clover
 state 1 density=0.2 energy=1.0
 state 2 density=1.0 energy=2.5 geometry=rectangle xmin=0.0 xmax=5.0 ymin=0.0 ymax=2.0
 x_cells=$2
 y_cells=$2
 xmin=0.0
 ymin=0.0
 xmax=10.0
 ymax=10.0
 initial_timestep=0.04
 timestep_rise=1.5
 max_timestep=0.04
 end_step=$3
*endclover
DECK
}
