#include <basinmesh/workflow_edits.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <set>

namespace basinmesh {
namespace {

std::vector<std::string> stage_ids(const Workflow& workflow) {
  std::vector<std::string> ids;
  for (const auto& s : workflow.stages) ids.push_back(s.id);
  return ids;
}

// out/mesh.vtu -> out/mesh.uniform.vtu: variants never write the same file.
std::string with_label(const std::string& path, const std::string& label) {
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "." + label + p.extension().string())).string();
}

// The stage and everything that reads it, transitively, through single-producer ports.
std::set<std::string> downstream_of(const Workflow& workflow, const std::string& id) {
  std::set<std::string> members{id};
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& s : workflow.stages) {
      if (members.count(s.id)) continue;
      for (const auto& b : s.inputs)
        if (!b.is_list &&
            std::any_of(b.refs.begin(), b.refs.end(), [&](const InputRef& r) { return members.count(r.stage) != 0; })) {
          members.insert(s.id);
          grew = true;
          break;
        }
    }
  }
  return members;
}

// One branch's copy of `stage`: its references into the branch renamed, its paths labelled.
WorkflowStage clone_for(const WorkflowStage& stage, const std::string& label, const std::set<std::string>& members,
                        const Registry& registry) {
  WorkflowStage copy = stage;
  copy.id = stage.id + "@" + label;
  for (auto& b : copy.inputs)
    for (auto& r : b.refs)
      if (members.count(r.stage)) r.stage += "@" + label;
  const auto* entry = registry.find(stage.type);
  if (!entry) return copy;  // validation reports the unknown type
  // A reader's path is read, and every branch may read the same file; other stages' paths are written.
  const std::string_view kind = entry->descriptor.kind();
  if (kind == "readers" || kind == "sources") return copy;
  for (const auto& spec : entry->descriptor.params()) {
    if (spec.type != ParamType::path) continue;
    auto bound = std::find_if(copy.params.begin(), copy.params.end(),
                              [&](const ParamBinding& p) { return p.name == spec.name; });
    if (bound != copy.params.end()) {
      for (auto& item : bound->value.items)
        if (!item.empty()) item = with_label(item, label);
    } else if (spec.default_value && !std::get<std::string>(*spec.default_value).empty()) {
      // A default path is relative to the working folder, as a command-line path is.
      RawValue value;
      value.items.push_back(with_label(std::get<std::string>(*spec.default_value), label));
      value.item_where.push_back(stage.where);
      value.where = stage.where;
      copy.params.push_back({spec.name, stage.where, std::move(value), true});
    }
  }
  return copy;
}

// Varies one stage: `variation.stage` is its id here (a clone's, for the second of two variations).
void expand(Workflow& workflow, Variation variation, const Registry& registry, Diagnostics& diagnostics) {
  const WorkflowStage* varied = workflow.find(variation.stage);
  const std::string what = "variation of " + variation.stage + "." + variation.param;
  if (const auto* entry = registry.find(varied->type); entry && !entry->descriptor.param(variation.param)) {
    std::vector<std::string> names;
    for (const auto& p : entry->descriptor.params()) names.push_back(p.name);
    diagnostics.error(
        "unknown-param", variation.where,
        "stage '" + variation.stage + "' (" + varied->type + ") has no parameter '" + variation.param + "' to vary",
        did_you_mean(variation.param, names, "parameter"));
    return;
  }
  if (variation.values.size() < 2) {
    diagnostics.error("bad-value", variation.where,
                      "a " + what + " needs two or more values, found " + std::to_string(variation.values.size()));
    return;
  }
  std::vector<std::string> labels;
  for (const auto& v : variation.values) {
    labels.push_back(variant_label(v));
    if (std::count(labels.begin(), labels.end(), labels.back()) > 1) {
      diagnostics.error("bad-value", v.where, "the " + what + " gives two variants the label '" + labels.back() + "'",
                        "every value must differ after labelling (" + variation.values.front().items.front() + ")");
      return;
    }
  }
  for (const auto& p : varied->params)
    if (p.name == variation.param && p.from_command_line) {
      diagnostics.error("conflict", p.where,
                        "--set " + variation.stage + "." + variation.param + " and a " + what + " cannot both apply",
                        "drop the --set, or the variation (" + variation.where.file + ":" +
                            std::to_string(variation.where.line) + ")");
      return;
    }
  const auto members = downstream_of(workflow, variation.stage);
  std::vector<WorkflowStage> stages;
  for (const auto& s : workflow.stages) {
    if (!members.count(s.id)) {
      WorkflowStage gatherer = s;  // list ports that read a branch read every variant of it
      for (auto& b : gatherer.inputs) {
        if (!b.is_list) continue;
        std::vector<InputRef> refs;
        for (const auto& r : b.refs) {
          if (!members.count(r.stage)) {
            refs.push_back(r);
            continue;
          }
          for (const auto& label : labels) refs.push_back({r.stage + "@" + label, r.port, r.where});
        }
        b.refs = std::move(refs);
      }
      stages.push_back(std::move(gatherer));
      continue;
    }
    for (std::size_t k = 0; k < labels.size(); ++k) {
      WorkflowStage copy = clone_for(s, labels[k], members, registry);
      if (s.id == variation.stage) {
        std::erase_if(copy.params, [&](const ParamBinding& p) { return p.name == variation.param; });
        copy.params.push_back({variation.param, variation.where, variation.values[k], variation.from_command_line});
      }
      stages.push_back(std::move(copy));
    }
  }
  for (const auto& s : stages)
    if (std::count_if(stages.begin(), stages.end(), [&](const WorkflowStage& t) { return t.id == s.id; }) > 1) {
      diagnostics.error("duplicate-stage", variation.where,
                        "the " + what + " makes a stage '" + s.id + "', which the workflow already has");
      return;
    }
  workflow.stages = std::move(stages);
}

}  // namespace

std::string variant_label(const RawValue& value) {
  std::string label;
  for (const auto& item : value.items) label += (label.empty() ? "" : "x") + item;
  for (char& c : label)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  return label.empty() ? "_" : label;
}

void skip_stage(Workflow& workflow, const Registry& registry, const std::string& id, int index,
                Diagnostics& diagnostics) {
  const SourceLocation at{"--skip", index, 1};
  const auto skipped =
      std::find_if(workflow.stages.begin(), workflow.stages.end(), [&](const WorkflowStage& s) { return s.id == id; });
  if (skipped == workflow.stages.end()) {
    diagnostics.error("unknown-stage", at, "--skip names no stage '" + id + "' of this workflow",
                      did_you_mean(id, stage_ids(workflow), "stage"));
    return;
  }
  const auto* entry = registry.find(skipped->type);
  if (!entry) {
    diagnostics.error("unknown-type", at,
                      "cannot skip stage '" + id + "': its type '" + skipped->type +
                          "' is not known (basinmesh plugins lists the types)");
    return;
  }
  const StageDescriptor& d = entry->descriptor;
  // What stands in for each output: the producers of the stage's input of the same data type.
  std::map<std::string, std::vector<InputRef>> stand_in;
  for (const auto& out : d.outputs())
    for (const auto& in : d.inputs())
      for (const auto& b : skipped->inputs)
        if (in.type_name == out.type_name && b.port == in.name && !stand_in.count(out.name))
          stand_in[out.name] = b.refs;
  for (const auto& s : workflow.stages)
    for (const auto& b : s.inputs)
      for (const auto& r : b.refs)
        if (r.stage == id && !stand_in.count(r.port)) {
          const PortSpec* out = d.output(r.port);
          diagnostics.error("cannot-skip", at,
                            "cannot skip stage '" + id + "' (" + d.id() + "): stage '" + s.id + "' reads its output '" +
                                r.port + "'" + (out ? " (" + out->type_name + ")" : std::string()) +
                                ", and no connected input of that type can pass through",
                            "--skip works for stages whose input and output carry the same data, e.g. smoothers");
          return;
        }
  workflow.stages.erase(skipped);
  for (auto& s : workflow.stages)
    for (auto& b : s.inputs) {
      std::vector<InputRef> refs;
      for (const auto& r : b.refs) {
        if (r.stage != id) {
          refs.push_back(r);
          continue;
        }
        for (const auto& passed : stand_in.at(r.port)) refs.push_back({passed.stage, passed.port, r.where});
      }
      b.refs = std::move(refs);
    }
}

void expand_variations(Workflow& workflow, const Registry& registry, Diagnostics& diagnostics) {
  const auto variations = std::move(workflow.variations);
  workflow.variations.clear();
  for (const auto& v : variations) {
    // A stage an earlier variation cloned is varied in every branch: the variants multiply.
    std::vector<std::string> targets;
    for (const auto& s : workflow.stages)
      if (s.id == v.stage || s.id.substr(0, s.id.find('@')) == v.stage) targets.push_back(s.id);
    if (targets.empty()) {
      diagnostics.error("unknown-stage", v.where,
                        "a variation of " + v.stage + "." + v.param + " names no stage '" + v.stage + "'",
                        did_you_mean(v.stage, stage_ids(workflow), "stage"));
      continue;
    }
    for (const auto& id : targets) {
      Variation one = v;
      one.stage = id;
      expand(workflow, std::move(one), registry, diagnostics);
    }
  }
}

}  // namespace basinmesh
