#pragma once
// What the GOCAD tests compare against: an independent line scan of a GOCAD
// file (std::istringstream and std::strtod, nothing of the reader), the
// ringmesh paths, a temporary folder per test.
#include "temp_dir_test.hpp"

#include <gtest/gtest.h>
#include <basinmesh/data/basin_model.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace basinmesh::test {

namespace fs = std::filesystem;

inline fs::path ringmesh(const std::string& name) {
  return fs::path(BASINMESH_SHARED_DIR) / "data" / "ringmesh" / name;
}

#define GOCAD_NEEDS(path) \
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "needs ../shared/data: absent"

struct ScanPart {
  std::size_t vertices = 0, triangles = 0;  // defined in this TFACE section
  double zmin = std::numeric_limits<double>::infinity(), zmax = -std::numeric_limits<double>::infinity();  // stored z
};

struct ScanObject {
  std::string name;
  std::size_t vertices = 0, atoms = 0, triangles = 0;  // VRTX+PVRTX+ATOM+PATOM, ATOM+PATOM, TRGL
  std::vector<ScanPart> parts;
  std::vector<std::string> properties;
  // Per vertex in file order: stored position and the values after it (PVRTX: after xyz, PATOM: after the ref).
  std::vector<std::array<double, 3>> stored;
  std::vector<std::vector<double>> values;
  std::vector<bool> atom;
  std::vector<std::size_t> atom_of;  // for an atom: the index of the vertex it copies
};

struct Scan {
  std::vector<ScanObject> objects;
  std::map<std::string, std::string> face_type;  // Model3d TFACE: surface -> first type
  double zmin = std::numeric_limits<double>::infinity(), zmax = -std::numeric_limits<double>::infinity();
  std::size_t vertices = 0, triangles = 0;
  [[nodiscard]] const ScanObject& object(const std::string& name) const {
    for (const auto& o : objects)
      if (o.name == name) return o;
    throw std::runtime_error("no object " + name);
  }
};

inline Scan scan_gocad(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  Scan scan;
  std::string line;
  ScanObject* cur = nullptr;
  std::map<long, std::size_t> index;  // id -> vertex index in the current object
  bool in_header = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream tokens(line);
    std::string key;
    tokens >> key;
    if (key == "GOCAD") {
      std::string type;
      tokens >> type;
      if (type == "TSurf" || type == "Tsurf") {
        scan.objects.emplace_back();
        cur = &scan.objects.back();
        index.clear();
      }
      continue;
    }
    if (cur == nullptr) {
      if (key == "TFACE") {
        std::string id, type, surface;
        tokens >> id >> type >> surface;
        scan.face_type.emplace(surface, type);
      }
      continue;
    }
    if (key == "HEADER") in_header = line.find('}') == std::string::npos;
    if (in_header) {
      if (line.rfind("name:", 0) == 0) {
        auto value = line.substr(5);
        while (!value.empty() && value.front() == ' ') value.erase(0, 1);
        while (!value.empty() && value.back() == ' ') value.pop_back();
        if (cur->name.empty()) cur->name = value;
      }
      if (line.find('}') != std::string::npos) in_header = false;
      continue;
    }
    if (key == "PROPERTIES") {
      for (std::string p; tokens >> p;) cur->properties.push_back(p);
    } else if (key == "TFACE") {
      cur->parts.emplace_back();
    } else if (key == "VRTX" || key == "PVRTX" || key == "ATOM" || key == "PATOM") {
      if (cur->parts.empty()) cur->parts.emplace_back();
      long id = 0;
      tokens >> id;
      std::array<double, 3> p{};
      const bool atom = key == "ATOM" || key == "PATOM";
      std::size_t of = 0;
      if (atom) {
        long ref = 0;
        tokens >> ref;
        of = index.at(ref);
        p = cur->stored[of];
        ++cur->atoms;
      } else {
        std::string x, y, z;
        tokens >> x >> y >> z;
        p = {std::strtod(x.c_str(), nullptr), std::strtod(y.c_str(), nullptr), std::strtod(z.c_str(), nullptr)};
        scan.zmin = std::min(scan.zmin, p[2]);
        scan.zmax = std::max(scan.zmax, p[2]);
      }
      std::vector<double> values;
      if (key == "PVRTX" || key == "PATOM")
        for (std::string v; tokens >> v;) values.push_back(std::strtod(v.c_str(), nullptr));
      index[id] = cur->stored.size();
      cur->stored.push_back(p);
      cur->values.push_back(values);
      cur->atom.push_back(atom);
      cur->atom_of.push_back(of);
      ++cur->vertices;
      ++scan.vertices;
      auto& part = cur->parts.back();
      ++part.vertices;
      part.zmin = std::min(part.zmin, p[2]);
      part.zmax = std::max(part.zmax, p[2]);
    } else if (key == "TRGL") {
      if (cur->parts.empty()) cur->parts.emplace_back();
      ++cur->parts.back().triangles;
      ++cur->triangles;
      ++scan.triangles;
    } else if (key == "END") {
      cur = nullptr;
    }
  }
  return scan;
}

inline std::vector<std::string> names(const std::vector<Surface>& list) {
  std::vector<std::string> out;
  for (const auto& s : list) out.push_back(s.name);
  return out;
}

}  // namespace basinmesh::test
