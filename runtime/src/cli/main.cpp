// somod: validate, print and format smart object files; later run, train, perceive, serve.
#include <csignal>
#include <iostream>

#include "cli_common.h"

int main(int argc, char** argv) {
  // A file size limit makes writes fail (and saving say so, leaving nothing behind) instead
  // of killing the process half way through a save.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"somod — smart objects and perception-guided agents"};
  app.set_version_flag("--version", std::string("somod ") + SOMOD_VERSION);
  app.require_subcommand(1);
  int exitCode = somod::cli::kOk;
  somod::cli::addValidate(app, &exitCode);
  somod::cli::addPrint(app, &exitCode);
  somod::cli::addFmt(app, &exitCode);
  somod::cli::addRun(app, &exitCode);
  somod::cli::addTrain(app, &exitCode);
  somod::cli::addPerceive(app, &exitCode);
  somod::cli::addServe(app, &exitCode);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return somod::cli::kUsage;
  } catch (const std::exception& e) {
    std::cerr << "somod: internal error: " << e.what() << "\n";
    return somod::cli::kFailed;
  }
  return exitCode;
}
