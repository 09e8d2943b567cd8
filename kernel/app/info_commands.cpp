// `plugins` and `describe`: what the loaded plugins offer, from their static
// descriptors (no stage is instantiated); `describe --markdown` writes the page
// docs/stages/<id>.md holds (scripts/stage_docs.sh).
#include "commands.hpp"
#include "options.hpp"

#include <basinmesh/diagnostic.hpp>
#include <basinmesh/json_writer.hpp>
#include <basinmesh/session.hpp>
#include <basinmesh/strings.hpp>

#include <iostream>

namespace basinmesh::cli {
namespace {

void write_param_spec(JsonWriter& w, const ParamSpec& p) {
  w.begin_object().key("name").value(p.name).key("type").value(to_string(p.type));
  w.key("required").value(p.required());
  if (p.default_value) w.key("default").value(format_value(*p.default_value));
  w.key("doc").value(p.doc).key("unit").value(p.unit);
  if (p.min) w.key("min").value(*p.min);
  if (p.max) w.key("max").value(*p.max);
  if (!p.choices.empty()) {
    w.key("choices").begin_array();
    for (const auto& c : p.choices) w.value(c);
    w.end_array();
  }
  if (is_list(p.type)) {
    w.key("min_items").value(p.min_items);
    if (p.max_items != SIZE_MAX) w.key("max_items").value(p.max_items);
  }
  w.end_object();
}

void write_ports(JsonWriter& w, const std::vector<PortSpec>& ports) {
  w.begin_array();
  for (const auto& p : ports)
    w.begin_object()
        .key("name")
        .value(p.name)
        .key("type")
        .value(p.type_name)
        .key("doc")
        .value(p.doc)
        .key("optional")
        .value(p.optional)
        .key("list")
        .value(p.list)
        .end_object();
  w.end_array();
}

void write_descriptor(JsonWriter& w, const Registry::Entry& e) {
  const auto& d = e.descriptor;
  w.begin_object().key("id").value(d.id()).key("kind").value(d.kind()).key("summary").value(d.summary());
  w.key("doc").value(d.doc());
  if (e.plugin) w.key("plugin").value(e.plugin->name).key("plugin_file").value(e.plugin->file);
  if (const auto* f = d.format()) {
    w.key("format").begin_object().key("name").value(f->name).key("extensions").begin_array();
    for (const auto& x : f->extensions) w.value(x);
    w.end_array().key("identify").value(f->identify != nullptr).end_object();
  }
  w.key("inputs");
  write_ports(w, d.inputs());
  w.key("outputs");
  write_ports(w, d.outputs());
  w.key("params").begin_array();
  for (const auto& p : d.params()) write_param_spec(w, p);
  w.end_array().end_object();
}

void print_skipped(const Session& session) {
  for (const auto& line : session.skipped()) std::cerr << "basinmesh: " << line << "\n";
}

std::string port_line(const PortSpec& p) {
  std::string flags;
  if (p.optional) flags += " (optional)";
  if (p.list) flags += " (list)";
  return "  " + p.name + "  " + p.type_name + flags + "\n      " + p.doc + "\n";
}

// A range bound as the parameter's type writes it.
std::string bound_text(const ParamSpec& p, double v) {
  const bool integral = p.type == ParamType::integer || p.type == ParamType::integer_list;
  return integral ? std::to_string(static_cast<std::int64_t>(v)) : format_value(v);
}

std::string param_line(const ParamSpec& p) {
  std::string line = "  " + p.name + "  " + std::string(to_string(p.type));
  line += p.default_value ? " = " + format_value(*p.default_value) : " (required)";
  if (!p.unit.empty()) line += " [" + p.unit + "]";
  if (p.min || p.max) {
    const auto bound = [&](double v) { return bound_text(p, v); };
    line += "  range ";
    line += p.min ? bound(*p.min) : std::string("-inf");
    line += " .. ";
    line += p.max ? bound(*p.max) : std::string("inf");
  }
  if (!p.choices.empty()) {
    line += "  one of:";
    for (const auto& c : p.choices) line += " " + c;
  }
  return line + "\n      " + p.doc + "\n";
}

// Markdown: text as written, with what Markdown would read as markup escaped ('<', '*', backslash);
// `code spans` stay as they are (a backtick opens one only when another one closes it).
std::string md_text(const std::string& text) {
  std::string out;
  bool code = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '`' && (code || text.find('`', i + 1) != std::string::npos)) code = !code;
    if (!code && c == '<')
      out += "&lt;";
    else if (!code && (c == '*' || c == '\\'))
      out += std::string("\\") + c;
    else
      out += c;
  }
  return out;
}

// In a table cell also '|' (GFM splits cells on it even inside a code span) and line breaks.
std::string md_cell(const std::string& text) {
  std::string out;
  for (const char c : md_text(text)) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string md_code(const std::string& text) { return text.empty() ? "(empty)" : "`" + text + "`"; }

std::string md_range(const ParamSpec& p) {
  std::string out;
  if (p.min || p.max) {
    const auto bound = [&](double v) { return bound_text(p, v); };
    if (p.min && p.max)
      out = bound(*p.min) + " .. " + bound(*p.max);
    else if (p.min)
      out = ">= " + bound(*p.min);
    else
      out = "<= " + bound(*p.max);
  }
  if (!p.choices.empty()) {
    out += (out.empty() ? "" : "; ") + std::string("one of ") + join(p.choices, ", ", md_code);
  }
  if (is_list(p.type) && (p.min_items > 0 || p.max_items != SIZE_MAX)) {
    std::string items;
    if (p.min_items == p.max_items)
      items = std::to_string(p.min_items) + (p.min_items == 1 ? " item" : " items");
    else if (p.max_items == SIZE_MAX)
      items = "at least " + std::to_string(p.min_items) + (p.min_items == 1 ? " item" : " items");
    else if (p.min_items == 0)
      items = "at most " + std::to_string(p.max_items) + " items";
    else
      items = std::to_string(p.min_items) + " to " + std::to_string(p.max_items) + " items";
    out += (out.empty() ? "" : "; ") + items;
  }
  return out;
}

std::string md_ports(const std::vector<PortSpec>& ports) {
  if (ports.empty()) return "None.\n";
  std::string out = "| port | type | doc |\n|---|---|---|\n";
  for (const auto& p : ports) {
    std::string type = md_code(p.type_name);
    if (p.optional) type += " (optional)";
    if (p.list) type += " (list: one or more producers)";
    out += "| " + md_code(p.name) + " | " + type + " | " + md_cell(p.doc) + " |\n";
  }
  return out;
}

// The stage's documentation as a Markdown page: what docs/stages/<id>.md holds.
std::string describe_markdown(const Registry::Entry& e) {
  const auto& d = e.descriptor;
  std::string out = "<!-- Generated by `basinmesh describe --markdown " + d.id() +
                    "`; run scripts/stage_docs.sh to regenerate, do not edit. -->\n";
  out += "# `" + d.id() + "`\n\n" + md_text(d.summary()) + "\n";
  if (!d.doc().empty()) out += "\n" + md_text(d.doc()) + "\n";
  if (e.plugin) out += "\nPlugin `" + e.plugin->name + "` " + e.plugin->version + ".\n";
  if (const auto* f = d.format()) {
    const auto extensions = join(f->extensions, ", ", md_code);
    out += "\nFile format: " + md_text(f->name) + (extensions.empty() ? "" : " (" + extensions + ")") +
           (f->identify ? "; a file is recognised by its first bytes" : "") + ".\n";
  }
  out += "\n## Inputs\n\n" + md_ports(d.inputs());
  out += "\n## Outputs\n\n" + md_ports(d.outputs());
  out += "\n## Parameters\n\n";
  if (d.params().empty()) return out + "None.\n";
  out += "| name | type | default | range / choices | unit | doc |\n|---|---|---|---|---|---|\n";
  for (const auto& p : d.params()) {
    const std::string default_text = p.default_value ? md_code(format_value(*p.default_value)) : "required";
    out += "| " + md_code(p.name) + " | " + std::string(to_string(p.type)) + " | " + default_text + " | " +
           md_cell(md_range(p)) + " | " + md_cell(p.unit) + " | " + md_cell(p.doc) + " |\n";
  }
  return out;
}

}  // namespace

int plugins_command(const Args& args) {
  po::options_description options("plugins options");
  options.add_options()("json", "machine-readable output");
  auto parsed = parse(args, "plugins", "[--json]", options, {});
  if (parsed.exit_code) return *parsed.exit_code;
  Session session;
  if (parsed.vars.count("json")) {
    JsonWriter w;
    w.begin_object().key("search_path").begin_array();
    for (const auto& p : plugin_search_path()) w.value(p.string());
    w.end_array().key("plugins").begin_array();
    for (const auto& p : session.plugins()) {
      w.begin_object().key("file").value(p.file.string()).key("loaded").value(p.loaded);
      if (p.loaded) {
        w.key("name").value(p.name).key("version").value(p.version).key("stages").begin_array();
        for (const auto& s : p.stages) w.value(s);
        w.end_array();
      } else {
        w.key("reason").value(p.reason);
      }
      w.end_object();
    }
    w.end_array().key("stages").begin_array();
    for (const auto* e : session.registry().entries()) write_descriptor(w, *e);
    w.end_array().end_object();
    std::cout << w.str() << "\n";
    return kOk;
  }
  print_skipped(session);
  for (const auto& p : session.plugins())
    if (p.loaded) std::cout << p.name << " " << p.version << "  " << p.file.string() << "\n";
  std::cout << "\n";
  for (const auto* e : session.registry().entries())
    std::cout << "  " << e->descriptor.id() << "  " << e->descriptor.summary() << "\n";
  return kOk;
}

int describe_command(const Args& args) {
  po::options_description options("describe options");
  options.add_options()("stage", po::value<std::string>()->required(), "stage type, e.g. sources.synthetic")(
      "json", "machine-readable output")("markdown", "the stage's documentation as a Markdown page");
  po::positional_options_description positional;
  positional.add("stage", 1);
  auto parsed = parse(args, "describe", "STAGE [--json | --markdown]", options, positional);
  if (parsed.exit_code) return *parsed.exit_code;
  if (parsed.vars.count("json") && parsed.vars.count("markdown")) {
    std::cerr << "basinmesh describe: --json and --markdown exclude each other\n";
    return kUsage;
  }
  Session session;
  print_skipped(session);
  const auto id = parsed.vars["stage"].as<std::string>();
  const auto* e = session.registry().find(id);
  if (!e) {
    std::cerr << "basinmesh describe: no stage type '" << id
              << "'\n  hint: " << did_you_mean(id, session.registry().ids(), "stage type") << "\n";
    return kUsage;
  }
  if (parsed.vars.count("json")) {
    JsonWriter w;
    write_descriptor(w, *e);
    std::cout << w.str() << "\n";
    return kOk;
  }
  if (parsed.vars.count("markdown")) {
    std::cout << describe_markdown(*e);
    return kOk;
  }
  const auto& d = e->descriptor;
  std::cout << d.id() << " - " << d.summary() << "\n";
  if (!d.doc().empty()) std::cout << "\n" << d.doc() << "\n";
  if (e->plugin)
    std::cout << "\nplugin: " << e->plugin->name << " " << e->plugin->version << " (" << e->plugin->file << ")\n";
  if (const auto* f = d.format()) {
    std::cout << "format: " << f->name << " (";
    for (std::size_t i = 0; i < f->extensions.size(); ++i) std::cout << (i ? " " : "") << f->extensions[i];
    std::cout << ")\n";
  }
  std::cout << "\ninputs:\n";
  if (d.inputs().empty()) std::cout << "  (none)\n";
  for (const auto& p : d.inputs()) std::cout << port_line(p);
  std::cout << "outputs:\n";
  if (d.outputs().empty()) std::cout << "  (none)\n";
  for (const auto& p : d.outputs()) std::cout << port_line(p);
  std::cout << "parameters:\n";
  if (d.params().empty()) std::cout << "  (none)\n";
  for (const auto& p : d.params()) std::cout << param_line(p);
  return kOk;
}

}  // namespace basinmesh::cli
