// `run`, `validate`, `convert` and `mesh`: everything that goes through a
// workflow, its validation and the executor.
#include "commands.hpp"
#include "console_progress.hpp"
#include "options.hpp"

#include <basinmesh/atomic_file.hpp>
#include <basinmesh/data/basin_model.hpp>
#include <basinmesh/data/volume_mesh.hpp>
#include <basinmesh/executor.hpp>
#include <basinmesh/json_writer.hpp>
#include <basinmesh/session.hpp>
#include <basinmesh/strings.hpp>
#include <basinmesh/validator.hpp>
#include <basinmesh/workflow_edits.hpp>

#include <boost/dll/runtime_symbol_info.hpp>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <fstream>
#include <iostream>
#include <thread>

namespace basinmesh::cli {
namespace {

std::atomic<bool> interrupted{false};

extern "C" void on_interrupt(int /*signal*/) {
  interrupted = true;
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process at once
}

void print_skipped(const Session& session) {
  for (const auto& line : session.skipped()) std::cerr << "basinmesh: " << line << "\n";
}

// --set, --vary and --skip, as given.
struct Edits {
  std::vector<std::string> sets, varies, skips;
};

std::vector<std::string> strings_of(const po::variables_map& vars, const char* name) {
  return vars.count(name) ? vars[name].as<std::vector<std::string>>() : std::vector<std::string>{};
}

Edits edits_of(const po::variables_map& vars) {
  return {strings_of(vars, "set"), strings_of(vars, "vary"), strings_of(vars, "skip")};
}

// Parameters set first, then variations declared, stages skipped, variations expanded: a
// skipped stage is never cloned, and a varied one may carry a --set of its own.
std::optional<Plan> load(const Session& session, const Workflow& wf_in, const Edits& edits, Diagnostics& diags) {
  Workflow wf = wf_in;
  for (std::size_t i = 0; i < edits.sets.size(); ++i) apply_override(wf, edits.sets[i], static_cast<int>(i) + 1, diags);
  for (std::size_t i = 0; i < edits.varies.size(); ++i)
    add_variation(wf, edits.varies[i], static_cast<int>(i) + 1, diags);
  for (std::size_t i = 0; i < edits.skips.size(); ++i)
    skip_stage(wf, session.registry(), edits.skips[i], static_cast<int>(i) + 1, diags);
  expand_variations(wf, session.registry(), diags);
  return validate(wf, session.registry(), diags);
}

int execute_plan(const Plan& plan, int threads, const std::string& report, bool quiet) {
  ConsoleProgress progress(quiet);
  RunOptions options;
  options.threads = threads > 0 ? threads : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  options.progress = &progress;
  options.cancel = &interrupted;
  std::signal(SIGINT, on_interrupt);
  const RunResult result = execute(plan, options);
  std::signal(SIGINT, SIG_DFL);
  if (!report.empty()) {
    AtomicFile::write(report, run_report_json(plan, result));
  }
  if (result.status == StageStatus::failed) {
    const auto* s = plan.find(result.failed_stage);
    std::cerr << "basinmesh: stage '" << result.failed_stage << "' (" << (s ? s->type : "?")
              << ") failed: " << result.error << "\n";
    return kRunFailed;
  }
  if (result.status == StageStatus::cancelled) {
    std::cerr << "basinmesh: interrupted; stages not finished wrote nothing\n";
    return kRunFailed;
  }
  if (!quiet) std::cerr << "basinmesh: done in " << result.wall_seconds << " s\n";
  return kOk;
}

std::filesystem::path workflows_dir() {
  // Installed: <prefix>/share/basinmesh/workflows; in the build tree: the source tree's workflows/.
  const auto exe = boost::dll::program_location();
  const auto installed = exe.parent_path().parent_path() / "share" / "basinmesh" / "workflows";
  if (std::filesystem::is_directory(installed)) return installed;
  return BASINMESH_SOURCE_WORKFLOWS_DIR;
}

std::string yaml_quote(const std::string& text) { return JsonWriter::quote(text); }  // JSON strings are YAML

po::options_description run_options(const std::string& title) {
  po::options_description options(title);
  options.add_options()("set", po::value<std::vector<std::string>>()->composing(),
                        "override a parameter: stage.param=value (repeatable)")(
      "vary", po::value<std::vector<std::string>>()->composing(),
      "run one branch per value: stage.param=a,b,c (repeatable; list ports gather the branches)")(
      "skip", po::value<std::vector<std::string>>()->composing(),
      "run without STAGE: its consumers read its input (same data type; repeatable)")(
      "threads", po::value<int>()->default_value(0), "stages run at once (0: one per core)")(
      "report", po::value<std::string>(), "write a JSON run report to FILE")("quiet,q", "print only problems");
  return options;
}

int run_parsed_workflow(const Workflow& wf, Diagnostics& diags, const po::variables_map& vars) {
  Session session;
  print_skipped(session);
  auto plan = load(session, wf, edits_of(vars), diags);
  std::cerr << diags.to_text();
  if (!plan) return kUsage;
  return execute_plan(*plan, vars["threads"].as<int>(), vars.count("report") ? vars["report"].as<std::string>() : "",
                      vars.count("quiet") != 0);
}

// The reader that recognises IN and has an output of type `type` (any output when empty): one that says
// "yes" wins over one that says "unknown" but knows the extension. Null, and said why, when none does.
const Registry::Entry* pick_reader(const Session& session, const std::filesystem::path& in, std::string_view type,
                                   const std::string& command) {
  std::string head(4096, '\0');
  {
    std::ifstream f(in, std::ios::binary);
    if (!f) {
      std::cerr << "basinmesh " << command << ": cannot read " << in.string() << "\n";
      return nullptr;
    }
    f.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(f.gcount()));
  }
  const std::string in_ext = lower_extension(in);
  const Registry::Entry* reader = nullptr;
  Identification best = Identification::no;
  for (const auto* e : session.registry().entries()) {
    const auto* f = e->descriptor.format();
    if (!f || !f->identify || e->descriptor.outputs().empty()) continue;
    const auto& outputs = e->descriptor.outputs();
    if (!type.empty() &&
        std::none_of(outputs.begin(), outputs.end(), [&](const PortSpec& o) { return o.type_name == type; }))
      continue;
    Identification id = f->identify(in, head);
    const bool known_ext = std::find(f->extensions.begin(), f->extensions.end(), in_ext) != f->extensions.end();
    if (id == Identification::unknown && !known_ext) id = Identification::no;
    if (id > best) {
      best = id;
      reader = e;
    }
  }
  if (!reader)
    std::cerr << "basinmesh " << command << ": no reader" << (type.empty() ? "" : " of a basin model") << " recognises "
              << in.string() << " (basinmesh plugins lists the readers)\n";
  return reader;
}

}  // namespace

int run_command(const Args& args) {
  auto options = run_options("run options");
  options.add_options()("workflow", po::value<std::string>()->required(), "the workflow file (YAML)");
  po::positional_options_description positional;
  positional.add("workflow", 1);
  auto parsed = parse(args, "run",
                      "WORKFLOW [--set stage.param=value]... [--vary stage.param=a,b]... [--skip STAGE]... [--threads "
                      "N] [--report FILE]",
                      options, positional);
  if (parsed.exit_code) return *parsed.exit_code;
  Diagnostics diags;
  const Workflow wf = parse_workflow(parsed.vars["workflow"].as<std::string>(), diags);
  return run_parsed_workflow(wf, diags, parsed.vars);
}

int validate_command(const Args& args) {
  po::options_description options("validate options");
  options.add_options()("workflow", po::value<std::string>()->required(), "the workflow file (YAML)")(
      "set", po::value<std::vector<std::string>>()->composing(), "override a parameter: stage.param=value")(
      "vary", po::value<std::vector<std::string>>()->composing(), "one branch per value: stage.param=a,b,c")(
      "skip", po::value<std::vector<std::string>>()->composing(), "without STAGE (its input passes through)")(
      "json", "machine-readable diagnostics");
  po::positional_options_description positional;
  positional.add("workflow", 1);
  auto parsed = parse(args, "validate", "WORKFLOW [--set stage.param=value]... [--vary ...] [--skip STAGE]... [--json]",
                      options, positional);
  if (parsed.exit_code) return *parsed.exit_code;
  Session session;
  print_skipped(session);
  Diagnostics diags;
  const auto file = parsed.vars["workflow"].as<std::string>();
  const Workflow wf = parse_workflow(file, diags);
  const auto plan = load(session, wf, edits_of(parsed.vars), diags);
  if (parsed.vars.count("json")) {
    std::cout << diags.to_json();
  } else {
    std::cerr << diags.to_text();
    if (plan) std::cout << file << ": valid, " << plan->stages.size() << " stages\n";
  }
  return plan ? kOk : kUsage;
}

// The writer of `ext` (lower case, with its dot) whose input takes `type_name`; `writable` gains every
// extension such writers take.
const Registry::Entry* writer_for(const Session& session, const std::string& type_name, const std::string& ext,
                                  std::vector<std::string>& writable) {
  const Registry::Entry* writer = nullptr;
  for (const auto* e : session.registry().entries()) {
    const auto* f = e->descriptor.format();
    if (!f || e->descriptor.kind() != "writers" || e->descriptor.inputs().empty() ||
        e->descriptor.inputs().front().type_name != type_name)
      continue;
    writable.insert(writable.end(), f->extensions.begin(), f->extensions.end());
    if (!writer && std::find(f->extensions.begin(), f->extensions.end(), ext) != f->extensions.end()) writer = e;
  }
  return writer;
}

int convert_command(const Args& args) {
  auto options = run_options("convert options");
  options.add_options()("in", po::value<std::string>()->required(), "input file")(
      "out", po::value<std::string>()->required(), "output file; its extension picks the writer");
  po::positional_options_description positional;
  positional.add("in", 1).add("out", 1);
  auto parsed = parse(args, "convert", "IN OUT", options, positional);
  if (parsed.exit_code) return *parsed.exit_code;
  const std::filesystem::path in = std::filesystem::absolute(parsed.vars["in"].as<std::string>());
  const std::filesystem::path out = std::filesystem::absolute(parsed.vars["out"].as<std::string>());
  Session session;
  print_skipped(session);
  const auto* reader = pick_reader(session, in, "", "convert");
  if (!reader) return kRunFailed;
  const std::string ext = lower_extension(out);
  // The writer of OUT's extension that takes one of the reader's outputs (GRDECL gives a mesh and a model).
  const Registry::Entry* writer = nullptr;
  const PortSpec* produced = nullptr;
  std::vector<std::string> writable;
  for (const auto& o : reader->descriptor.outputs())
    if (const auto* w = writer_for(session, o.type_name, ext, writable); w && !writer) {
      writer = w;
      produced = &o;
    }
  if (!writer) {
    const auto list = join(writable, ", ");
    std::cerr << "basinmesh convert: no writer takes what " << reader->descriptor.id() << " reads and writes '" << ext
              << "'" << (list.empty() ? std::string() : " (it can be written as: " + list + ")") << "\n";
    return kUsage;
  }
  const std::string text = "basinmesh: 1\nname: convert\nstages:\n  read: { type: " + reader->descriptor.id() +
                           ", params: { path: " + yaml_quote(in.string()) +
                           " } }\n  write: { type: " + writer->descriptor.id() + ", in: { " +
                           writer->descriptor.inputs().front().name + ": read." + produced->name +
                           " }, params: { path: " + yaml_quote(out.string()) + " } }\n";
  Diagnostics diags;
  const Workflow wf = parse_workflow_text(text, std::filesystem::current_path() / "convert.yaml", "convert", diags);
  auto plan = load(session, wf, edits_of(parsed.vars), diags);
  std::cerr << diags.to_text();
  if (!plan) return kUsage;
  return execute_plan(*plan, parsed.vars["threads"].as<int>(),
                      parsed.vars.count("report") ? parsed.vars["report"].as<std::string>() : "",
                      parsed.vars.count("quiet") != 0);
}

int mesh_command(const Args& args) {
  auto options = run_options("mesh options");
  options.add_options()("in", po::value<std::string>()->required(), "basin model file")(
      "out", po::value<std::string>()->required(), "volume mesh file");
  po::positional_options_description positional;
  positional.add("in", 1).add("out", 1);
  auto parsed = parse(args, "mesh", "IN OUT [--set stage.param=value]...", options, positional);
  if (parsed.exit_code) return *parsed.exit_code;
  const auto cgm = workflows_dir() / "cgm.yaml";
  if (!std::filesystem::exists(cgm)) {
    std::cerr << "basinmesh mesh: not available yet: the constrained-grid mesher (" << cgm.string()
              << ") is not part of this version\n";
    return kRunFailed;
  }
  Session session;
  print_skipped(session);
  // IN and OUT are command-line paths: they resolve against the working folder.
  const std::filesystem::path in = std::filesystem::absolute(parsed.vars["in"].as<std::string>());
  const auto* reader = pick_reader(session, in, BasinModel::kTypeName, "mesh");
  if (!reader) return kRunFailed;
  // OUT's extension picks the mesh writer (.vtu, .msh, .node, .grdecl, ...).
  std::vector<std::string> writable;
  const std::string ext = lower_extension(parsed.vars["out"].as<std::string>());
  const auto* writer = writer_for(session, std::string(VolumeMesh::kTypeName), ext, writable);
  if (!writer) {
    std::cerr << "basinmesh mesh: no writer of volume meshes writes '" << ext
              << "' (a mesh can be written as: " << join(writable, ", ") << ")\n";
    return kUsage;
  }
  Diagnostics diags;
  Workflow wf = parse_workflow(cgm, diags);
  if (auto* read = wf.find("read")) read->type = reader->descriptor.id();
  if (auto* write = wf.find("write")) {
    write->type = writer->descriptor.id();
    for (auto& input : write->inputs) input.port = writer->descriptor.inputs().front().name;
  }
  auto edits = edits_of(parsed.vars);
  edits.sets.insert(edits.sets.begin(), {"read.path=" + yaml_quote(in.string()),
                                         "write.path=" + yaml_quote(parsed.vars["out"].as<std::string>())});
  auto plan = load(session, wf, edits, diags);
  std::cerr << diags.to_text();
  if (!plan) return kUsage;
  return execute_plan(*plan, parsed.vars["threads"].as<int>(),
                      parsed.vars.count("report") ? parsed.vars["report"].as<std::string>() : "",
                      parsed.vars.count("quiet") != 0);
}

}  // namespace basinmesh::cli
