// --skip and --vary: the workflow they make, checked by validating and running it.
#include "test_support.hpp"

#include <basinmesh/executor.hpp>
#include <basinmesh/validator.hpp>
#include <basinmesh/workflow_edits.hpp>

namespace basinmesh {
namespace {

// source -> rename -> write, and a join that gathers the renamed models on its list port.
const char* const kChain =
    "basinmesh: 1\nstages:\n"
    "  read:   { type: testing.source }\n"
    "  rename: { type: testing.relay, in: { model: read.model }, params: { label: r } }\n"
    "  write:  { type: testing.write, in: { model: rename.model }, params: { path: out/model.name } }\n"
    "  join:   { type: testing.join, in: { models: [rename.model] } }\n"
    "  all:    { type: testing.write, in: { model: join.model }, params: { path: out/all.name } }\n";

class WorkflowEdits : public ::testing::Test {
 protected:
  Session session{{test::test_plugins("testing")}};
  test::TempDir scratch;

  Workflow parse(const std::string& text) {
    Diagnostics d;
    auto wf = parse_workflow_text(text, scratch.path() / "wf.yaml", "wf.yaml", d);
    EXPECT_FALSE(d.has_errors()) << d.to_text();
    return wf;
  }
  // Validates and runs; returns the diagnostics' text when the workflow is refused.
  std::string run(Workflow wf, Diagnostics d = {}) {
    expand_variations(wf, session.registry(), d);
    const auto plan = validate(wf, session.registry(), d);
    if (!plan) return d.to_text();
    const auto result = execute(*plan, {});
    EXPECT_EQ(result.status, StageStatus::ok) << result.error;
    std::string ids;
    for (const auto& s : plan->stages) ids += (ids.empty() ? "" : " ") + s.id;
    return ids;
  }
  std::string written(const std::string& file) { return test::contents(scratch.path() / "out" / file); }
};

TEST_F(WorkflowEdits, SkipPassesTheInputThrough) {
  auto wf = parse(kChain);
  Diagnostics d;
  skip_stage(wf, session.registry(), "rename", 1, d);
  EXPECT_FALSE(d.has_errors()) << d.to_text();
  EXPECT_EQ(run(wf), "read write join all");
  EXPECT_EQ(written("model.name"), "m\n");
  EXPECT_EQ(written("all.name"), "read.model=m\n");
}

TEST_F(WorkflowEdits, SkipRefusesAStageWhoseOutputHasNoInputOfItsType) {
  auto wf = parse(
      "basinmesh: 1\nstages:\n  read: { type: testing.source }\n"
      "  p: { type: testing.params, in: { model: read.model }, params: { path: a.ts } }\n"
      "  join: { type: testing.join, in: { models: [read.model], grids: p.grids } }\n");
  Diagnostics d;
  skip_stage(wf, session.registry(), "p", 1, d);
  skip_stage(wf, session.registry(), "jion", 2, d);
  EXPECT_EQ(d.to_text(),
            "--skip:1:1: error[cannot-skip]: cannot skip stage 'p' (testing.params): stage 'join' reads its output "
            "'grids' (basinmesh.GridStack@1), and no connected input of that type can pass through\n"
            "  hint: --skip works for stages whose input and output carry the same data, e.g. smoothers\n"
            "--skip:2:1: error[unknown-stage]: --skip names no stage 'jion' of this workflow\n"
            "  hint: did you mean 'join'?\n");
  EXPECT_NE(wf.find("p"), nullptr);  // a refused skip leaves the workflow as it was
}

TEST_F(WorkflowEdits, VaryBranchesDownstreamAndTheListPortGathersTheBranches) {
  auto wf = parse(kChain);
  Diagnostics d;
  add_variation(wf, "rename.label=a,b", 1, d);
  EXPECT_FALSE(d.has_errors()) << d.to_text();
  EXPECT_EQ(run(wf), "read rename@a rename@b write@a write@b join all");
  EXPECT_EQ(written("model.a.name"), "a(m)\n");
  EXPECT_EQ(written("model.b.name"), "b(m)\n");
  EXPECT_EQ(written("all.name"), "rename@a.model=a(m)+rename@b.model=b(m)\n");
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / "out" / "model.name"));
}

TEST_F(WorkflowEdits, TwoVariationsMultiplyAndTheFileCanDeclareThem) {
  auto wf = parse(std::string(kChain) + "vary: { rename.label: [a, b] }\n");
  ASSERT_EQ(wf.variations.size(), 1U);
  Diagnostics d;
  add_variation(wf, "read.label=x,y", 1, d);  // upstream of rename: every rename branch splits again
  EXPECT_EQ(run(wf),
            "read@x read@y rename@a@x rename@a@y rename@b@x rename@b@y write@a@x write@a@y write@b@x write@b@y join "
            "all");
  EXPECT_EQ(written("model.a.y.name"), "a(y)\n");
  EXPECT_EQ(written("all.name"),
            "rename@a@x.model=a(x)+rename@a@y.model=a(y)+rename@b@x.model=b(x)+rename@b@y.model=b(y)\n");
}

TEST_F(WorkflowEdits, VaryExplainsWhatItCannotDo) {
  auto wf = parse(kChain);
  Diagnostics d;
  add_variation(wf, "rename.lable=a,b", 1, d);
  add_variation(wf, "write.path=only.name", 2, d);
  add_variation(wf, "rename.label=a.1,a_1", 3, d);
  add_variation(wf, "nope.label=a,b", 4, d);
  add_variation(wf, "rename.label=[a,b", 5, d);
  EXPECT_EQ(run(wf, d),
            "--vary:4:1: error[unknown-stage]: --vary names no stage 'nope' of this workflow\n"
            "  hint: stages: read, rename, write, join, all\n"
            "--vary:5:14: error[yaml-syntax]: the values of --vary rename.label are not valid YAML: end of sequence "
            "flow not found\n"
            "--vary:1:1: error[unknown-param]: stage 'rename' (testing.relay) has no parameter 'lable' to vary\n"
            "  hint: did you mean 'label'?\n"
            "--vary:2:1: error[bad-value]: a variation of write.path needs two or more values, found 1\n"
            "--vary:3:14: error[bad-value]: the variation of rename.label gives two variants the label 'a_1'\n"
            "  hint: every value must differ after labelling (a.1)\n");
}

TEST_F(WorkflowEdits, ASetOfAVariedParameterIsAConflict) {
  auto wf = parse(std::string(kChain) + "vary: { rename.label: [a, b] }\n");
  Diagnostics d;
  apply_override(wf, "rename.label=z", 1, d);
  EXPECT_EQ(run(wf, d),
            "--set:1:1: error[conflict]: --set rename.label and a variation of rename.label cannot both apply\n"
            "  hint: drop the --set, or the variation (wf.yaml:8)\n");
}

TEST(VariantLabel, IsSafeInIdsAndFileNames) {
  RawValue v;
  v.items = {"0.5"};
  EXPECT_EQ(variant_label(v), "0_5");
  v.items = {"50", "50"};
  EXPECT_EQ(variant_label(v), "50x50");
  v.items = {"mean_value"};
  EXPECT_EQ(variant_label(v), "mean_value");
}

}  // namespace
}  // namespace basinmesh
