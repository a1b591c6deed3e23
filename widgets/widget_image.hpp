#pragma once
// A widget as a picture for a paper or a talk: the connection matrix or the network diagram as
// drawn, at twice its size on screen so that it stays sharp when printed. GUI thread only.
#include <QString>

class QMenu;
class QWidget;

namespace walklab::widgets {

/// Saves `widget` as it draws now, at `scale` times its size, to `path` (PNG, or any format Qt
/// writes, by the suffix). False with a one-line `error` when it cannot be written.
bool save_widget_image(QWidget& widget, const QString& path, QString* error, double scale = 2.0);

/// Asks for a path (suggesting `file_name` in the home folder) and saves `widget`, saying so if
/// it could not.
void ask_save_widget_image(QWidget& widget, const QString& file_name);
/// Adds "Save image…" (ask_save_widget_image) to `menu`.
void add_save_image_action(QMenu& menu, QWidget& widget, const QString& file_name);

}  // namespace walklab::widgets
