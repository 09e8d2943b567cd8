// Writes the sample volume mesh to OUT.vtu (and OUT_faces.vtp) in the given
// encoding (compressed by default) and prints the mesh as JSON on stdout: what check_vtu.py compares the files against.
#include "mesh_samples.hpp"
#include "vtk_conversion.hpp"
#include "vtk_sample.hpp"

#include <basinmesh/json_writer.hpp>

#include <exception>
#include <iostream>
#include <string>

using basinmesh::JsonWriter;
using basinmesh::test::write_list;

int main(int argc, char** argv) {
  const char* usage = "OUT.vtu [compressed|appended|ascii]";
  return basinmesh::test::run_sample_writer(argc, argv, "vtk_write_sample", usage, 1, 2, [](const auto& args) {
    const auto mesh = basinmesh::test::sample_volume_mesh();
    const std::string encoding = args.size() == 2 ? args[1] : "compressed";
    basinmesh::write_vtu(mesh, args[0],
                         encoding == "ascii"      ? basinmesh::VtuEncoding::ascii
                         : encoding == "appended" ? basinmesh::VtuEncoding::appended
                                                  : basinmesh::VtuEncoding::compressed);

    JsonWriter json(0);
    json.begin_object();
    basinmesh::test::write_mesh_fields(json, mesh);
    json.key("crs").begin_object().key("name").value(mesh.crs.name);
    write_list(json, "axis_units", std::vector<std::string>(mesh.crs.axis_units.begin(), mesh.crs.axis_units.end()));
    json.key("z_was_depth").value(mesh.crs.z_was_depth).end_object();
    json.key("faces_file").value(basinmesh::faces_path(args[0]).string());
    json.end_object();
    std::cout << json.str() << '\n';
  });
}
