#include "widgets/widget_image.hpp"

#include <QDir>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QPixmap>
#include <QWidget>

namespace walklab::widgets {

bool save_widget_image(QWidget& widget, const QString& path, QString* error, double scale) {
  // Painted afresh at `scale` device pixels a point, not grabbed from the screen: the lines and
  // text are drawn at the finer resolution.
  QPixmap picture(widget.size() * scale);
  picture.setDevicePixelRatio(scale);
  picture.fill(widget.palette().color(QPalette::Window));
  widget.render(&picture);
  if (!picture.save(path)) {
    if (error) *error = QObject::tr("Could not write %1").arg(path);
    return false;
  }
  return true;
}

void ask_save_widget_image(QWidget& widget, const QString& file_name) {
  const QString path = QFileDialog::getSaveFileName(&widget, QObject::tr("Save image"),
                                                    QDir::home().filePath(file_name),
                                                    QObject::tr("PNG image (*.png)"));
  if (path.isEmpty()) return;
  if (QString error; !save_widget_image(widget, path, &error))
    QMessageBox::warning(&widget, QObject::tr("Save image"), error);
}

void add_save_image_action(QMenu& menu, QWidget& widget, const QString& file_name) {
  menu.addAction(QObject::tr("Save image…"), &widget,
                 [&widget, file_name] { ask_save_widget_image(widget, file_name); });
}

}  // namespace walklab::widgets
