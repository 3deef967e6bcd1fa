// The command line of somod-modeler and what it does after the window is up (screenshots,
// and the hooks the recovery test drives a real process with).
#pragma once

#include <QApplication>

namespace somod::modeler {

/// Parses the command line, shows the window and runs the event loop (or takes a
/// screenshot and returns); the process exit code.
int runModeler(QApplication& app);

}  // namespace somod::modeler
