#pragma once
// A one-line message across the top of the window (errors, a diverged simulation), shown in
// place instead of a modal box so the window stays usable, and tests can read it. GUI thread.
#include <QFrame>

class QLabel;

namespace walklab::widgets {

class MessageBar : public QFrame {
  Q_OBJECT

 public:
  enum class Kind { kInfo, kWarning, kError };
  explicit MessageBar(QWidget* parent = nullptr);

  void show_message(const QString& text, Kind kind);
  QString text() const;
  Kind kind() const { return kind_; }

 private:
  QLabel* label_;
  Kind kind_ = Kind::kInfo;
};

}  // namespace walklab::widgets
