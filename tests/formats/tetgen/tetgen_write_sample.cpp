// Writes the TetGen files that check_tetgen.py gives to the tetgen executable,
// and prints what they hold as JSON: {"<stem or file>": mesh, ...}.
#include "mesh_samples.hpp"
#include "tetgen.hpp"

#include <basinmesh/json_writer.hpp>

#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
  return basinmesh::test::run_sample_writer(argc, argv, "tetgen_write_sample", "DIR", 1, 1, [](const auto& args) {
    const std::filesystem::path dir = args[0];
    auto tets = basinmesh::test::tetrahedralize(basinmesh::test::hex_block(3, 2, 2, 1000.25));
    tets.point_data.push_back({"depth", 1, {}});
    for (std::size_t p = 0; p < tets.point_count(); ++p) tets.point_data[0].values.push_back(-tets.points[3 * p + 2]);
    basinmesh::write_tetgen(tets, dir / "block.ele");
    // A closed surface: the 24 boundary quads of a 2 x 2 x 2 block (its centre point unused).
    const auto surface = basinmesh::test::hex_block(2, 2, 2, 1000.25);
    basinmesh::write_tetgen_plc(surface, dir / "cube.poly");
    basinmesh::write_tetgen_plc(surface, dir / "cube.smesh");
    basinmesh::TetgenPlcOptions split;
    split.split_quads = true;
    basinmesh::write_tetgen_plc(surface, dir / "cube_split.poly", split);
    basinmesh::JsonWriter json(0);
    json.begin_object();
    json.key("block").raw(basinmesh::test::to_json(tets));
    json.key("cube").raw(basinmesh::test::to_json(surface));
    json.end_object();
    std::cout << json.str() << '\n';
  });
}
