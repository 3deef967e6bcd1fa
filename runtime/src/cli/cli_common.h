// Shared pieces of the somod subcommands: exit codes, resources, file kinds, printing.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "somod/formats/diagnostics.h"
#include "somod/formats/postures.h"

namespace somod::runtime {
struct Model;
}

namespace somod::cli {

/// Exit codes of every subcommand.
enum Exit : int { kOk = 0, kFailed = 1, kUsage = 2 };

/// The default gesture library plus $SOMOD_POSTURES (colon-separated extra files); problems
/// with the library files are printed once.
const formats::PostureLibrary& postureLibrary();

/// What a path holds, judged by its name.
enum class FileKind { Object, World, Mission, Unknown };
FileKind kindOf(const std::string& path);

/// Writes each diagnostic to stderr in compiler form.
void printDiagnostics(const formats::Diagnostics& diagnostics);

/// Compiles a world to run it, printing its diagnostics; null (and a line saying the world
/// cannot run) when it has errors.
std::shared_ptr<const runtime::Model> compileToRun(const std::string& world);

/// Whether any diagnostic says the file could not be read at all (exit 2 territory).
bool unreadable(const formats::Diagnostics& diagnostics);

/// Option checks whose messages say what was expected, in what unit, and what was given:
/// "--fov: expected radians from 0.1 to 3, got 9" (CLI11's own print their bounds as doubles
/// of 300 digits). Non-numbers and non-finite numbers are refused too.
CLI::Validator within(double lo, double hi, const std::string& unit);
/// A finite number above `lo` ("expected seconds above 0, got 0").
CLI::Validator above(double lo, const std::string& unit);
/// A finite number of at least `lo`.
CLI::Validator atLeast(double lo, const std::string& unit);

/// Each subcommand registers itself and sets *exitCode when it runs.
void addValidate(CLI::App& app, int* exitCode);
void addPrint(CLI::App& app, int* exitCode);
void addFmt(CLI::App& app, int* exitCode);
void addRun(CLI::App& app, int* exitCode);
void addTrain(CLI::App& app, int* exitCode);
void addPerceive(CLI::App& app, int* exitCode);
void addServe(CLI::App& app, int* exitCode);

}  // namespace somod::cli
