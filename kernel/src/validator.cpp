#include <basinmesh/strings.hpp>
#include <basinmesh/validator.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <set>

namespace basinmesh {

const PlannedStage* Plan::find(std::string_view id) const {
  for (const auto& s : stages)
    if (s.id == id) return &s;
  return nullptr;
}

namespace {

// Scalar conversions that name what they expected.
std::optional<bool> parse_bool(const std::string& s) {
  if (s == "true" || s == "yes" || s == "on" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "no" || s == "off" || s == "False" || s == "FALSE") return false;
  return std::nullopt;
}

std::optional<std::int64_t> parse_int(const std::string& s) {
  std::int64_t v = 0;
  const char* first = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
  auto [end, ec] = std::from_chars(first, s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<double> parse_real(const std::string& s) {
  double v = 0;
  const char* first = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
  auto [end, ec] = std::from_chars(first, s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string describe_range(const ParamSpec& p) {
  const bool integral = p.type == ParamType::integer || p.type == ParamType::integer_list;
  const auto num = [&](double v) {
    return integral ? std::to_string(static_cast<std::int64_t>(v)) : format_value(ParamValue(v));
  };
  if (p.min && p.max) return "from " + num(*p.min) + " to " + num(*p.max);
  if (p.min) return "at least " + num(*p.min);
  return "at most " + num(*p.max);
}

ParamType element_type(ParamType t) {
  switch (t) {
    case ParamType::boolean_list:
      return ParamType::boolean;
    case ParamType::integer_list:
      return ParamType::integer;
    case ParamType::real_list:
      return ParamType::real;
    case ParamType::string_list:
      return ParamType::string;
    default:
      return t;
  }
}

struct Validator {
  const Workflow& wf;
  const Registry& registry;
  Diagnostics& diags;
  bool ok = true;

  void error(std::string code, const SourceLocation& where, std::string message, std::string hint = {}) {
    ok = false;
    diags.error(std::move(code), where, std::move(message), std::move(hint));
  }

  [[nodiscard]] std::filesystem::path base_for(const ParamBinding& b) const {
    return b.from_command_line ? std::filesystem::current_path() : wf.file.parent_path();
  }

  // One scalar against the parameter's element type, range and choices.
  std::optional<ParamValue> scalar(const ParamSpec& spec, const WorkflowStage& stage, const ParamBinding& b,
                                   const std::string& text, const SourceLocation& where) {
    const ParamType t = element_type(spec.type);
    const std::string what = "parameter '" + spec.name + "' of stage '" + stage.id + "'";
    const std::string expected = std::string(to_string(t));
    switch (t) {
      case ParamType::boolean:
        if (auto v = parse_bool(text)) return *v;
        error("bad-value", where, what + " expects a bool, found '" + text + "'", "true or false: " + spec.doc);
        return std::nullopt;
      case ParamType::integer: {
        auto v = parse_int(text);
        if (!v) {
          error("bad-value", where, what + " expects an int, found '" + text + "'", spec.doc);
          return std::nullopt;
        }
        if ((spec.min && static_cast<double>(*v) < *spec.min) || (spec.max && static_cast<double>(*v) > *spec.max)) {
          error("out-of-range", where, what + " is " + text + ", out of range",
                "it goes " + describe_range(spec) + ": " + spec.doc);
          return std::nullopt;
        }
        return *v;
      }
      case ParamType::real: {
        auto v = parse_real(text);
        if (!v) {
          error("bad-value", where, what + " expects a number, found '" + text + "'", spec.doc);
          return std::nullopt;
        }
        if ((spec.min && *v < *spec.min) || (spec.max && *v > *spec.max)) {
          error("out-of-range", where, what + " is " + text + ", out of range",
                "it goes " + describe_range(spec) + (spec.unit.empty() ? "" : " " + spec.unit) + ": " + spec.doc);
          return std::nullopt;
        }
        return *v;
      }
      case ParamType::path: {
        if (text.empty()) {
          error("bad-value", where, what + " expects a file path, found nothing", spec.doc);
          return std::nullopt;
        }
        // ${cwd}/ puts a shared workflow's outputs where it is run (workflows/ab-smoothing.yaml).
        const std::string cwd = "${cwd}/";
        std::filesystem::path p(text);
        if (text.rfind(cwd, 0) == 0)
          p = std::filesystem::current_path() / text.substr(cwd.size());
        else if (p.is_relative())
          p = base_for(b) / p;
        return p.lexically_normal().string();
      }
      default:
        if (!spec.choices.empty() && std::find(spec.choices.begin(), spec.choices.end(), text) == spec.choices.end()) {
          error("bad-choice", where, what + " cannot be '" + text + "'",
                did_you_mean(text, spec.choices, "choice") + " (one of: " + join(spec.choices, ", ") + ")");
          return std::nullopt;
        }
        (void)expected;
        return text;
    }
  }

  std::optional<ParamValue> convert(const ParamSpec& spec, const WorkflowStage& stage, const ParamBinding& b) {
    const auto& raw = b.value;
    if (raw.items.size() != raw.item_where.size()) return std::nullopt;  // shape errors already reported
    if (!is_list(spec.type)) {
      if (raw.is_list || raw.items.size() != 1) {
        error("bad-value", raw.where,
              "parameter '" + spec.name + "' of stage '" + stage.id + "' expects a " +
                  std::string(to_string(spec.type)) + ", found a list",
              spec.doc);
        return std::nullopt;
      }
      return scalar(spec, stage, b, raw.items[0], raw.item_where[0]);
    }
    if (raw.items.size() < spec.min_items || raw.items.size() > spec.max_items) {
      const std::string count = spec.min_items == spec.max_items ? std::to_string(spec.min_items)
                                : spec.max_items == SIZE_MAX
                                    ? "at least " + std::to_string(spec.min_items)
                                    : std::to_string(spec.min_items) + " to " + std::to_string(spec.max_items);
      error("bad-value", raw.where,
            "parameter '" + spec.name + "' of stage '" + stage.id + "' takes " + count + " values, found " +
                std::to_string(raw.items.size()),
            spec.doc);
      return std::nullopt;
    }
    std::vector<ParamValue> items;
    for (std::size_t i = 0; i < raw.items.size(); ++i) {
      auto v = scalar(spec, stage, b, raw.items[i], raw.item_where[i]);
      if (!v) return std::nullopt;
      items.push_back(std::move(*v));
    }
    switch (spec.type) {
      case ParamType::boolean_list: {
        std::vector<bool> out;
        for (auto& v : items) out.push_back(std::get<bool>(v));
        return out;
      }
      case ParamType::integer_list: {
        std::vector<std::int64_t> out;
        for (auto& v : items) out.push_back(std::get<std::int64_t>(v));
        return out;
      }
      case ParamType::real_list: {
        std::vector<double> out;
        for (auto& v : items) out.push_back(std::get<double>(v));
        return out;
      }
      default: {
        std::vector<std::string> out;
        for (auto& v : items) out.push_back(std::get<std::string>(v));
        return out;
      }
    }
  }

  Params params(const WorkflowStage& stage, const StageDescriptor& d, std::map<std::string, SourceLocation>& where) {
    Params out;
    std::vector<std::string> names;
    for (const auto& p : d.params()) names.push_back(p.name);
    std::set<std::string> seen;
    for (const auto& b : stage.params) {
      const ParamSpec* spec = d.param(b.name);
      if (!spec) {
        error("unknown-param", b.where, "stage '" + stage.id + "' (" + d.id() + ") has no parameter '" + b.name + "'",
              did_you_mean(b.name, names, "parameter"));
        continue;
      }
      if (!seen.insert(b.name).second) {
        error("duplicate-param", b.where, "parameter '" + b.name + "' of stage '" + stage.id + "' is given twice");
        continue;
      }
      where[b.name] = b.where;
      if (auto v = convert(*spec, stage, b)) out.set(b.name, std::move(*v));
    }
    for (const auto& p : d.params()) {
      if (seen.count(p.name)) continue;
      if (p.default_value) {
        out.set(p.name, *p.default_value);
      } else {
        error("missing-param", stage.where,
              "stage '" + stage.id + "' (" + d.id() + ") needs parameter '" + p.name + "' (" +
                  std::string(to_string(p.type)) + ")",
              p.name + ": " + p.doc);
      }
    }
    return out;
  }

  // Producers of a type, as "stage.port", for hints on missing inputs.
  std::vector<std::string> producers_of(const std::string& type_name, const std::string& consumer) const {
    std::vector<std::string> out;
    for (const auto& s : wf.stages)
      if (const auto* e = registry.find(s.type); e && s.id != consumer)
        for (const auto& o : e->descriptor.outputs())
          if (o.type_name == type_name) out.push_back(s.id + "." + o.name);
    return out;
  }

  void inputs(const WorkflowStage& stage, const StageDescriptor& d, PlannedStage& planned,
              const std::map<std::string, std::size_t>& index) {
    std::vector<std::string> port_names;
    for (const auto& p : d.inputs()) port_names.push_back(p.name);
    std::vector<std::string> stage_ids;
    for (const auto& s : wf.stages) stage_ids.push_back(s.id);
    std::set<std::string> bound;
    bool misspelt = false;
    for (const auto& b : stage.inputs) {
      const PortSpec* port = d.input(b.port);
      if (!port) {
        misspelt = true;
        error("unknown-port", b.where, "stage '" + stage.id + "' (" + d.id() + ") has no input port '" + b.port + "'",
              d.inputs().empty() ? d.id() + " takes no inputs" : did_you_mean(b.port, port_names, "input port"));
        continue;
      }
      bound.insert(b.port);
      if (b.refs.size() > 1 && !port->list) {
        error("not-a-list", b.where,
              "input '" + b.port + "' of stage '" + stage.id + "' takes one producer, found " +
                  std::to_string(b.refs.size()),
              "only list ports take several producers");
      }
      PlannedInput in{b.port, {}};
      for (const auto& ref : b.refs) {
        auto it = index.find(ref.stage);
        if (it == index.end()) {
          error("unknown-stage", ref.where,
                "input '" + b.port + "' of stage '" + stage.id + "' names no stage '" + ref.stage + "'",
                did_you_mean(ref.stage, stage_ids, "stage"));
          continue;
        }
        const WorkflowStage& producer = wf.stages[it->second];
        const auto* pe = registry.find(producer.type);
        if (!pe) continue;  // its unknown type is reported on its own line
        const PortSpec* out = pe->descriptor.output(ref.port);
        if (!out) {
          std::vector<std::string> outs;
          for (const auto& o : pe->descriptor.outputs()) outs.push_back(o.name);
          error("unknown-port", ref.where,
                "stage '" + ref.stage + "' (" + producer.type + ") has no output '" + ref.port + "'",
                outs.empty() ? producer.type + " has no outputs" : did_you_mean(ref.port, outs, "output port"));
          continue;
        }
        if (out->type_name != port->type_name) {
          std::string hint = "expected " + port->type_name + ", found " + out->type_name;
          auto candidates = producers_of(port->type_name, stage.id);
          if (!candidates.empty()) hint += "; producers of " + port->type_name + ": " + join(candidates, ", ");
          error("type-mismatch", ref.where,
                "input '" + b.port + "' of stage '" + stage.id + "' takes " + port->type_name + ", but '" + ref.stage +
                    "." + ref.port + "' gives " + out->type_name,
                hint);
          continue;
        }
        in.sources.push_back({it->second, ref.port});
      }
      planned.inputs.push_back(std::move(in));
    }
    for (const auto& p : d.inputs()) {
      if (p.optional || bound.count(p.name) || misspelt) continue;  // a misspelt port already has its hint
      auto candidates = producers_of(p.type_name, stage.id);
      std::string hint = p.name + ": " + p.doc;
      if (!candidates.empty()) hint += " (e.g. in: { " + p.name + ": " + candidates.front() + " })";
      error("missing-input", stage.where,
            "input '" + p.name + "' of stage '" + stage.id + "' (" + d.id() + ") is not connected", hint);
    }
  }

  // Finds a cycle among the stages and reports its whole path.
  void cycles(const Plan& plan) {
    const std::size_t n = plan.stages.size();
    std::vector<int> color(n, 0);  // 0 white, 1 on the stack, 2 done
    std::vector<std::size_t> stack;
    std::function<bool(std::size_t)> visit = [&](std::size_t v) {
      color[v] = 1;
      stack.push_back(v);
      for (const auto& in : plan.stages[v].inputs)
        for (const auto& src : in.sources) {
          if (color[src.producer] == 1) {
            auto from = std::find(stack.begin(), stack.end(), src.producer);
            std::string path;
            for (auto it = from; it != stack.end(); ++it) path += plan.stages[*it].id + " <- ";
            path += plan.stages[src.producer].id;
            error("cycle", wf.stages[src.producer].where, "the workflow has a cycle: " + path,
                  "each arrow reads 'takes its input from'; a workflow must be a directed acyclic graph");
            return true;
          }
          if (color[src.producer] == 0 && visit(src.producer)) return true;
        }
      stack.pop_back();
      color[v] = 2;
      return false;
    };
    for (std::size_t v = 0; v < n; ++v)
      if (color[v] == 0 && visit(v)) return;
  }

  void configure(PlannedStage& planned, const WorkflowStage& stage,
                 const std::map<std::string, SourceLocation>& where) {
    struct Context final : ConfigureContext {
      Validator& v;
      const WorkflowStage& stage;
      const std::map<std::string, SourceLocation>& where;
      Context(Validator& validator, const WorkflowStage& s, const std::map<std::string, SourceLocation>& w)
          : v(validator), stage(s), where(w) {}
      void error(std::string_view param, std::string message, std::string hint) override {
        auto it = where.find(std::string(param));
        v.error("bad-param", it != where.end() ? it->second : stage.where,
                "stage '" + stage.id + "', parameter '" + std::string(param) + "': " + message, std::move(hint));
      }
    } ctx(*this, stage, where);
    try {
      planned.stage = registry.create(planned.type);
      planned.stage->configure(planned.params, ctx);
    } catch (const std::exception& e) {
      error("configure-failed", stage.where,
            "stage '" + stage.id + "' (" + planned.type + ") failed to configure: " + e.what());
    }
  }

  std::optional<Plan> run() {
    Plan plan;
    plan.name = wf.name;
    plan.file = wf.file;
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < wf.stages.size(); ++i) index[wf.stages[i].id] = i;
    const auto ids = registry.ids();
    std::vector<std::map<std::string, SourceLocation>> where(wf.stages.size());
    for (std::size_t i = 0; i < wf.stages.size(); ++i) {
      const auto& s = wf.stages[i];
      PlannedStage planned;
      planned.id = s.id;
      planned.type = s.type;
      planned.entry = registry.find(s.type);
      if (!planned.entry && !s.type.empty())
        error("unknown-type", s.type_where, "no stage type '" + s.type + "'",
              did_you_mean(s.type, ids, "stage type") + " (basinmesh plugins lists them all)");
      if (planned.entry) {
        planned.params = params(s, planned.entry->descriptor, where[i]);
        inputs(s, planned.entry->descriptor, planned, index);
      }
      plan.stages.push_back(std::move(planned));
    }
    cycles(plan);
    if (!ok) return std::nullopt;
    for (std::size_t i = 0; i < plan.stages.size(); ++i) configure(plan.stages[i], wf.stages[i], where[i]);
    if (!ok) return std::nullopt;
    return plan;
  }
};

}  // namespace

std::optional<Plan> validate(const Workflow& workflow, const Registry& registry, Diagnostics& diagnostics) {
  if (!workflow.syntax_ok) return std::nullopt;
  // After shape errors from parsing, what was parsed is still checked, so every problem shows at once.
  Validator v{workflow, registry, diagnostics, !diagnostics.has_errors()};
  return v.run();
}

}  // namespace basinmesh
