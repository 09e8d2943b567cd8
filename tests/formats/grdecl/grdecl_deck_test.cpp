// The GRDECL deck reader: lexical rules, keywords, INCLUDE, FAULTS, and the
// bad-input corpus (tests/corpus/grdecl/<case>.grdecl with <case>.expected).
#include "grdecl_deck.hpp"
#include "grdecl_identify.hpp"
#include "grdecl_test_grids.hpp"
#include "parse_error.hpp"

#include "temp_dir_test.hpp"

#include "expect_identification.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string>

namespace basinmesh::grdecl {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::string& text, const fs::path& name = "deck.grdecl") {
  try {
    (void)parse_grdecl(text, name);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

class GrdeclIncludes : public test::TempDirTest {
 protected:
  void write(const fs::path& name, const std::string& text) const {
    fs::create_directories((dir_ / name).parent_path());
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
};

TEST(GrdeclDeck, CommentsRepeatsAndNumbersSplitAcrossLines) {
  // Pillars split anywhere across lines, '/' glued to a number, comments everywhere, n*v repeats.
  const auto deck = parse_grdecl(
      "-- licence lines\n"
      "SPECGRID -- dimensions\n 2 1 1 1 F /\n"
      "COORD\n 0 0 1000 0 0 1010 100 0 1000 100\n 0 1010 200 0 1000 200 0 1010 0 100 1000 0 100\n"
      "1010 100 100 1000 100 100 1010 200 100 1000 200 100 1010/\n"
      "ZCORN 8*1000 -- top\n 8*1010/\n"
      "ACTNUM\n 1 0 /",
      "deck.grdecl");
  EXPECT_EQ(deck.dims, (std::array<std::int64_t, 3>{2, 1, 1}));
  ASSERT_EQ(deck.coord.size(), 36U);
  EXPECT_EQ(deck.coord[9], 100);
  EXPECT_EQ(deck.coord[35], 1010);
  ASSERT_EQ(deck.zcorn.size(), 16U);
  EXPECT_EQ(deck.zcorn[7], 1000);
  EXPECT_EQ(deck.zcorn[8], 1010);
  EXPECT_EQ(deck.actnum, (std::vector<std::uint8_t>{1, 0}));
  EXPECT_EQ(deck.active_count(), 1);
}

TEST(GrdeclDeck, NumbersAsEclipseWritesThem) {
  test::BoxGrid box(1, 1, 1);
  auto text = box.text();
  text.replace(text.find("ZCORN\n"), 6, "ZCORN\n +1.0E3 1.0D3 1000.000 1e+03 4*1010.0 /\nIGNORED\n");
  const auto deck = parse_deck(text, "deck.grdecl");
  ASSERT_GE(deck.zcorn.size(), 4U);
  EXPECT_EQ(deck.zcorn[0], 1000);
  EXPECT_EQ(deck.zcorn[1], 1000);  // Fortran D exponent
  EXPECT_EQ(deck.zcorn[3], 1000);
}

TEST(GrdeclDeck, UnknownKeywordsAreSkippedAndListed) {
  test::BoxGrid box(2, 1, 1);
  box.extra =
      "NOECHO\n"
      "RPTGRID\n 'ALLNNC' /\n"
      "PORO\n 0.25 0.3 /\n"
      "NTG 2*0.8 /\n"
      "EQUALS\n 'PERMX' 100 1 2 1 1 1 1 /\n 'PERMY' 100 1 2 1 1 1 1 /\n /\n"
      "PINCH\n/\n"
      "MULTFLT\n 'F1' 0.1 /\n/\n"
      "BOX\n 1 1 1 1 1 1 /\n"
      "ECHO\n";
  const auto deck = parse_grdecl(box.text(), "deck.grdecl");
  ASSERT_EQ(deck.properties.size(), 2U);
  EXPECT_EQ(deck.properties[0].name, "PORO");
  EXPECT_EQ(deck.properties[0].values, (std::vector<double>{0.25, 0.3}));
  EXPECT_EQ(deck.properties[1].name, "NTG");
  EXPECT_EQ(deck.properties[1].values, (std::vector<double>{0.8, 0.8}));
  EXPECT_EQ(deck.skipped, (std::vector<std::string>{"RPTGRID", "EQUALS", "PINCH", "MULTFLT", "BOX"}));
}

TEST(GrdeclDeck, MapAndUnitKeywords) {
  test::BoxGrid box(1, 1, 1);
  const auto deck = parse_grdecl(
      "MAPUNITS\n'METRES  ' /\nMAPAXES\n 0.0 100.0\n 0.0 0.0\n 100.0 0.0 /\nGRIDUNIT\n'FEET    ' 'MAP     ' /\n"
      "GDORIENT\nINC INC INC DOWN LEFT /\n" +
          box.text(),
      "deck.grdecl");
  EXPECT_EQ(deck.map_units, "METRES");
  EXPECT_EQ(deck.map_axes, (std::vector<double>{0, 100, 0, 0, 100, 0}));
  EXPECT_EQ(deck.grid_unit, "FEET");
  EXPECT_EQ(deck.grid_unit_map, "MAP");
  EXPECT_EQ(deck.gdorient, (std::vector<std::string>{"INC", "INC", "INC", "DOWN", "LEFT"}));
}

TEST(GrdeclDeck, FaultsRecordsShareALineAndNames) {
  test::BoxGrid box(3, 2, 2);
  box.extra =
      "FAULTS\n"
      "-- NAME IX1 IX2 IY1 IY2 IZ1 IZ2 FACE\n"
      " 'A' 1 1 1 2 1 2 I / 'B' 1 3 1 1 1 2 J- /\n"
      " 'A' 2 2 2 2 1 1 X+ /\n"
      " B 1 1 1 1 2 2 K /\n"
      " /\n";
  const auto deck = parse_grdecl(box.text(), "deck.grdecl");
  ASSERT_EQ(deck.faults.size(), 2U);
  EXPECT_EQ(deck.fault_records, 4U);
  EXPECT_EQ(deck.faults[0].name, "A");
  ASSERT_EQ(deck.faults[0].faces.size(), 2U);
  EXPECT_EQ(deck.faults[0].faces[0].range, (std::array<std::int64_t, 6>{0, 0, 0, 1, 0, 1}));
  EXPECT_EQ(deck.faults[0].faces[0].face, FaceDir::x_plus);
  EXPECT_EQ(deck.faults[0].faces[1].face, FaceDir::x_plus);
  EXPECT_EQ(deck.faults[1].faces[0].face, FaceDir::y_minus);
  EXPECT_EQ(deck.faults[1].faces[1].face, FaceDir::z_plus);
  EXPECT_EQ(deck.faults[1].faces[1].where.line, deck.faults[0].faces[1].where.line + 1);
}

TEST_F(GrdeclIncludes, IncludeIsRelativeToTheIncludingFile) {
  test::BoxGrid box(2, 1, 1);
  auto text = box.text();
  const auto zcorn = text.find("ZCORN");
  write("grid/geometry.inc", text.substr(zcorn) + "INCLUDE\n '../faults/faults.inc' /\n");
  write("faults/faults.inc", "FAULTS\n 'F' 1 1 1 1 1 1 I /\n/\n");
  write("main.grdecl", text.substr(0, zcorn) + "INCLUDE\n './grid/geometry.inc' /\n");
  const auto deck = read_grdecl(dir_ / "main.grdecl");
  EXPECT_EQ(deck.zcorn.size(), 16U);
  ASSERT_EQ(deck.faults.size(), 1U);
  ASSERT_EQ(deck.included.size(), 2U);
  EXPECT_EQ(deck.included[1].filename(), "faults.inc");
  // Messages name the included file and its own line.
  write("faults/faults.inc", "FAULTS\n 'F' 1 1 1 1 1 1 W /\n/\n");
  try {
    (void)read_grdecl(dir_ / "main.grdecl");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    const auto where = (dir_ / "faults/faults.inc").string() + ":2: expected a fault face";
    EXPECT_EQ(std::string(e.what()).substr(0, where.size()), where);
  }
}

TEST_F(GrdeclIncludes, IncludeCyclesAreRefused) {
  write("a.grdecl", "SPECGRID\n 1 1 1 /\nINCLUDE\n 'b.inc' /\n");
  write("b.inc", "-- b\nINCLUDE\n 'a.grdecl' /\n");
  try {
    (void)read_grdecl(dir_ / "a.grdecl");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("b.inc:2: expected an INCLUDE file not already being read, found 'a.grdecl' (cycle "
                        "a.grdecl -> b.inc -> a.grdecl)"),
              std::string::npos)
        << what;
  }
  write("self.inc", "INCLUDE\n 'self.inc' /\n");
  write("c.grdecl", "INCLUDE\n 'self.inc' /\n");
  EXPECT_THROW((void)read_grdecl(dir_ / "c.grdecl"), ParseError);
}

TEST(GrdeclDeck, FaultsAloneAreADeckButNotAGrid) {
  const std::string text = "FAULTS\n 'F1' 1 1 1 1 1 4 I /\n/\n";
  const auto deck = parse_deck(text, "faults.grdecl");
  EXPECT_EQ(deck.faults.size(), 1U);
  EXPECT_EQ(error_of(text, "faults.grdecl"),
            "faults.grdecl:3: expected SPECGRID or DIMENS (a corner-point grid), found the end of the file");
}

TEST(GrdeclDeck, LimitsBoundMemory) {
  ParseOptions small;
  small.max_values = 100;
  EXPECT_THROW((void)parse_deck("ZCORN\n 1000*1 /\n", "x.grdecl", small), ParseError);
  EXPECT_THROW((void)parse_deck("SPECGRID\n 10 10 10 /\n", "x.grdecl", small), ParseError);
  EXPECT_NO_THROW((void)parse_deck("ZCORN\n 100*1 /\n", "x.grdecl", small));
}

TEST(GrdeclIdentify, SignatureAndExtension) {
  test::expect_identification(identify, Identification::yes,
                              {{"a.grdecl", "-- comment\n\nSPECGRID\n 1 1 1 /\n"}, {"a.inc", "NOECHO\n\nMAPUNITS\n"}});
  test::expect_identification(identify, Identification::unknown, {{"a.GRDECL", "\x01\x02 garbage"}, {"a.grdecl", ""}});
  test::expect_identification(identify, Identification::no,
                              {{"a.ts", "GOCAD TSurf 1\n"}, {"a.vtu", "<?xml version=\"1.0\"?>\n"}});
}

// ------------------------------------------------------------------------------------------- corpus
// Each bad case fails with exactly the message in <case>.expected (the case's file name as its name).
TEST(GrdeclCorpus, EveryCaseGivesItsExpectedMessage) {
  const fs::path corpus = fs::path(BASINMESH_SOURCE_DIR) / "tests" / "corpus" / "grdecl";
  std::set<fs::path> cases;
  for (const auto& entry : fs::directory_iterator(corpus))
    if (entry.path().extension() == ".grdecl") cases.insert(entry.path());
  ASSERT_GE(cases.size(), 20U);
  for (const auto& path : cases) {
    const auto expected_path = fs::path(path).replace_extension(".expected");
    if (!std::getenv("BASINMESH_UPDATE_CORPUS")) {
      ASSERT_TRUE(fs::exists(expected_path)) << expected_path;
    }
    auto expected = test::file_text(expected_path);
    while (!expected.empty() && (expected.back() == '\n' || expected.back() == '\r')) expected.pop_back();
    const auto text = test::file_text(path);
    const auto found = error_of(text, path.filename());
    if (std::getenv("BASINMESH_UPDATE_CORPUS")) std::ofstream(expected_path) << found << "\n";  // then review them
    EXPECT_EQ(found, expected) << path.filename();
  }
}

}  // namespace
}  // namespace basinmesh::grdecl
