// The real Reek files (../shared/data/xtgeo): counts against independent scans
// written here, the ASCII twin against the binary grid, the rotation against
// the non-rotated ZMAP+ twin, and the three fault-polygon files against each other.
#include "grid_test_support.hpp"

#include <OpenMesh/Tools/Utils/MeshCheckerT.hh>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace basinmesh {
namespace {

namespace fs = std::filesystem;

const char* const kGri[] = {"01_topreek_rota.gri", "02_midreek_rota.gri", "03_lowreek_rota.gri",
                            "04_basereek_rota.gri"};

// ------------------------------------------------------------------------------------------- independent scans

// An IRAP binary file walked here with memcpy and byte swaps: NX, NY and the node mask.
struct GriScan {
  std::int32_t nx = 0, ny = 0;
  std::vector<float> values;  // as stored
};

std::uint32_t swap32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return __builtin_bswap32(v);
}

GriScan scan_gri(const std::string& bytes) {
  GriScan scan;
  std::size_t at = 0;
  int record = 0;
  while (at + 4 <= bytes.size()) {
    const std::uint32_t length = swap32(&bytes[at]);
    const char* data = &bytes[at + 4];
    if (record == 0) {
      std::int32_t ny;
      std::memcpy(&ny, data + 4, 4);  // after -996
      scan.ny = static_cast<std::int32_t>(__builtin_bswap32(static_cast<std::uint32_t>(ny)));
    } else if (record == 1) {
      scan.nx = static_cast<std::int32_t>(swap32(data));
    } else if (record > 2) {
      for (std::uint32_t k = 0; k < length; k += 4) {
        const std::uint32_t w = swap32(data + k);
        float f;
        std::memcpy(&f, &w, 4);
        scan.values.push_back(f);
      }
    }
    at += 4 + length + 4;
    ++record;
  }
  return scan;
}

bool undefined(double v) { return v >= 0.99e30 || v == 9999900.0; }

// Triangles a node mask gives: 2 per cell with four defined corners, 1 per cell with three.
std::size_t triangles_of(const std::vector<bool>& mask, std::int64_t nx, std::int64_t ny) {
  std::size_t count = 0;
  for (std::int64_t j = 0; j + 1 < ny; ++j)
    for (std::int64_t i = 0; i + 1 < nx; ++i) {
      const auto at = [&](std::int64_t a, std::int64_t b) { return mask[static_cast<std::size_t>(b * nx + a)]; };
      const int n = at(i, j) + at(i + 1, j) + at(i, j + 1) + at(i + 1, j + 1);
      count += n == 4 ? 2 : n == 3 ? 1 : 0;
    }
  return count;
}

// A ZMAP+ grid read here with streams: header fields by position, values in file order.
struct ZmapScan {
  int nrow = 0, ncol = 0;
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0, null_value = 0;
  std::vector<double> values;  // file order: column by column, each from ymax down
};

ZmapScan scan_zmap(const std::string& text) {
  ZmapScan z;
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '!') continue;
    if (line.find_first_not_of(" \t\r") != std::string::npos && line.substr(line.find_first_not_of(" ")) == "@") break;
    header.push_back(line);
  }
  auto field = [](const std::string& l, int k) {
    std::string item;
    std::istringstream s(l);
    for (int n = 0; n <= k; ++n) std::getline(s, item, ',');
    return item;
  };
  z.null_value = std::stod(field(header[1], 1));
  z.nrow = std::stoi(field(header[2], 0));
  z.ncol = std::stoi(field(header[2], 1));
  z.xmin = std::stod(field(header[2], 2));
  z.xmax = std::stod(field(header[2], 3));
  z.ymin = std::stod(field(header[2], 4));
  z.ymax = std::stod(field(header[2], 5));
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '!' || line[0] == '+') continue;
    std::istringstream s(line);
    double v;
    while (s >> v) z.values.push_back(v);
  }
  return z;
}

std::map<std::pair<long long, long long>, double> vertices_by_position(const TriMesh& mesh) {
  std::map<std::pair<long long, long long>, double> by_xy;
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    by_xy[{std::llround(p[0] * 1000), std::llround(p[1] * 1000)}] = p[2];
  }
  return by_xy;
}

// ------------------------------------------------------------------------------------------- IRAP binary

TEST(ReekGrids, FourBinaryGridsMatchAnIndependentScan) {
  SKIP_WITHOUT_SHARED_DATA();
  for (const char* file : kGri) {
    SCOPED_TRACE(file);
    const auto bytes = test::contents(test::kXtgeoDir / file);
    const auto scan = scan_gri(bytes);
    ASSERT_EQ(scan.nx, 554);
    ASSERT_EQ(scan.ny, 451);
    ASSERT_EQ(scan.values.size(), 554U * 451U);
    std::vector<bool> mask;
    std::size_t defined = 0;
    for (float v : scan.values) {
      mask.push_back(!undefined(v));
      defined += mask.back() ? 1 : 0;
    }

    const auto grid = parse_irap_binary(bytes, file);
    EXPECT_EQ(grid.nx, scan.nx);
    EXPECT_EQ(grid.ny, scan.ny);
    EXPECT_EQ(grid.defined_count(), defined);
    EXPECT_FLOAT_EQ(static_cast<float>(grid.rotation), 140.000015F);
    const auto model = triangulate_grid(grid);
    ASSERT_EQ(model.horizons.size(), 1U);
    const auto& mesh = model.horizons[0].mesh;
    EXPECT_EQ(model.horizons[0].name, fs::path(file).stem().string());
    EXPECT_EQ(mesh.n_vertices(), defined);
    EXPECT_EQ(mesh.n_faces(), triangles_of(mask, scan.nx, scan.ny));
    // z up: the stored values are depths (1547-1976 m below sea level, like Z_TVDSS of the polygons).
    double zmax = -std::numeric_limits<double>::infinity();
    for (auto v : mesh.vertices()) zmax = std::max(zmax, mesh.point(v)[2]);
    EXPECT_LT(zmax, -1500.0);
    EXPECT_TRUE(model.crs.z_was_depth);
  }
}

TEST(ReekGrids, TrianglesOfTheRotatedGridFaceUp) {
  SKIP_WITHOUT_SHARED_DATA();
  const auto model = triangulate_grid(read_irap_binary(test::kXtgeoDir / kGri[0]));
  const auto& mesh = model.horizons[0].mesh;
  std::size_t half_cells = 0;
  for (auto f : mesh.faces()) {
    std::vector<OpenMesh::Vec3d> p;
    for (auto v : mesh.fv_range(f)) p.push_back(mesh.point(v));
    const double area = 0.5 * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]));
    ASSERT_GT(area, 0) << "face " << f.idx();
    half_cells += std::abs(area - 200.0) < 1e-3 ? 1 : 0;  // 20 m x 20 m / 2
    ASSERT_GT(mesh.calc_face_normal(f)[2], 0) << "face " << f.idx();
  }
  EXPECT_EQ(half_cells, mesh.n_faces());
  std::ostringstream report;
  EXPECT_TRUE(
      OpenMesh::Utils::MeshCheckerT<TriMesh>(mesh).check(OpenMesh::Utils::MeshCheckerT<TriMesh>::CHECK_ALL, report))
      << report.str();
}

// ------------------------------------------------------------------------------------------- ASCII twin

TEST(ReekGrids, AsciiTwinGivesTheSameNodesAndPositions) {
  SKIP_WITHOUT_SHARED_DATA();
  const auto binary = read_irap_binary(test::kXtgeoDir / "01_topreek_rota.gri");
  const auto ascii = read_irap_ascii(test::kXtgeoDir / "topreek_rota.fgr");
  ASSERT_EQ(ascii.nx, binary.nx);
  ASSERT_EQ(ascii.ny, binary.ny);
  EXPECT_EQ(ascii.xori, binary.xori);
  EXPECT_EQ(ascii.yori, binary.yori);
  EXPECT_EQ(ascii.xinc, binary.xinc);
  EXPECT_EQ(ascii.yinc, binary.yinc);
  EXPECT_NEAR(ascii.rotation, binary.rotation, 1e-6);
  ASSERT_EQ(ascii.values.size(), binary.values.size());
  for (std::size_t n = 0; n < ascii.values.size(); ++n) {
    ASSERT_EQ(std::isnan(ascii.values[n]), std::isnan(binary.values[n])) << "node " << n;
    // The ASCII file prints the f32 values with 4 decimals.
    if (!std::isnan(ascii.values[n])) {
      ASSERT_NEAR(ascii.values[n], binary.values[n], 5.1e-5) << "node " << n;
    }
  }
  const auto a = triangulate_grid(ascii), b = triangulate_grid(binary);
  const auto &ma = a.horizons[0].mesh, &mb = b.horizons[0].mesh;
  ASSERT_EQ(ma.n_vertices(), mb.n_vertices());
  ASSERT_EQ(ma.n_faces(), mb.n_faces());
  for (auto v : ma.vertices()) {
    const auto d = ma.point(v) - mb.point(mb.vertex_handle(v.idx()));
    ASSERT_LT(std::abs(d[0]) + std::abs(d[1]), 1e-3) << "vertex " << v.idx();  // f32 header, printed to 6 decimals
  }
  for (auto f : ma.faces()) {
    std::vector<int> fa, fb;
    for (auto v : ma.fv_range(f)) fa.push_back(v.idx());
    for (auto v : mb.fv_range(mb.face_handle(f.idx()))) fb.push_back(v.idx());
    ASSERT_EQ(fa, fb) << "face " << f.idx();
  }
}

// ------------------------------------------------------------------------------------------- ZMAP+

TEST(ReekGrids, NonRotatedZmapMatchesAnIndependentParse) {
  SKIP_WITHOUT_SHARED_DATA();
  const auto text = test::contents(test::kXtgeoDir / "topreek_nonrota.zmap");
  const auto z = scan_zmap(text);
  ASSERT_EQ(z.nrow, 209);
  ASSERT_EQ(z.ncol, 205);
  ASSERT_EQ(z.values.size(), 209U * 205U);
  const auto grid = parse_zmap(text, "topreek_nonrota.zmap");
  EXPECT_EQ(grid.name, "topreek_nonrota.zmap");  // the header's name
  EXPECT_EQ(grid.nx, z.ncol);
  EXPECT_EQ(grid.ny, z.nrow);
  const auto model = triangulate_grid(grid);
  const auto& mesh = model.horizons[0].mesh;
  const auto by_xy = vertices_by_position(mesh);
  const double dx = (z.xmax - z.xmin) / (z.ncol - 1), dy = (z.ymax - z.ymin) / (z.nrow - 1);
  std::size_t defined = 0;
  std::vector<bool> mask(z.values.size());
  for (std::size_t k = 0; k < z.values.size(); ++k) {
    const auto col = static_cast<int>(k) / z.nrow, row_from_top = static_cast<int>(k) % z.nrow;
    if (z.values[k] == z.null_value) continue;
    ++defined;
    mask[static_cast<std::size_t>((z.nrow - 1 - row_from_top) * z.ncol + col)] = true;
    const double x = z.xmin + col * dx, y = z.ymax - row_from_top * dy;
    const auto it = by_xy.find({std::llround(x * 1000), std::llround(y * 1000)});
    ASSERT_NE(it, by_xy.end()) << "no vertex at " << x << " " << y;
    ASSERT_EQ(it->second, -z.values[k]) << "at " << x << " " << y;
  }
  EXPECT_EQ(mesh.n_vertices(), defined);
  EXPECT_EQ(mesh.n_faces(), triangles_of(mask, z.ncol, z.nrow));
}

TEST(ReekGrids, ZmapExample) {
  SKIP_WITHOUT_SHARED_DATA();
  const auto text = test::contents(test::kXtgeoDir / "zmap_example.zmap");
  const auto z = scan_zmap(text);
  ASSERT_EQ(z.nrow, 5);
  ASSERT_EQ(z.ncol, 4);
  const auto model = triangulate_grid(parse_zmap(text, "zmap_example.zmap"));
  const auto& mesh = model.horizons[0].mesh;
  const auto by_xy = vertices_by_position(mesh);
  std::size_t defined = 0;
  std::vector<bool> mask(z.values.size());
  for (std::size_t k = 0; k < z.values.size(); ++k) {
    if (z.values[k] == z.null_value) continue;
    ++defined;
    const int col = static_cast<int>(k) / z.nrow, row = static_cast<int>(k) % z.nrow;
    mask[static_cast<std::size_t>((z.nrow - 1 - row) * z.ncol + col)] = true;
  }
  EXPECT_EQ(mesh.n_vertices(), defined);
  EXPECT_EQ(mesh.n_faces(), triangles_of(mask, z.ncol, z.nrow));
  // The first value sits at (xmin, ymax), the last at (xmax, ymin).
  EXPECT_EQ(by_xy.at({std::llround(z.xmin * 1000), std::llround(z.ymax * 1000)}), -z.values.front());
  EXPECT_EQ(by_xy.at({std::llround(z.xmax * 1000), std::llround(z.ymin * 1000)}), -z.values.back());
}

// The rotation convention checked on geology: the non-rotated ZMAP+ grid is the same top horizon
// resampled at 50 m, so wherever both exist the rotated binary grid's triangles (located here with
// a bucket grid, interpolated barycentrically) give the same depth to well under a metre.
TEST(ReekGrids, RotatedGridAgreesWithTheNonRotatedTwin) {
  SKIP_WITHOUT_SHARED_DATA();
  const auto model = triangulate_grid(read_irap_binary(test::kXtgeoDir / "01_topreek_rota.gri"));
  const auto& mesh = model.horizons[0].mesh;
  const auto z = scan_zmap(test::contents(test::kXtgeoDir / "topreek_nonrota.zmap"));

  constexpr double kBucket = 100.0;
  double x0 = 1e300, y0 = 1e300;
  for (auto v : mesh.vertices()) {
    x0 = std::min(x0, mesh.point(v)[0]);
    y0 = std::min(y0, mesh.point(v)[1]);
  }
  std::map<std::pair<long, long>, std::vector<int>> buckets;
  for (auto f : mesh.faces()) {
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (auto v : mesh.fv_range(f))
      for (int k = 0; k < 2; ++k) {
        lo[k] = std::min(lo[k], mesh.point(v)[k]);
        hi[k] = std::max(hi[k], mesh.point(v)[k]);
      }
    for (long bx = std::lround(std::floor((lo[0] - x0) / kBucket));
         bx <= std::lround(std::floor((hi[0] - x0) / kBucket)); ++bx)
      for (long by = std::lround(std::floor((lo[1] - y0) / kBucket));
           by <= std::lround(std::floor((hi[1] - y0) / kBucket)); ++by)
        buckets[{bx, by}].push_back(f.idx());
  }
  auto depth_at = [&](double x, double y) -> std::optional<double> {
    const auto it =
        buckets.find({std::lround(std::floor((x - x0) / kBucket)), std::lround(std::floor((y - y0) / kBucket))});
    if (it == buckets.end()) return std::nullopt;
    for (int f : it->second) {
      std::vector<OpenMesh::Vec3d> p;
      for (auto v : mesh.fv_range(mesh.face_handle(f))) p.push_back(mesh.point(v));
      const double det = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]);
      const double b1 = ((x - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (y - p[0][1])) / det;
      const double b2 = ((p[1][0] - p[0][0]) * (y - p[0][1]) - (x - p[0][0]) * (p[1][1] - p[0][1])) / det;
      if (b1 >= -1e-9 && b2 >= -1e-9 && b1 + b2 <= 1 + 1e-9)
        return -((1 - b1 - b2) * p[0][2] + b1 * p[1][2] + b2 * p[2][2]);
    }
    return std::nullopt;
  };

  const double dx = (z.xmax - z.xmin) / (z.ncol - 1), dy = (z.ymax - z.ymin) / (z.nrow - 1);
  std::vector<double> errors;
  std::size_t defined = 0;
  for (std::size_t k = 0; k < z.values.size(); ++k) {
    if (z.values[k] == z.null_value) continue;
    ++defined;
    const int col = static_cast<int>(k) / z.nrow, row = static_cast<int>(k) % z.nrow;
    if (const auto d = depth_at(z.xmin + col * dx, z.ymax - row * dy)) errors.push_back(std::abs(*d - z.values[k]));
  }
  // Measured: 28,506 of the 28,507 defined ZMAP nodes inside the triangulation, median difference 0.143 m.
  // Rotated clockwise instead (checked once by bilinear interpolation in Python), 381 overlap, 49 m apart.
  EXPECT_GT(errors.size(), defined * 99 / 100);
  std::nth_element(errors.begin(), errors.begin() + static_cast<long>(errors.size() / 2), errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.5);
  RecordProperty("zmap_defined", static_cast<int>(defined));
  RecordProperty("located", static_cast<int>(errors.size()));
  RecordProperty("median_difference_mm", static_cast<int>(std::lround(errors[errors.size() / 2] * 1000)));
}

// ------------------------------------------------------------------------------------------- fault polygons

struct XyzCount {
  std::size_t polygons = 0, points = 0;
};

XyzCount count_xyz(const std::string& text) {
  XyzCount c;
  std::istringstream in(text);
  double x, y, z;
  while (in >> x >> y >> z) {
    if (x == 999.0 && y == 999.0 && z == 999.0)
      ++c.polygons;
    else
      ++c.points;
  }
  return c;
}

double f32_ulp(double v) {
  const float f = static_cast<float>(v);
  return std::nextafter(f, std::numeric_limits<float>::infinity()) - f;
}

TEST(ReekFaultPolygons, XyzCsvAndZmapHoldTheSameSevenPolygons) {
  SKIP_WITHOUT_SHARED_DATA();
  const auto xyz_text = test::contents(test::kXtgeoDir / "top_upper_reek_faultpoly.xyz");
  const auto count = count_xyz(xyz_text);
  ASSERT_EQ(count.polygons, 7U);
  ASSERT_EQ(count.points, 754U);
  // The CSV, counted here: one row per point and its POLY_ID.
  std::istringstream csv(test::contents(test::kXtgeoDir / "top_upper_reek_faultpoly.csv"));
  std::string line;
  std::getline(csv, line);
  ASSERT_EQ(line.substr(0, 29), "X_UTME,Y_UTMN,Z_TVDSS,POLY_ID");
  std::vector<std::int64_t> csv_ids;
  while (std::getline(csv, line))
    if (!line.empty()) csv_ids.push_back(std::stoll(line.substr(line.rfind(',') + 1)));
  ASSERT_EQ(csv_ids.size(), 754U);

  const auto xyz = parse_polygons_xyz(xyz_text, "top_upper_reek_faultpoly.xyz");
  const auto from_csv = read_polygons_csv(test::kXtgeoDir / "top_upper_reek_faultpoly.csv");
  const auto from_zmap = read_zmap_polygons(test::kXtgeoDir / "top_upper_reek_faultpoly.zmap");
  for (const auto* set : {&xyz, &from_csv, &from_zmap}) {
    ASSERT_EQ(set->lines.size(), count.polygons);
    std::size_t points = 0;
    for (const auto& l : set->lines) points += l.points.size();
    EXPECT_EQ(points, count.points);
    EXPECT_TRUE(set->crs.z_was_depth);
  }
  std::size_t n = 0;
  for (std::size_t p = 0; p < 7; ++p) {
    SCOPED_TRACE("polygon " + std::to_string(p));
    const auto& a = xyz.lines[p];
    const auto& b = from_csv.lines[p];
    const auto& c = from_zmap.lines[p];
    ASSERT_EQ(b.points.size(), a.points.size());
    ASSERT_EQ(c.points.size(), a.points.size());
    EXPECT_EQ(a.id, -1);  // the xyz file does not number them
    EXPECT_EQ(b.id, static_cast<std::int64_t>(p));
    EXPECT_EQ(c.id, static_cast<std::int64_t>(p));
    EXPECT_EQ(a.points.front(), a.points.back());  // closed by repeating the first point
    for (std::size_t k = 0; k < a.points.size(); ++k, ++n) {
      EXPECT_EQ(csv_ids[n], b.id);
      EXPECT_EQ(b.points[k], a.points[k]) << "point " << k;  // the same decimals in both files
      for (std::size_t d = 0; d < 3; ++d)                    // the ZMAP+ file holds f32 values
        EXPECT_LE(std::abs(c.points[k][d] - a.points[k][d]), f32_ulp(a.points[k][d])) << "point " << k << " " << d;
    }
  }
}

}  // namespace
}  // namespace basinmesh
