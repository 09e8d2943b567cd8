// Each invalid workflow under tests/workflows/invalid is rejected before
// anything runs, with exactly the diagnostics in its .expected file.
#include "test_support.hpp"

#include <basinmesh/validator.hpp>

#include <unistd.h>

namespace basinmesh {
namespace {

const std::filesystem::path kCases = test::kSourceDir / "tests/workflows/invalid";

class InvalidWorkflow : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() { session = new Session({test::test_plugins("testing")}); }
  static void TearDownTestSuite() { delete session; }
  static Session* session;
};
Session* InvalidWorkflow::session = nullptr;

TEST_P(InvalidWorkflow, GivesTheExpectedDiagnostics) {
  const std::string name = GetParam();
  Diagnostics diags;
  const auto text = test::contents(kCases / (name + ".yaml"));
  const Workflow wf = parse_workflow_text(text, kCases / (name + ".yaml"), name + ".yaml", diags);
  const auto plan = validate(wf, session->registry(), diags);
  EXPECT_FALSE(plan.has_value());
  EXPECT_TRUE(diags.has_errors());
  EXPECT_EQ(diags.to_text(), test::contents(kCases / (name + ".expected")));
}

std::vector<std::string> cases() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(kCases))
    if (e.path().extension() == ".yaml") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

INSTANTIATE_TEST_SUITE_P(Corpus, InvalidWorkflow, ::testing::ValuesIn(cases()),
                         [](const auto& test_case) { return test_case.param; });

class Overrides : public ::testing::Test {
 protected:
  Session session{{test::test_plugins("testing")}};
  Workflow workflow() {
    Diagnostics d;
    auto wf = parse_workflow_text(
        "basinmesh: 1\nstages:\n  read: { type: testing.source }\n"
        "  p: { type: testing.params, in: { model: read.model }, params: { path: a.ts } }\n",
        "/work/flows/wf.yaml", "wf.yaml", d);
    EXPECT_FALSE(d.has_errors());
    return wf;
  }
  // The workflow with `overrides` applied as --set options 1, 2, ... of the command line.
  Workflow with_overrides(std::initializer_list<const char*> overrides, Diagnostics& d) {
    auto wf = workflow();
    int option = 0;
    for (const char* o : overrides) apply_override(wf, o, ++option, d);
    return wf;
  }
};

TEST_F(Overrides, AreValidatedLikeTheFile) {
  Diagnostics d;
  auto wf = with_overrides({"p.cells=[200,150,3]", "p.wieghts=uniform", "q.count=2", "nonsense"}, d);
  EXPECT_FALSE(validate(wf, session.registry(), d).has_value());
  EXPECT_EQ(d.to_text(),
            "--set:3:1: error[unknown-stage]: --set names no stage 'q' of this workflow\n"
            "  hint: did you mean 'p'?\n"
            "--set:4:1: error[bad-override]: expected stage.param=value, found 'nonsense'\n"
            "  hint: e.g. --set grid.cells=[200,150]\n"
            "--set:1:9: error[bad-value]: parameter 'cells' of stage 'p' takes 2 values, found 3\n"
            "  hint: cells along i and j\n"
            "--set:2:1: error[unknown-param]: stage 'p' (testing.params) has no parameter 'wieghts'\n"
            "  hint: did you mean 'weights'?\n");
}

TEST_F(Overrides, SetValuesAndResolvePathsAgainstTheWorkingFolder) {
  Diagnostics d;
  auto wf = with_overrides({"p.cells=[200, 150]", "p.weights=uniform", "read.label=x y"}, d);
  const auto plan = validate(wf, session.registry(), d);
  ASSERT_TRUE(plan.has_value()) << d.to_text();
  const auto& p = plan->find("p")->params;
  EXPECT_EQ(p.integers("cells"), (std::vector<std::int64_t>{200, 150}));
  EXPECT_EQ(p.string("weights"), "uniform");
  EXPECT_EQ(plan->find("read")->params.string("label"), "x y");
  // From the file: against the workflow's folder; from the command line: against the working folder.
  EXPECT_EQ(p.path("path"), std::filesystem::path("/work/flows/a.ts"));
  apply_override(wf, "p.path=b.ts", 4, d);
  const auto again = validate(wf, session.registry(), d);
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->find("p")->params.path("path"), std::filesystem::current_path() / "b.ts");
}

TEST_F(Overrides, ACwdPathInTheFileResolvesAgainstTheWorkingFolder) {
  Diagnostics d;
  auto wf = workflow();
  wf.find("p")->params.front().value.items = {"${cwd}/out/c.ts"};
  const auto plan = validate(wf, session.registry(), d);
  ASSERT_TRUE(plan.has_value()) << d.to_text();
  EXPECT_EQ(plan->find("p")->params.path("path"), std::filesystem::current_path() / "out/c.ts");
}

TEST(DidYouMean, FindsNearMissesOnly) {
  const std::vector<std::string> ids{"smoothers.laplacian", "gridders.coons", "readers.gocad"};
  EXPECT_EQ(closest_match("smoothers.laplacain", ids), "smoothers.laplacian");
  EXPECT_EQ(closest_match("laplacian", ids), "smoothers.laplacian");
  EXPECT_EQ(closest_match("Gridders.Coons", ids), "gridders.coons");
  EXPECT_EQ(closest_match("writers.vtu", ids), "");
  EXPECT_EQ(did_you_mean("zz", {"a", "b"}, "port"), "ports: a, b");
  EXPECT_EQ(did_you_mean("zz", {}, "port"), "there is no port");
}

}  // namespace
}  // namespace basinmesh
