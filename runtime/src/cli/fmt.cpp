// somod fmt FILE... — rewrite object and world files in canonical form.
#include <iostream>

#include "cli_common.h"
#include "somod/formats/io.h"

namespace somod::cli {

namespace {

struct Options {
  std::vector<std::string> files;
  bool check = false;
};

int run(const Options& options) {
  int status = kOk;
  for (const std::string& path : options.files) {
    formats::Diagnostics d;
    const std::optional<std::string> before = formats::readTextFile(path, std::size_t{16} << 20, d);
    if (!before) {
      printDiagnostics(d);
      status = kUsage;
      continue;
    }
    std::string after;
    const FileKind kind = kindOf(path);
    if (kind == FileKind::Object) {
      formats::ObjectRead read = formats::readObjectText(*before, path);
      if (!read.ok()) {
        printDiagnostics(read.diagnostics);
        std::cerr << path << ": not formatted: fix the errors first\n";
        status = std::max(status, int(kFailed));
        continue;
      }
      after = formats::writeObject(*read.object);
    } else if (kind == FileKind::World) {
      formats::WorldRead read = formats::readWorldText(*before, path);
      if (!read.ok()) {
        printDiagnostics(read.diagnostics);
        std::cerr << path << ": not formatted: fix the errors first\n";
        status = std::max(status, int(kFailed));
        continue;
      }
      after = formats::writeWorld(*read.world);
    } else {
      std::cerr << path << ": fmt formats .smobj and .world.json files\n";
      status = kUsage;
      continue;
    }
    if (after == *before) continue;
    if (options.check) {
      std::cout << path << ": would be reformatted\n";
      status = std::max(status, int(kFailed));
      continue;
    }
    const formats::Diagnostics saved = formats::writeFileAtomic(path, after);
    printDiagnostics(saved);
    if (saved.hasErrors()) {
      status = kUsage;
    } else {
      std::cout << path << ": reformatted\n";
    }
  }
  return status;
}

}  // namespace

void addFmt(CLI::App& app, int* exitCode) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("fmt", "Rewrite .smobj and .world.json files canonically");
  cmd->add_option("files", options->files, "Files to format")->required();
  cmd->add_flag("--check", options->check, "Only report files that are not canonical (exit 1)");
  cmd->callback([options, exitCode] { *exitCode = run(*options); });
}

}  // namespace somod::cli
