// ice_bench's explosion (its main renamed away) advanced a given number of steps on one thread:
// the program that bench/ice_traffic.sh and bench/ice_instructions.sh run under valgrind, so that
// the counted step is ice_bench's. Not part of the build (the scripts compile it).
#define main ice_bench_main
#include "ice_bench.cpp"
#undef main
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: driver dim n materials steps corners\n");
    return 2;
  }
  const int dimension = std::atoi(argv[1]), n = std::atoi(argv[2]), materials = std::atoi(argv[3]);
  const int steps = std::atoi(argv[4]);
  const auto grid = box(dimension, n);
  std::vector<bcf::mpmice::MaterialSpec> specs;
  for (int m = 0; m < materials; ++m) {
    const Gas& gas = kGases[static_cast<std::size_t>(m)];
    specs.push_back({gas.name, ideal_gas(gas, kAmbientDensity), gas.cv});
  }
  bcf::mpmice::IceOptions options;  // as ice_bench's, on one thread
  options.threads = 1;
  options.corner_transport = std::atoi(argv[5]) != 0;
  options.patch_cells = dimension == 2 ? std::array<int, 3>{64, 64, 1} : std::array<int, 3>{32, 32, 32};
  IceSolver solver(grid, std::move(specs), options);
  solver.initialize(explosion(grid, materials));
  for (int s = 0; s < steps; ++s) solver.advance(solver.stable_time_step());
  std::printf("cells %lld steps %d time %.9e\n", static_cast<long long>(grid.cell_count()), steps, solver.time());
}
