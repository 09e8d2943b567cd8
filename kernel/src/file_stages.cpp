#include <basinmesh/file_stages.hpp>

namespace basinmesh {
namespace {
// A descriptor with its doc, the `path` parameter and the file format.
StageDescriptor file_stage(std::string id, std::string summary, std::string doc, std::string path_doc,
                           FormatSpec format) {
  StageDescriptor d(std::move(id), std::move(summary));
  d.describe(std::move(doc)).path_param("path", std::move(path_doc)).file_format(std::move(format));
  return d;
}
}  // namespace

std::string FileStage::shown_path(const std::filesystem::path& path) const { return path.string(); }

FileReader::~FileReader() = default;

StageDescriptor FileReader::descriptor(std::string id, std::string summary, std::string doc, const std::string& file,
                                       FormatSpec format, const std::string& note) {
  return file_stage(std::move(id), std::move(summary), std::move(doc),
                    file + " to read" + (note.empty() ? "" : " (" + note + ")"), std::move(format));
}

void FileReader::run(RunContext& ctx) {
  const auto path = ctx.params().path("path");
  ctx.check_cancelled();
  const auto summary = read(ctx, path);
  ctx.check_cancelled();
  ctx.info("read " + shown_path(path) + ": " + summary);
  ctx.progress(1.0);
}

FileWriter::~FileWriter() = default;

StageDescriptor FileWriter::descriptor(std::string id, std::string summary, std::string doc, const std::string& file,
                                       FormatSpec format) {
  return file_stage(std::move(id), std::move(summary), std::move(doc),
                    file + " to write (replaced whole, never left half-written)", std::move(format));
}

void FileWriter::run(RunContext& ctx) {
  const auto path = ctx.params().path("path");
  ctx.check_cancelled();
  const auto summary = write(ctx, path);
  ctx.progress(1.0);
  ctx.info("wrote " + shown_path(path) + ": " + summary);
}

}  // namespace basinmesh
