// Writes the MSH files (ASCII, and binary as <stem>_binary.msh) that check_msh.py
// gives to Gmsh and meshio, and prints what they hold as JSON: {"<file>": mesh, ...}.
#include "mesh_samples.hpp"
#include "msh.hpp"

#include <basinmesh/json_writer.hpp>

#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
  return basinmesh::test::run_sample_writer(argc, argv, "msh_write_sample", "DIR", 1, 1, [](const auto& args) {
    const std::filesystem::path dir = args[0];
    auto no_layer = basinmesh::test::hex_block(2, 1, 1);
    no_layer.cell_data.clear();
    const std::pair<const char*, basinmesh::VolumeMesh> meshes[] = {
        {"mixed.msh", basinmesh::test::mixed_mesh()},
        {"block.msh", basinmesh::test::hex_block(3, 2, 2)},
        {"tets.msh", basinmesh::test::tetrahedralize(basinmesh::test::hex_block(2, 2, 1))},
        {"no_layer.msh", no_layer}};
    basinmesh::JsonWriter json(0);
    json.begin_object();
    for (const auto& [name, mesh] : meshes) {
      basinmesh::write_msh(mesh, dir / name);
      json.key(name).raw(basinmesh::test::to_json(mesh));
      // The same mesh as binary MSH: <stem>_binary.msh.
      const auto binary = std::filesystem::path(name).stem().string() + "_binary.msh";
      basinmesh::MshWriteOptions options;
      options.binary = true;
      basinmesh::write_msh(mesh, dir / binary, options);
      json.key(binary).raw(basinmesh::test::to_json(mesh));
    }
    json.end_object();
    std::cout << json.str() << '\n';
  });
}
