// somod-modeler [FILE] [--screenshot PNG]: the smart object editor (all of it lives in the
// somod_modeler library; see app_options.h for the command line).
#include <QApplication>

#include <csignal>

#include "app_options.h"

int main(int argc, char** argv) {
  // A file size limit makes writes fail (and saving say so) instead of killing the editor
  // with unsaved work.
  std::signal(SIGXFSZ, SIG_IGN);
  QApplication app(argc, argv);
  return somod::modeler::runModeler(app);
}
