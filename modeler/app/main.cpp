// somod-modeler [FILE] [--screenshot PNG]: the smart object editor (all of it lives in the
// somod_modeler library; see app_options.h for the command line).
#include <QApplication>

#include "app_options.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  return somod::modeler::runModeler(app);
}
