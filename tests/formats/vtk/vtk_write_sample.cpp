// Writes the sample volume mesh to OUT.vtu (and OUT_faces.vtp) in the given
// encoding (compressed by default) and prints the mesh as JSON on stdout: what check_vtu.py compares the files against.
#include "vtk_conversion.hpp"
#include "vtk_sample.hpp"

#include <basinmesh/json_writer.hpp>

#include <exception>
#include <iostream>
#include <string>

namespace {

using basinmesh::JsonWriter;

template <class T>
void write_list(JsonWriter& json, std::string_view key, const std::vector<T>& values) {
  json.key(key).begin_array();
  for (const auto& v : values) {
    if constexpr (std::is_floating_point_v<T>)
      json.value(static_cast<double>(v));
    else if constexpr (std::is_integral_v<T>)
      json.value(static_cast<std::int64_t>(v));
    else
      json.value(v);
  }
  json.end_array();
}

void write_arrays(JsonWriter& json, std::string_view key, const std::vector<basinmesh::NamedArray>& arrays) {
  json.key(key).begin_array();
  for (const auto& a : arrays) {
    json.begin_object().key("name").value(a.name).key("components").value(a.components);
    write_list(json, "values", a.values);
    json.end_object();
  }
  json.end_array();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::cerr << "usage: vtk_write_sample OUT.vtu [compressed|appended|ascii]\n";
    return 2;
  }
  try {
    const auto mesh = basinmesh::test::sample_volume_mesh();
    const std::string encoding = argc == 3 ? argv[2] : "compressed";
    basinmesh::write_vtu(mesh, argv[1],
                         encoding == "ascii"      ? basinmesh::VtuEncoding::ascii
                         : encoding == "appended" ? basinmesh::VtuEncoding::appended
                                                  : basinmesh::VtuEncoding::compressed);

    JsonWriter json(0);
    json.begin_object();
    write_list(json, "points", mesh.points);
    write_list(json, "cell_types", mesh.cell_types);
    write_list(json, "offsets", mesh.offsets);
    write_list(json, "connectivity", mesh.connectivity);
    write_arrays(json, "point_data", mesh.point_data);
    write_arrays(json, "cell_data", mesh.cell_data);
    write_list(json, "face_offsets", mesh.face_offsets);
    write_list(json, "face_connectivity", mesh.face_connectivity);
    write_list(json, "face_tag", mesh.face_tag);
    write_list(json, "face_tag_names", mesh.face_tag_names);
    json.key("crs").begin_object().key("name").value(mesh.crs.name);
    write_list(json, "axis_units", std::vector<std::string>(mesh.crs.axis_units.begin(), mesh.crs.axis_units.end()));
    json.key("z_was_depth").value(mesh.crs.z_was_depth).end_object();
    json.key("faces_file").value(basinmesh::faces_path(argv[1]).string());
    json.end_object();
    std::cout << json.str() << '\n';
  } catch (const std::exception& e) {
    std::cerr << "vtk_write_sample: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
