#pragma once
// GoogleTest fixtures for the stage tests: a Session, and a temporary folder per test in which the
// workflows run (their relative paths resolve against dir_).
#include "run_workflow.hpp"
#include "temp_dir_test.hpp"

#include <basinmesh/plugin_loader.hpp>
#include <basinmesh/session.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace basinmesh::test {

// A Session on the shipped plugins.
class WorkflowTest : public TempDirTest {
 protected:
  explicit WorkflowTest(const std::vector<std::filesystem::path>& plugin_folders = {default_plugin_dir()})
      : session(plugin_folders) {}

  RunResult run(const std::string& yaml) { return run_workflow_text(session, yaml, dir_); }

  // The descriptor of stage `type`; throws, failing the test, when the session has no such stage.
  [[nodiscard]] const StageDescriptor& descriptor_of(std::string_view type) const {
    const auto* entry = session.registry().find(type);
    if (entry == nullptr) throw std::runtime_error("no stage " + std::string(type) + " in the session");
    return entry->descriptor;
  }

  Session session;
};

// A Session on the shipped plugins and the test plugins of tests/plugins/testing (testing.mesh, ...).
class WorkflowWithTestingPluginsTest : public WorkflowTest {
 protected:
  WorkflowWithTestingPluginsTest()
      : WorkflowTest({default_plugin_dir(), std::filesystem::path(BASINMESH_TEST_PLUGIN_DIR) / "testing"}) {}
};

}  // namespace basinmesh::test
