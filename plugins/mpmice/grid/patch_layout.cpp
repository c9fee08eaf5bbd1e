#include "grid/patch_layout.hpp"

#include <bcf/sdk/error.hpp>

#include <algorithm>
#include <string>

namespace bcf::mpmice {

namespace {

// Start of each patch along one axis.
std::vector<int> patch_starts(int cells, int patch, int ghost_layers) {
  std::vector<int> starts;
  for (int s = 0; s < cells; s += patch) starts.push_back(s);
  // A last patch thinner than the ghost layers would need ghosts from two patches away.
  if (starts.size() > 1 && cells - starts.back() < std::max(ghost_layers, 1)) starts.pop_back();
  return starts;
}

// Map a global cell index along one axis (possibly outside [0, n)) to an interior one; sets
// `flipped` when the map reflects.
int map_into_domain(int g, int n, GhostRule low, GhostRule high, bool& flipped) {
  for (int guard = 0; guard < 64 && (g < 0 || g >= n); ++guard) {
    const GhostRule rule = g < 0 ? low : high;
    switch (rule) {
      case GhostRule::periodic: g = ((g % n) + n) % n; break;
      case GhostRule::zero_gradient: g = g < 0 ? 0 : n - 1; break;
      case GhostRule::reflect:
        g = g < 0 ? -1 - g : 2 * n - 1 - g;
        flipped = !flipped;
        break;
    }
  }
  return g;
}

}  // namespace

int PatchDecomposition::owner(const std::array<int, 3>& g) const {
  int p[3];
  for (int a = 0; a < 3; ++a) p[a] = std::min(g[a] / patch_cells[a], patches_per_axis[a] - 1);
  return p[0] + patches_per_axis[0] * (p[1] + patches_per_axis[1] * p[2]);
}

PatchDecomposition decompose(const GridGeometry& grid, const std::array<int, 3>& patch_cells, int ghost_layers,
                             const std::array<std::array<GhostRule, 2>, 3>& rules) {
  PatchDecomposition d;
  std::array<std::vector<int>, 3> starts;
  for (int a = 0; a < 3; ++a) {
    const bool active = a < grid.dimension;
    if (grid.cells[a] < 1) throw ParameterError("cells", "axis " + std::to_string(a) + " needs at least one cell");
    if (active && patch_cells[a] < 1)
      throw ParameterError("patch_cells", "axis " + std::to_string(a) + " needs a positive patch size");
    d.patch_cells[a] = active ? patch_cells[a] : grid.cells[a];
    starts[a] = patch_starts(grid.cells[a], d.patch_cells[a], active ? ghost_layers : 0);
    d.patches_per_axis[a] = int(starts[a].size());
  }
  for (int pk = 0; pk < d.patches_per_axis[2]; ++pk)
    for (int pj = 0; pj < d.patches_per_axis[1]; ++pj)
      for (int pi = 0; pi < d.patches_per_axis[0]; ++pi) {
        PatchLayout p;
        const int pidx[3] = {pi, pj, pk};
        for (int a = 0; a < 3; ++a) {
          const auto& s = starts[a];
          const int idx = pidx[a];
          p.first[a] = s[std::size_t(idx)];
          const int end = idx + 1 < int(s.size()) ? s[std::size_t(idx) + 1] : grid.cells[a];
          p.cells[a] = end - p.first[a];
          p.ghosts[a] = a < grid.dimension ? ghost_layers : 0;
          p.extent[a] = p.cells[a] + 2 * p.ghosts[a];
        }
        p.stride = {1, p.extent[0], std::int64_t(p.extent[0]) * p.extent[1]};
        p.origin = p.ghosts[0] + p.ghosts[1] * p.stride[1] + p.ghosts[2] * p.stride[2];
        p.size = p.stride[2] * p.extent[2];
        d.patches.push_back(std::move(p));
      }
  // Ghost recipes, after every patch exists (the source index needs the owner's layout).
  for (auto& p : d.patches) {
    for (int k = -p.ghosts[2]; k < p.cells[2] + p.ghosts[2]; ++k)
      for (int j = -p.ghosts[1]; j < p.cells[1] + p.ghosts[1]; ++j)
        for (int i = -p.ghosts[0]; i < p.cells[0] + p.ghosts[0]; ++i) {
          const int l[3] = {i, j, k};
          bool ghost = false;
          for (int a = 0; a < 3; ++a) ghost = ghost || l[a] < 0 || l[a] >= p.cells[a];
          if (!ghost) continue;
          std::array<int, 3> g{};
          std::uint8_t flip = 0;
          for (int a = 0; a < 3; ++a) {
            bool flipped = false;
            g[a] = map_into_domain(p.first[a] + l[a], grid.cells[a], rules[a][0], rules[a][1], flipped);
            if (flipped) flip = std::uint8_t(flip | (1u << a));
          }
          const int owner = d.owner(g);
          const PatchLayout& o = d.patches[std::size_t(owner)];
          GhostCopy c;
          c.destination = p.local(i, j, k);
          c.source_patch = owner;
          c.source = o.local(g[0] - o.first[0], g[1] - o.first[1], g[2] - o.first[2]);
          c.flip = flip;
          p.ghost_copies.push_back(c);
        }
    for (const GhostCopy& c : p.ghost_copies) {
      if (!p.ghost_runs.empty()) {
        GhostRun& r = p.ghost_runs.back();
        if (r.source_patch == c.source_patch && r.flip == c.flip && r.destination + r.length == c.destination &&
            r.source + r.length == c.source) {
          ++r.length;
          continue;
        }
      }
      p.ghost_runs.push_back(GhostRun{c.destination, c.source, c.source_patch, 1, c.flip});
    }
  }
  return d;
}

}  // namespace bcf::mpmice
