// somod validate FILE... — read and check object, world and mission files.
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli_common.h"
#include "somod/formats/io.h"
#include "somod/formats/mission.h"
#include "somod/formats/validator.h"
#include "somod/runtime/compile.h"

namespace somod::cli {

namespace {

struct Options {
  std::vector<std::string> files;
  std::string format = "text";
  bool quiet = false;
  bool noFiles = false;
  bool structureOnly = false;
};

formats::Diagnostics check(const std::string& path, const Options& options) {
  formats::Diagnostics out;
  switch (kindOf(path)) {
    case FileKind::Object: {
      formats::ObjectRead read = formats::readObjectFile(path);
      out.append(read.diagnostics);
      if (read.ok() && !options.structureOnly) {
        formats::ValidateOptions v;
        v.checkFiles = !options.noFiles;
        v.postures = &postureLibrary();
        out.append(formats::validateObject(*read.object, v));
      }
      break;
    }
    case FileKind::World: {
      // A world is checked as far as `somod run` would: its objects, bodies and missions.
      formats::WorldRead read = formats::readWorldFile(path);
      out.append(read.diagnostics);
      if (read.ok() && !options.structureOnly)
        out.append(runtime::compileWorld(*read.world).diagnostics);
      break;
    }
    case FileKind::Mission:
      out.append(formats::readMissionFile(path).diagnostics);
      break;
    case FileKind::Unknown: {
      formats::Diagnostic d;
      d.code = "unreadable";
      d.file = path;
      d.message = "not a somod file: expected a name ending .smobj, .world.json or .mission";
      out.add(std::move(d));
      break;
    }
  }
  out.sortByLocation();
  return out;
}

int run(const Options& options) {
  std::size_t errors = 0, warnings = 0, bad = 0;
  bool anyUnreadable = false;
  nlohmann::ordered_json report = nlohmann::ordered_json::array();
  for (const std::string& path : options.files) {
    const formats::Diagnostics d = check(path, options);
    errors += d.count(formats::Severity::Error);
    warnings += d.count(formats::Severity::Warning);
    if (d.hasErrors()) ++bad;
    if (unreadable(d)) anyUnreadable = true;
    if (options.format == "json") {
      report.push_back(
          {{"file", path},
           {"valid", !d.hasErrors()},
           {"diagnostics", nlohmann::ordered_json::parse(formats::diagnosticsToJson(d.items()))}});
    } else {
      printDiagnostics(d);
    }
  }
  if (options.format == "json") {
    nlohmann::ordered_json out = {{"files", report}, {"errors", errors}, {"warnings", warnings}};
    std::cout << out.dump(2) << "\n";
  } else if (!options.quiet) {
    std::cout << "checked " << options.files.size() << " file(s): " << options.files.size() - bad
              << " valid, " << bad << " with errors (" << errors << " error(s), " << warnings
              << " warning(s))\n";
  }
  if (anyUnreadable) return kUsage;
  return errors > 0 ? kFailed : kOk;
}

}  // namespace

void addValidate(CLI::App& app, int* exitCode) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("validate",
                         "Check object (.smobj), world (.world.json) and mission (.mission) files; "
                         "a world is checked with everything it uses");
  cmd->add_option("files", options->files, "Files to check")->required();
  cmd->add_option("--format", options->format, "Diagnostics as text (stderr) or json (stdout)")
      ->check(CLI::IsMember({"text", "json"}));
  cmd->add_flag("-q,--quiet", options->quiet, "No summary line");
  cmd->add_flag("--no-files", options->noFiles, "Do not check that referenced mesh files exist");
  cmd->add_flag(
      "--structure-only", options->structureOnly,
      "Only read the files (syntax, member types, required members); skip semantic checks");
  cmd->footer("Exit status: 0 no errors (warnings allowed), 1 errors, 2 usage or unreadable file.");
  cmd->callback([options, exitCode] { *exitCode = run(*options); });
}

}  // namespace somod::cli
