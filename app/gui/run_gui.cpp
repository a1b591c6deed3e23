#include "app/gui/run_gui.hpp"

#include <QApplication>
#include <QFileInfo>
#include <QIcon>
#include <QMessageBox>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/commands.hpp"
#include "app/commands/common.hpp"
#include "app/gui/main_window.hpp"
#include "io/controller_json.hpp"

namespace walklab::gui {

bool display_available() {
  const auto set = [](const char* name) {
    const char* v = std::getenv(name);
    return v != nullptr && *v != '\0';
  };
  // A platform that needs no display server (offscreen, vnc, eglfs, ...) was asked for.
  if (set("QT_QPA_PLATFORM")) {
    const std::string platform = std::getenv("QT_QPA_PLATFORM");
    if (platform.rfind("xcb", 0) != 0 && platform.rfind("wayland", 0) != 0) return true;
  }
  return set("DISPLAY") || set("WAYLAND_DISPLAY");
}

int run_gui(int argc, char** argv, const std::string& controller_path) {
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("WalkLab"));
  QApplication::setOrganizationName(QStringLiteral("WalkLab"));
  QApplication::setApplicationDisplayName(QStringLiteral("WalkLab"));

  // The bundled default: the best controller WalkLab ships, on the paper's rough terrain.
  const std::string path = app::asset_path("controllers/default.json");
  biped2d::Params params;
  control::Controller controller;
  try {
    params = app::load_model_params("");
    controller = io::load_controller(path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walklab: %s\n", e.what());
    QMessageBox::critical(nullptr, QStringLiteral("WalkLab"),
                          QStringLiteral("The bundled assets could not be loaded:\n%1")
                              .arg(QString::fromUtf8(e.what())));
    return 2;
  }
  MainWindow::Options options;
  options.controller_path = path;
  MainWindow window(params, controller, options);
  window.show();
  if (!controller_path.empty())  // absolute, so that Open recent finds it from anywhere
    window.open_controller(QFileInfo(QString::fromStdString(controller_path)).absoluteFilePath(),
                           /*undoable=*/false);
  return QApplication::exec();
}

}  // namespace walklab::gui
