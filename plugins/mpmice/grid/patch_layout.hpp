#pragma once
// The grid cut into patches (boxes of cells), each with its own arrays and `ghost_layers` layers of
// ghost cells on the active axes, and the recipe that fills every ghost cell: copy from the patch
// that owns the cell, or apply the physical boundary condition (reflect, zero gradient, periodic
// wrap). A patch only reads its neighbours' interior cells, so a later MPI version sends these same
// copies as messages.
#include "grid/grid_geometry.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace bcf::mpmice {

// How a domain face fills its ghosts: reflect (mirror, normal velocity negated: wall, symmetry,
// axis), zero gradient (copy the boundary cell: outflow, whose ghosts the ICE step then advances as
// outgoing waves) or periodic (wrap).
enum class GhostRule : std::uint8_t { reflect, zero_gradient, periodic };

struct GhostCopy {
  std::int64_t destination = 0;   // local index in this patch (a ghost cell)
  std::int32_t source_patch = 0;  // patch that owns the source cell
  std::int64_t source = 0;        // local index in the source patch (an interior cell)
  std::uint8_t flip = 0;          // bit a set: velocity component a changes sign (reflection across axis a)
};

// The same copies merged into runs along x: `length` consecutive ghost cells from as many
// consecutive source cells of one patch with one flip (a row of ghosts between patches is one run;
// a reflection across x, whose source runs backwards, gives runs of one). The ghost fills copy
// runs, with no per-cell lookup.
struct GhostRun {
  std::int64_t destination = 0;
  std::int64_t source = 0;
  std::int32_t source_patch = 0;
  std::int32_t length = 0;
  std::uint8_t flip = 0;
};

struct PatchLayout {
  std::array<int, 3> first{0, 0, 0};   // global index of the first interior cell per axis
  std::array<int, 3> cells{1, 1, 1};   // interior cells per axis
  std::array<int, 3> ghosts{0, 0, 0};  // ghost layers per axis (0 on unused axes)
  std::array<int, 3> extent{1, 1, 1};  // cells + 2 ghosts
  std::array<std::int64_t, 3> stride{1, 1, 1};
  std::int64_t origin = 0;             // local index of interior cell (0, 0, 0)
  std::int64_t size = 1;               // cells including ghosts
  std::vector<GhostCopy> ghost_copies;
  std::vector<GhostRun> ghost_runs;    // ghost_copies merged into runs (same cells, same order)

  std::int64_t local(int i, int j, int k) const { return origin + i * stride[0] + j * stride[1] + k * stride[2]; }
  std::int64_t interior_count() const { return std::int64_t(cells[0]) * cells[1] * cells[2]; }
};

struct PatchDecomposition {
  std::array<int, 3> patches_per_axis{1, 1, 1};
  std::array<int, 3> patch_cells{1, 1, 1};
  std::vector<PatchLayout> patches;  // x fastest
  // The patch that owns global cell index g along each axis.
  int owner(const std::array<int, 3>& g) const;
};

// Cut `grid` into patches of at most patch_cells (the last patch on an axis takes the rest; a
// remainder smaller than `ghost_layers` cells is merged into the previous patch so that ghost
// copies always come from interior cells). rules[axis][side] for the domain faces.
PatchDecomposition decompose(const GridGeometry& grid, const std::array<int, 3>& patch_cells, int ghost_layers,
                             const std::array<std::array<GhostRule, 2>, 3>& rules);

}  // namespace bcf::mpmice
