// OPM's own Eclipse parser (Debian's libopm-common-dev) against readers.grdecl:
// Opm::Parser reads the deck, Opm::EclipseGrid builds the grid from it (with
// the deck's ACTNUM: EclipseGrid(deck) alone leaves every cell active, the
// EclipseState's second pass is what applies it), on the original Reek and
// SPE9 files and on what writers.grdecl writes from our mesh of them.
//
// Same active cells: exactly. Same volumes: OPM computes the trilinear volume
// with Pointing's closed form, we with 2x2x2 Gauss points, both exact, so they
// differ only by rounding: positions of magnitude M carry eps*M each and a
// face of area ~L^2 sweeps that, hence |dV| <= 1e-12 V + 16 eps M L^2 (thin
// cells far from the UTM origin are the worst: 1e-9 relative there). For the
// file we wrote, the pillars pass through each pillar's extreme corners, so
// the other corners move by rounding as well: the same bound, 4 times wider.
#include "corner_point.hpp"
#include "grdecl_deck.hpp"
#include "grdecl_mesh.hpp"
#include "grdecl_writer.hpp"

#include "temp_dir_test.hpp"

#include <gtest/gtest.h>

#include <opm/input/eclipse/Deck/Deck.hpp>
#include <opm/input/eclipse/EclipseState/Grid/EclipseGrid.hpp>
#include <opm/input/eclipse/Parser/Parser.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace basinmesh::grdecl {
namespace {

namespace fs = std::filesystem;

struct OpmGrid {
  std::size_t nx = 0, ny = 0, nz = 0, active = 0;
  std::vector<int> actnum;
  std::vector<double> volume;
  std::size_t zcorn_fixed = 0;
};

OpmGrid opm_read(const fs::path& path) {
  const Opm::Parser parser;
  const auto deck = parser.parseFile(path.string());
  std::vector<int> actnum;
  if (deck.hasKeyword("ACTNUM")) actnum = deck["ACTNUM"].back().getIntData();
  Opm::EclipseGrid grid(deck, actnum.empty() ? nullptr : actnum.data());
  OpmGrid out;
  out.nx = grid.getNX(), out.ny = grid.getNY(), out.nz = grid.getNZ();
  out.active = grid.getNumActive();
  out.zcorn_fixed = grid.getZcornFixed();
  for (std::size_t g = 0; g < grid.getCartesianSize(); ++g) {
    out.actnum.push_back(grid.cellActive(g) ? 1 : 0);
    out.volume.push_back(grid.getCellVolume(g));
  }
  return out;
}

// The rounding bound of the header comment, per cell.
double rounding(const Corners& p, double volume, double widen) {
  double magnitude = 0, extent = 0;
  for (std::size_t a = 0; a < 3; ++a) {
    double lo = p[0][a], hi = p[0][a];
    for (const auto& q : p) lo = std::min(lo, q[a]), hi = std::max(hi, q[a]);
    extent = std::max(extent, hi - lo);
    magnitude = std::max({magnitude, std::abs(lo), std::abs(hi)});
  }
  return 1e-12 * std::abs(volume) + widen * 16 * std::numeric_limits<double>::epsilon() * magnitude * extent * extent;
}

// Our cells (the deck's ACTNUM, and the mesh's cells) and volumes against OPM's.
void compare(const Deck& ours, const VolumeMesh& mesh, const OpmGrid& opm, double widen, const std::string& what) {
  ASSERT_EQ(opm.nx, static_cast<std::size_t>(ours.dims[0])) << what;
  ASSERT_EQ(opm.ny, static_cast<std::size_t>(ours.dims[1])) << what;
  ASSERT_EQ(opm.nz, static_cast<std::size_t>(ours.dims[2])) << what;
  EXPECT_EQ(opm.active, static_cast<std::size_t>(ours.active_count())) << what;
  const auto& index = mesh.find_cell_data("actnum_index")->values;
  const auto& cell_volume = mesh.find_cell_data("cell_volume")->values;
  const std::set<double> written(index.begin(), index.end());
  const CornerPointGrid grid(ours);
  const auto volumes = cell_volumes(ours);
  double worst = 0, worst_relative = 0;
  std::size_t compared = 0;
  for (std::size_t g = 0; g < opm.actnum.size(); ++g) {
    ASSERT_EQ(opm.actnum[g] != 0, ours.active(static_cast<std::int64_t>(g))) << what << " cell " << g;
    EXPECT_EQ(written.count(static_cast<double>(g)) != 0, opm.actnum[g] != 0) << what << " cell " << g;
    if (!opm.actnum[g]) continue;
    const auto nx = ours.dims[0], ny = ours.dims[1];
    const auto c = static_cast<std::int64_t>(g);
    const auto corners = grid.corners(c % nx, c / nx % ny, c / (nx * ny));
    const double bound = rounding(corners, opm.volume[g], widen);
    const double d = std::abs(std::abs(volumes[g]) - opm.volume[g]);
    worst = std::max(worst, d / bound);
    worst_relative = std::max(worst_relative, d / opm.volume[g]);
    ++compared;
  }
  // The mesh's cell_volume: the same numbers, oriented positive.
  for (std::size_t e = 0; e < index.size(); ++e) {
    const auto g = static_cast<std::size_t>(index[e]);
    EXPECT_EQ(cell_volume[e], std::abs(volumes[g])) << what;
    EXPECT_GT(cell_volume[e], 0) << what;
  }
  EXPECT_LE(worst, 1.0) << what;
  std::cout << what << ": " << opm.active << " active cells in OPM and here; " << compared << " volumes agree to "
            << worst << " x the rounding bound (max relative " << worst_relative << "); OPM fixed " << opm.zcorn_fixed
            << " ZCORN values\n";
}

fs::path shared(const std::string& file) { return fs::path(BASINMESH_SHARED_DIR) / "data" / file; }

class GrdeclOpm : public test::TempDirTest {};

TEST_F(GrdeclOpm, SameCellsAndVolumesOnTheOriginalsAndOnWhatWeWrite) {
  for (const char* file : {"xtgeo/reek_sim.grdecl", "opm/SPE9.GRDECL"}) {
    if (!fs::exists(shared(file))) GTEST_SKIP() << "needs ../shared/data: absent";
    const auto deck = read_grdecl(shared(file));
    const auto mesh = build_volume_mesh(deck);
    compare(deck, mesh, opm_read(shared(file)), 1, std::string(file) + " (original)");

    const auto written = dir_ / "written.grdecl";
    (void)write_grdecl(mesh, written);
    const auto back = read_grdecl(written);
    const auto back_mesh = build_volume_mesh(back);
    const auto opm = opm_read(written);
    compare(back, back_mesh, opm, 4, std::string(file) + " (written by writers.grdecl)");
    // And OPM's volumes of our file against ours of the original: the same to the wider bound.
    const auto volumes = cell_volumes(deck);
    const CornerPointGrid grid(deck);
    for (std::size_t g = 0; g < opm.volume.size(); ++g) {
      if (!opm.actnum[g]) continue;
      const auto nx = deck.dims[0], ny = deck.dims[1];
      const auto c = static_cast<std::int64_t>(g);
      const auto corners = grid.corners(c % nx, c / nx % ny, c / (nx * ny));
      ASSERT_LE(std::abs(opm.volume[g] - std::abs(volumes[g])), rounding(corners, volumes[g], 4)) << file << " " << g;
    }
  }
}

}  // namespace
}  // namespace basinmesh::grdecl
