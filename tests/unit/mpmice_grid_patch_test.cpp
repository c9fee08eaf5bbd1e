// The grid geometry (cell volumes and face areas, cartesian and axisymmetric) and the patch
// decomposition with its ghost recipes (copies between patches, reflection, zero gradient,
// periodic wrap).
#include "grid/grid_geometry.hpp"
#include "grid/patch_layout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <utility>

namespace {

using namespace bcf::mpmice;

GridGeometry grid_2d(int nx, int ny, Coordinates c = Coordinates::cartesian) {
  GridGeometry g;
  g.dimension = 2;
  g.coordinates = c;
  g.cells = {nx, ny, 1};
  g.spacing = {0.1, 0.2, 1.0};
  return g;
}

TEST(MpmiceGridGeometry, AxisymmetricVolumesSumToTheCylinder) {
  // Per radian, a cylinder of radius R and height H has volume R² H / 2: the cells r dr dz sum
  // to it exactly in exact arithmetic (Σ r_c dr = R²/2 for a midpoint sum of a linear integrand),
  // so to round-off here (1e-14 relative).
  const GridGeometry g = grid_2d(40, 10, Coordinates::axisymmetric);
  double volume = 0.0;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 40; ++i) volume += g.cell_volume(i);
  const double radius = 4.0, height = 2.0;
  EXPECT_NEAR(volume, 0.5 * radius * radius * height, 1e-14 * volume);
}

TEST(MpmiceGridGeometry, AxisymmetricFaceAreasGiveTheHoopIdentity) {
  // A_r(i+1) − A_r(i) = Δr Δz per radian: the projected area of the two side faces on which the
  // hoop pressure acts, so a uniform pressure has zero net radial force (brief: ∫ p dA).
  const GridGeometry g = grid_2d(8, 4, Coordinates::axisymmetric);
  EXPECT_DOUBLE_EQ(g.face_area(0, 0), 0.0);  // the axis has no area
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(g.face_area(0, i + 1) - g.face_area(0, i), g.spacing[0] * g.spacing[1], 1e-15);
    EXPECT_DOUBLE_EQ(g.face_area(1, i), g.centre(0, i) * g.spacing[0]);  // axial face r_c Δr
    EXPECT_DOUBLE_EQ(g.cell_volume(i), g.centre(0, i) * g.spacing[0] * g.spacing[1]);
  }
  const GridGeometry c = grid_2d(8, 4);
  EXPECT_DOUBLE_EQ(c.face_area(0, 3), 0.2);
  EXPECT_DOUBLE_EQ(c.face_area(1, 3), 0.1);
  EXPECT_DOUBLE_EQ(c.cell_volume(5), 0.02);
}

std::array<std::array<GhostRule, 2>, 3> rules(GhostRule x0, GhostRule x1, GhostRule y0, GhostRule y1) {
  return {{{x0, x1}, {y0, y1}, {GhostRule::reflect, GhostRule::reflect}}};
}

TEST(MpmicePatchLayout, PatchesCoverEveryCellOnceAndMergeThinRemainders) {
  // 21 cells in patches of 10: 10 + 11 (a remainder of 1 < 2 ghost layers is merged).
  const GridGeometry g = grid_2d(21, 7);
  const auto d = decompose(g, {10, 4, 1}, 2, rules(GhostRule::reflect, GhostRule::reflect, GhostRule::reflect, GhostRule::reflect));
  EXPECT_EQ(d.patches_per_axis[0], 2);
  EXPECT_EQ(d.patches_per_axis[1], 2);
  std::set<std::int64_t> seen;
  for (const auto& p : d.patches) {
    EXPECT_GE(p.cells[0], 2);
    EXPECT_GE(p.cells[1], 2);
    for (int j = 0; j < p.cells[1]; ++j)
      for (int i = 0; i < p.cells[0]; ++i) EXPECT_TRUE(seen.insert(g.index(p.first[0] + i, p.first[1] + j, 0)).second);
  }
  EXPECT_EQ(std::int64_t(seen.size()), g.cell_count());
}

// Global (i, j) of the interior cell a ghost copies, and its flip bits.
struct Source {
  int i, j;
  std::uint8_t flip;
};
Source source_of(const PatchDecomposition& d, const PatchLayout& p, int i, int j) {
  const std::int64_t local = p.local(i, j, 0);
  for (const GhostCopy& c : p.ghost_copies)
    if (c.destination == local) {
      const PatchLayout& o = d.patches[std::size_t(c.source_patch)];
      const std::int64_t rel = c.source - o.origin;
      const int si = int(rel % o.stride[1]), sj = int(rel / o.stride[1]);
      return {o.first[0] + si, o.first[1] + sj, c.flip};
    }
  ADD_FAILURE() << "no ghost copy for (" << i << ", " << j << ")";
  return {-99, -99, 0};
}

TEST(MpmicePatchLayout, GhostsCopyNeighboursReflectWrapOrExtend) {
  const GridGeometry g = grid_2d(8, 6);
  // x periodic, y: reflect at the bottom (wall/symmetry/axis), zero gradient at the top (outflow).
  const auto d = decompose(g, {4, 3, 1}, 2, rules(GhostRule::periodic, GhostRule::periodic, GhostRule::reflect, GhostRule::zero_gradient));
  ASSERT_EQ(d.patches.size(), 4u);
  const PatchLayout& p = d.patches[0];  // cells x 0..3, y 0..2
  // Between patches: x = 4, 5 come from the patch to the right, unflipped.
  Source s = source_of(d, p, 4, 1);
  EXPECT_EQ(s.i, 4);
  EXPECT_EQ(s.j, 1);
  EXPECT_EQ(s.flip, 0);
  s = source_of(d, p, 5, 2);
  EXPECT_EQ(s.i, 5);
  // Periodic in x: x = -1, -2 wrap to 7, 6.
  s = source_of(d, p, -1, 0);
  EXPECT_EQ(s.i, 7);
  EXPECT_EQ(s.flip, 0);
  s = source_of(d, p, -2, 0);
  EXPECT_EQ(s.i, 6);
  // Reflect at y = 0: y = -1 -> 0, y = -2 -> 1, y velocity flipped (bit 1).
  s = source_of(d, p, 2, -1);
  EXPECT_EQ(s.j, 0);
  EXPECT_EQ(s.flip, 2);
  s = source_of(d, p, 2, -2);
  EXPECT_EQ(s.j, 1);
  EXPECT_EQ(s.flip, 2);
  // Zero gradient at the top (patch 2 holds y 3..5): y = 6, 7 copy y = 5.
  const PatchLayout& top = d.patches[2];
  s = source_of(d, top, 1, 3);
  EXPECT_EQ(s.j, 5);
  EXPECT_EQ(s.flip, 0);
  s = source_of(d, top, 1, 4);
  EXPECT_EQ(s.j, 5);
  // A corner ghost combines both rules: x = -1 (wrap to 7), y = -1 (reflect to 0).
  s = source_of(d, p, -1, -1);
  EXPECT_EQ(s.i, 7);
  EXPECT_EQ(s.j, 0);
  EXPECT_EQ(s.flip, 2);
}

TEST(MpmicePatchLayout, OneCellAxisReflectsTwiceIntoItself) {
  // An axis with one cell and two ghost layers: both ghosts are the one cell (−2 reflects to 1,
  // which reflects back to 0 with the flip cancelled).
  GridGeometry g;
  g.dimension = 2;
  g.cells = {4, 1, 1};
  const auto d = decompose(g, {4, 4, 1}, 2, rules(GhostRule::reflect, GhostRule::reflect, GhostRule::reflect, GhostRule::reflect));
  const PatchLayout& p = d.patches[0];
  Source s = source_of(d, p, 0, -1);
  EXPECT_EQ(s.j, 0);
  EXPECT_EQ(s.flip, 2);
  s = source_of(d, p, 0, -2);
  EXPECT_EQ(s.j, 0);
  EXPECT_EQ(s.flip, 0);
}

TEST(MpmicePatchLayout, GhostRunsAreTheGhostCopiesMerged) {
  // The ghost fills copy runs (patch_layout.hpp): each patch's runs must name exactly its ghost
  // copies, cell by cell (destination -> source patch, source cell, flip), each once, and merge
  // the contiguous ones (a 3D grid with every rule, uneven patches and a thin merged remainder).
  GridGeometry g;
  g.dimension = 3;
  g.cells = {13, 9, 7};
  const std::array<std::array<GhostRule, 2>, 3> r{{{GhostRule::periodic, GhostRule::periodic},
                                                   {GhostRule::reflect, GhostRule::zero_gradient},
                                                   {GhostRule::zero_gradient, GhostRule::reflect}}};
  const auto d = decompose(g, {5, 4, 3}, 2, r);
  ASSERT_GT(d.patches.size(), 8u);
  for (const PatchLayout& p : d.patches) {
    std::map<std::int64_t, std::pair<std::int64_t, int>> copies;  // destination -> (source, patch * 8 + flip)
    for (const GhostCopy& c : p.ghost_copies) copies[c.destination] = {c.source, c.source_patch * 8 + c.flip};
    std::size_t cells = 0;
    for (const GhostRun& run : p.ghost_runs) {
      ASSERT_GE(run.length, 1);
      for (std::int32_t i = 0; i < run.length; ++i) {
        const auto it = copies.find(run.destination + i);
        ASSERT_NE(it, copies.end()) << "run cell " << run.destination + i << " is no ghost";
        EXPECT_EQ(it->second.first, run.source + i);
        EXPECT_EQ(it->second.second, run.source_patch * 8 + run.flip);
        copies.erase(it);  // each ghost once
        ++cells;
      }
    }
    EXPECT_TRUE(copies.empty());
    EXPECT_EQ(cells, p.ghost_copies.size());
    // A row of ghosts between patches (no x reflection here) is one run, so the runs are far
    // fewer than the copies: at most one per ghost row segment and source patch.
    EXPECT_LT(p.ghost_runs.size() * 2, p.ghost_copies.size());
  }
}

}  // namespace
