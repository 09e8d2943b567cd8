// The executor: each stage once, branches concurrently, a failure or a
// cancel stops the run with nothing partial written, the same result at any
// thread count.
#include "test_support.hpp"

#include <basinmesh/executor.hpp>
#include <basinmesh/validator.hpp>

#include <thread>

namespace basinmesh {
namespace {

const std::filesystem::path kValid = test::kSourceDir / "tests/workflows/valid";

class Executor : public ::testing::Test {
 protected:
  Session session{{test::test_plugins("testing")}};
  test::TempDir scratch;

  // The workflow, copied into the scratch folder so its relative outputs land there.
  Plan plan(const std::string& name, const std::vector<std::string>& sets = {}) {
    std::filesystem::copy_file(kValid / (name + ".yaml"), scratch.path() / (name + ".yaml"),
                               std::filesystem::copy_options::overwrite_existing);
    Diagnostics d;
    auto wf = parse_workflow(scratch.path() / (name + ".yaml"), d);
    for (std::size_t i = 0; i < sets.size(); ++i) apply_override(wf, sets[i], static_cast<int>(i) + 1, d);
    auto p = validate(wf, session.registry(), d);
    if (!p) throw std::runtime_error(d.to_text());
    return std::move(*p);
  }
};

TEST_F(Executor, RunsASharedPrefixOnceAndBranchesConcurrently) {
  std::filesystem::create_directories(scratch.path() / "out");
  const auto p = plan("diamond");
  RunOptions options;
  options.threads = 2;
  const auto result = execute(p, options);
  ASSERT_EQ(result.status, StageStatus::ok) << result.error;
  for (const auto& rec : result.stages) {
    EXPECT_EQ(rec.runs, 1) << rec.id;
    EXPECT_EQ(rec.status, StageStatus::ok) << rec.id;
  }
  // a and b waited for each other: they overlapped in time.
  const auto& a = result.stages[1];
  const auto& b = result.stages[2];
  EXPECT_LT(a.start_seconds, b.start_seconds + b.wall_seconds);
  EXPECT_LT(b.start_seconds, a.start_seconds + a.wall_seconds);
  EXPECT_EQ(test::contents(scratch.path() / "out/diamond.name"), "a.model=a(m)+b.model=b(m)\n");
  const auto report = run_report_json(p, result);
  EXPECT_NE(report.find("\"id\": \"read\""), std::string::npos);
  EXPECT_NE(report.find("\"parties\": 2"), std::string::npos);
  EXPECT_NE(report.find("\"peak_rss_mib\""), std::string::npos);
}

TEST_F(Executor, OneThreadCannotRunBranchesConcurrently) {
  std::filesystem::create_directories(scratch.path() / "out");
  const auto p = plan("diamond", {"a.timeout=0.2", "b.timeout=0.2"});
  RunOptions options;
  options.threads = 1;
  const auto result = execute(p, options);
  EXPECT_EQ(result.status, StageStatus::failed);
  EXPECT_EQ(result.failed_stage, "a");
  EXPECT_EQ(result.error, "peers did not arrive: stages did not run concurrently");
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / "out/diamond.name"));
}

TEST_F(Executor, AFailingStageStopsTheRunAndNothingDownstreamRuns) {
  const auto result = execute(plan("failing"), {});
  EXPECT_EQ(result.status, StageStatus::failed);
  EXPECT_EQ(result.failed_stage, "fail");
  EXPECT_EQ(result.error, "failed on purpose");
  EXPECT_EQ(result.stages[2].status, StageStatus::skipped);
  EXPECT_EQ(result.stages[2].runs, 0);
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / "failing.name"));
}

TEST_F(Executor, AStageThatProducesNothingFails) {
  const auto result = execute(plan("failing", {"fail.silent=true"}), {});
  EXPECT_EQ(result.status, StageStatus::failed);
  EXPECT_EQ(result.error, "produced nothing on its output 'model'");
}

TEST_F(Executor, CancellingStopsCleanly) {
  const auto p = plan("cancel");
  std::atomic<bool> cancel{false};
  std::thread trigger([&] {
    while (!std::filesystem::exists(scratch.path() / "waiting.marker"))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    cancel = true;
  });
  RunOptions options;
  options.cancel = &cancel;
  const auto result = execute(p, options);
  trigger.join();
  EXPECT_EQ(result.status, StageStatus::cancelled);
  EXPECT_EQ(result.stages[1].status, StageStatus::cancelled);
  EXPECT_EQ(result.stages[2].status, StageStatus::skipped);
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / "cancel.name"));
}

TEST_F(Executor, GivesTheSameResultAtAnyThreadCount) {
  std::filesystem::create_directories(scratch.path() / "out");
  std::string first;
  for (int threads : {2, 3, 8}) {
    RunOptions options;
    options.threads = threads;
    const auto result = execute(plan("diamond"), options);
    ASSERT_EQ(result.status, StageStatus::ok) << result.error;
    const auto text = test::contents(scratch.path() / "out/diamond.name");
    if (first.empty()) first = text;
    EXPECT_EQ(text, first) << threads << " threads";
  }
}

}  // namespace
}  // namespace basinmesh
