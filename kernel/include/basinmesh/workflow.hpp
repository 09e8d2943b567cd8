#pragma once
// A workflow as written: YAML parsed into stages with their source locations,
// before anything is checked against the registry (see validator.hpp).
//
//   basinmesh: 1
//   name: demo
//   stages:
//     read:  { type: sources.synthetic, params: { faults: 1 } }
//     write: { type: writers.vtp, in: { model: read.model }, params: { path: out/demo.vtp } }
//
// Relative paths in the file resolve against the file's folder, those given on the command line
// against the working folder; a path written ${cwd}/out.vtu always against the working folder.
#include <basinmesh/diagnostic.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace basinmesh {

inline constexpr int kWorkflowSchemaVersion = 1;

// A parameter value as written: a scalar, or a list of scalars.
struct RawValue {
  bool is_list = false;
  std::vector<std::string> items;  // one item for a scalar
  std::vector<SourceLocation> item_where;
  SourceLocation where;
};

struct InputRef {
  std::string stage, port;  // "read.model" -> read, model
  SourceLocation where;
};

struct InputBinding {
  std::string port;
  SourceLocation where;  // of the port key
  bool is_list = false;  // written as a YAML sequence
  std::vector<InputRef> refs;
};

struct ParamBinding {
  std::string name;
  SourceLocation where;  // of the parameter key
  RawValue value;
  bool from_command_line = false;  // paths then resolve against the working folder
};

struct WorkflowStage {
  std::string id;
  SourceLocation where;
  std::string type;
  SourceLocation type_where;
  std::vector<ParamBinding> params;
  std::vector<InputBinding> inputs;
};

// One parameter tried with several values: `vary: { smooth.weights: [uniform, cotangent] }` in the
// file or `--vary smooth.weights=uniform,cotangent`; expand_variations() (workflow_edits.hpp) turns it
// into one branch per value.
struct Variation {
  std::string stage, param;
  SourceLocation where;
  std::vector<RawValue> values;  // one per variant
  bool from_command_line = false;
};

struct BASINMESH_API Workflow {
  std::filesystem::path file;  // absolute; relative paths resolve against its folder
  std::string display_name;    // as the user named it, for diagnostics
  std::string name;
  std::vector<WorkflowStage> stages;  // in file order
  std::vector<Variation> variations;  // the file's, then the command line's
  bool syntax_ok = true;              // false: the YAML did not parse, nothing further is checked

  [[nodiscard]] WorkflowStage* find(const std::string& id);
  [[nodiscard]] const WorkflowStage* find(const std::string& id) const;
};

// Parses a workflow file; problems go to `diagnostics` (syntax, schema version, shape).
BASINMESH_API Workflow parse_workflow(const std::filesystem::path& file, Diagnostics& diagnostics);
// The same from text; `display_name` names it in diagnostics, `file` anchors relative paths.
BASINMESH_API Workflow parse_workflow_text(const std::string& text, const std::filesystem::path& file,
                                           const std::string& display_name, Diagnostics& diagnostics);

// A command-line override `stage.param=value` (the value is YAML: 3, cotangent, [200, 150]).
// Applied to the workflow like the file's own parameters, and validated the same way.
BASINMESH_API void apply_override(Workflow& workflow, const std::string& assignment, int index,
                                  Diagnostics& diagnostics);

// A command-line variation `stage.param=a,b,c` (each value YAML: --vary grid.cells=[50,50],[100,100]).
BASINMESH_API void add_variation(Workflow& workflow, const std::string& assignment, int index,
                                 Diagnostics& diagnostics);

}  // namespace basinmesh
