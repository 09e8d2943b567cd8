#include <basinmesh/workflow.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

namespace basinmesh {

WorkflowStage* Workflow::find(const std::string& id) {
  for (auto& s : stages)
    if (s.id == id) return &s;
  return nullptr;
}

const WorkflowStage* Workflow::find(const std::string& id) const {
  return const_cast<Workflow*>(this)->find(id);  // NOLINT: same lookup, const view
}

namespace {

struct Parser {
  const std::string& file;
  Diagnostics& diags;

  [[nodiscard]] SourceLocation at(const YAML::Node& node) const {
    const auto mark = node.Mark();
    if (mark.line < 0) return {file, 0, 0};
    return {file, mark.line + 1, mark.column + 1};
  }

  static std::string kind_of(const YAML::Node& node) {
    switch (node.Type()) {
      case YAML::NodeType::Map:
        return "a mapping";
      case YAML::NodeType::Sequence:
        return "a list";
      case YAML::NodeType::Scalar:
        return "'" + node.Scalar() + "'";
      default:
        return "nothing";
    }
  }

  bool scalar_value(const YAML::Node& node, RawValue& out) {
    if (node.IsScalar()) {
      out.items.push_back(node.Scalar());
      out.item_where.push_back(at(node));
      return true;
    }
    diags.error("bad-value", at(node), "expected a value, found " + kind_of(node),
                "a parameter is a scalar (3, 0.25, cotangent) or a list of scalars ([120, 80])");
    return false;
  }

  RawValue value(const YAML::Node& node) {
    RawValue out;
    out.where = at(node);
    if (node.IsSequence()) {
      out.is_list = true;
      for (const auto& item : node) scalar_value(item, out);
    } else {
      scalar_value(node, out);
    }
    return out;
  }

  void inputs(const YAML::Node& node, WorkflowStage& stage) {
    if (!node.IsMap()) {
      diags.error("bad-shape", at(node), "'in' of stage '" + stage.id + "' must map ports to producers",
                  "in: { model: read.model }");
      return;
    }
    for (const auto& kv : node) {
      InputBinding binding;
      binding.port = kv.first.Scalar();
      binding.where = at(kv.first);
      const auto add_ref = [&](const YAML::Node& ref) {
        if (!ref.IsScalar()) {
          diags.error("bad-reference", at(ref), "expected a producer 'stage.port', found " + kind_of(ref));
          return;
        }
        const std::string& text = ref.Scalar();
        const auto dot = text.find('.');
        if (dot == std::string::npos || dot == 0 || dot + 1 == text.size()) {
          diags.error("bad-reference", at(ref), "expected a producer 'stage.port', found '" + text + "'",
                      "name the stage and its output port, e.g. read.model");
          return;
        }
        binding.refs.push_back({text.substr(0, dot), text.substr(dot + 1), at(ref)});
      };
      if (kv.second.IsSequence()) {
        binding.is_list = true;
        for (const auto& ref : kv.second) add_ref(ref);
      } else {
        add_ref(kv.second);
      }
      stage.inputs.push_back(std::move(binding));
    }
  }

  void stage(const YAML::Node& key, const YAML::Node& node, Workflow& wf) {
    WorkflowStage s;
    s.id = key.Scalar();
    s.where = at(key);
    if (!node.IsMap()) {
      diags.error("bad-shape", at(node), "stage '" + s.id + "' must be a mapping with a 'type'",
                  "read: { type: sources.synthetic }");
      return;
    }
    static const std::vector<std::string> keys{"type", "params", "in", "doc"};
    for (const auto& kv : node) {
      const std::string k = kv.first.Scalar();
      if (k == "type") {
        s.type = kv.second.IsScalar() ? kv.second.Scalar() : "";
        s.type_where = at(kv.second);
      } else if (k == "params") {
        if (!kv.second.IsMap()) {
          diags.error("bad-shape", at(kv.second), "'params' of stage '" + s.id + "' must be a mapping");
          continue;
        }
        for (const auto& p : kv.second) s.params.push_back({p.first.Scalar(), at(p.first), value(p.second), false});
      } else if (k == "in") {
        inputs(kv.second, s);
      } else if (k != "doc") {
        diags.error("unknown-key", at(kv.first), "unknown key '" + k + "' in stage '" + s.id + "'",
                    did_you_mean(k, keys, "stage key"));
      }
    }
    if (s.type.empty()) {
      diags.error("missing-type", s.where, "stage '" + s.id + "' has no 'type'",
                  "every stage names its type, e.g. type: sources.synthetic (basinmesh plugins lists them)");
    }
    if (wf.find(s.id)) {
      diags.error("duplicate-stage", s.where, "stage '" + s.id + "' is defined twice");
      return;
    }
    wf.stages.push_back(std::move(s));
  }

  void document(const YAML::Node& root, Workflow& wf) {
    const SourceLocation top{file, 1, 1};
    if (!root.IsMap()) {
      diags.error("bad-shape", root.IsDefined() && !root.IsNull() ? at(root) : top,
                  "a workflow is a mapping with 'basinmesh', 'name' and 'stages'", "start the file with: basinmesh: 1");
      return;
    }
    const auto version = root["basinmesh"];
    if (!version) {
      diags.error("schema-version", top, "missing schema version 'basinmesh'",
                  "start the file with: basinmesh: " + std::to_string(kWorkflowSchemaVersion));
    } else if (!version.IsScalar() || version.Scalar() != std::to_string(kWorkflowSchemaVersion)) {
      diags.error("schema-version", at(version), "unsupported workflow schema version " + kind_of(version),
                  "this basinmesh reads version " + std::to_string(kWorkflowSchemaVersion));
    }
    static const std::vector<std::string> keys{"basinmesh", "name", "doc", "stages", "vary"};
    for (const auto& kv : root) {
      const std::string k = kv.first.Scalar();
      if (std::find(keys.begin(), keys.end(), k) == keys.end())
        diags.error("unknown-key", at(kv.first), "unknown top-level key '" + k + "'",
                    did_you_mean(k, keys, "top-level key"));
    }
    if (auto name = root["name"]; name && name.IsScalar()) wf.name = name.Scalar();
    const auto stages = root["stages"];
    if (!stages || !stages.IsMap()) {
      diags.error("bad-shape", stages ? at(stages) : top, "a workflow needs 'stages', a mapping of stage ids",
                  "stages:\n    read: { type: sources.synthetic }");
      return;
    }
    if (stages.size() == 0) diags.error("bad-shape", at(stages), "the workflow has no stages");
    for (const auto& kv : stages) stage(kv.first, kv.second, wf);
    if (const auto vary = root["vary"]) variations(vary, wf);
  }

  // vary: { smooth.weights: [uniform, cotangent, mean_value] }
  void variations(const YAML::Node& node, Workflow& wf) {
    const std::string example = "vary: { smooth.weights: [uniform, cotangent] }";
    if (!node.IsMap()) {
      diags.error("bad-shape", at(node), "'vary' must map stage.param to a list of values", example);
      return;
    }
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      const auto dot = key.find('.');
      if (dot == std::string::npos || dot == 0 || dot + 1 == key.size()) {
        diags.error("bad-shape", at(kv.first), "expected stage.param, found '" + key + "'", example);
        continue;
      }
      if (!kv.second.IsSequence()) {
        diags.error("bad-shape", at(kv.second),
                    "the values of '" + key + "' must be a list, found " + kind_of(kv.second), example);
        continue;
      }
      Variation v{key.substr(0, dot), key.substr(dot + 1), at(kv.first), {}, false};
      for (const auto& item : kv.second) v.values.push_back(value(item));
      wf.variations.push_back(std::move(v));
    }
  }
};

}  // namespace

Workflow parse_workflow_text(const std::string& text, const std::filesystem::path& file,
                             const std::string& display_name, Diagnostics& diagnostics) {
  Workflow wf;
  wf.file = file;
  wf.display_name = display_name;
  Parser parser{wf.display_name, diagnostics};
  try {
    parser.document(YAML::Load(text), wf);
  } catch (const YAML::Exception& e) {
    diagnostics.error("yaml-syntax", {wf.display_name, e.mark.line + 1, e.mark.column + 1}, e.msg,
                      "the file is not valid YAML at this point");
    wf.syntax_ok = false;
  }
  return wf;
}

Workflow parse_workflow(const std::filesystem::path& file, Diagnostics& diagnostics) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    Workflow wf;
    wf.display_name = file.string();
    diagnostics.error("no-file", {file.string(), 0, 0}, "cannot read the workflow file");
    return wf;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_workflow_text(text.str(), std::filesystem::absolute(file), file.string(), diagnostics);
}

namespace {

struct Assignment {
  std::string stage, param, value;
};

// `stage.param=value` of --set or --vary, checked for shape and for a stage of that id.
std::optional<Assignment> split_assignment(const Workflow& workflow, const std::string& assignment,
                                           const std::string& flag, const SourceLocation& at,
                                           Diagnostics& diagnostics) {
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq) {
    diagnostics.error(
        "bad-override", at, "expected stage.param=value, found '" + assignment + "'",
        flag == "--set" ? "e.g. --set grid.cells=[200,150]" : "e.g. --vary smooth.weights=uniform,cotangent");
    return std::nullopt;
  }
  Assignment a{assignment.substr(0, dot), assignment.substr(dot + 1, eq - dot - 1), assignment.substr(eq + 1)};
  if (!workflow.find(a.stage)) {
    std::vector<std::string> ids;
    for (const auto& s : workflow.stages) ids.push_back(s.id);
    diagnostics.error("unknown-stage", at, flag + " names no stage '" + a.stage + "' of this workflow",
                      did_you_mean(a.stage, ids, "stage"));
    return std::nullopt;
  }
  return a;
}

// A YAML node from the command line as a parameter value: a scalar or a list of scalars.
RawValue command_line_value(const YAML::Node& node, const std::string& text, const SourceLocation& at) {
  RawValue value;
  value.where = at;
  if (node.IsSequence()) {
    value.is_list = true;
    for (const auto& item : node) {
      value.items.push_back(item.IsScalar() ? item.Scalar() : "");
      value.item_where.push_back(at);
    }
  } else {
    value.items.push_back(node.IsScalar() ? node.Scalar() : text);
    value.item_where.push_back(at);
  }
  return value;
}

}  // namespace

void apply_override(Workflow& workflow, const std::string& assignment, int index, Diagnostics& diagnostics) {
  const SourceLocation at{"--set", index, 1};
  const auto a = split_assignment(workflow, assignment, "--set", at, diagnostics);
  if (!a) return;
  const SourceLocation value_at{"--set", index, static_cast<int>(assignment.find('=')) + 2};
  RawValue value;
  try {
    value = command_line_value(YAML::Load(a->value), a->value, value_at);
  } catch (const YAML::Exception& e) {
    diagnostics.error("yaml-syntax", value_at,
                      "the value of --set " + a->stage + "." + a->param + " is not valid YAML: " + e.msg);
    return;
  }
  WorkflowStage* stage = workflow.find(a->stage);
  for (auto& p : stage->params) {
    if (p.name == a->param) {
      p = {a->param, at, std::move(value), true};
      return;
    }
  }
  stage->params.push_back({a->param, at, std::move(value), true});
}

void add_variation(Workflow& workflow, const std::string& assignment, int index, Diagnostics& diagnostics) {
  const SourceLocation at{"--vary", index, 1};
  const auto a = split_assignment(workflow, assignment, "--vary", at, diagnostics);
  if (!a) return;
  const SourceLocation value_at{"--vary", index, static_cast<int>(assignment.find('=')) + 2};
  Variation variation{a->stage, a->param, at, {}, true};
  try {
    // a,b,c is the YAML list [a,b,c]; [50,50],[100,100] a list of lists.
    for (const auto& item : YAML::Load("[" + a->value + "]"))
      variation.values.push_back(command_line_value(item, a->value, value_at));
  } catch (const YAML::Exception& e) {
    diagnostics.error("yaml-syntax", value_at,
                      "the values of --vary " + a->stage + "." + a->param + " are not valid YAML: " + e.msg);
    return;
  }
  workflow.variations.push_back(std::move(variation));
}

}  // namespace basinmesh
