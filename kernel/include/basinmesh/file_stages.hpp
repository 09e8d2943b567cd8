#pragma once
// Bases of the readers.* and writers.* stages. A reader states its descriptor
// and read(); a writer its descriptor and write(). The base reads the `path`
// parameter, checks cancellation, reports progress and says "read PATH: ..."
// or "wrote PATH: ..." with the summary the stage returns.
#include <basinmesh/stage.hpp>

#include <filesystem>
#include <string>

namespace basinmesh {

class BASINMESH_API FileStage : public Stage {
 protected:
  // How the info line names the file (the path by default).
  [[nodiscard]] virtual std::string shown_path(const std::filesystem::path& path) const;
};

class BASINMESH_API FileReader : public FileStage {
 public:
  ~FileReader() override;
  // A reader's descriptor: summary, doc, the `path` parameter ("<file> to read" and
  // `note` in parentheses when given) and the file format.
  static StageDescriptor descriptor(std::string id, std::string summary, std::string doc, const std::string& file,
                                    FormatSpec format, const std::string& note = {});
  // Checks cancellation, read(), checks cancellation, "read PATH: <summary>", progress 1.
  void run(RunContext& ctx) final;

 protected:
  // Reads `path`, outputs the data (warnings through ctx) and returns the summary.
  virtual std::string read(RunContext& ctx, const std::filesystem::path& path) = 0;
};

class BASINMESH_API FileWriter : public FileStage {
 public:
  ~FileWriter() override;
  // A writer's descriptor: summary, doc, the `path` parameter ("<file> to write (replaced
  // whole, never left half-written)") and the file format.
  static StageDescriptor descriptor(std::string id, std::string summary, std::string doc, const std::string& file,
                                    FormatSpec format);
  // Checks cancellation, write(), progress 1, "wrote PATH: <summary>".
  void run(RunContext& ctx) final;

 protected:
  // Writes `path` through AtomicFile (a failure leaves no partial file; AtomicFile::write for a whole
  // text) and returns the summary.
  virtual std::string write(RunContext& ctx, const std::filesystem::path& path) = 0;
};

// A reader or writer made of two functions, its descriptor and its read or write (returning the
// summary), for the stages that need nothing else: `using MshReader = ReaderOf<msh_descriptor, read_msh>;`.
template <StageDescriptor (*Describe)(), std::string (*Read)(RunContext&, const std::filesystem::path&)>
class ReaderOf final : public FileReader {
 public:
  static StageDescriptor describe() { return Describe(); }

 protected:
  std::string read(RunContext& ctx, const std::filesystem::path& path) override { return Read(ctx, path); }
};

template <StageDescriptor (*Describe)(), std::string (*Write)(RunContext&, const std::filesystem::path&)>
class WriterOf final : public FileWriter {
 public:
  static StageDescriptor describe() { return Describe(); }

 protected:
  std::string write(RunContext& ctx, const std::filesystem::path& path) override { return Write(ctx, path); }
};

}  // namespace basinmesh
