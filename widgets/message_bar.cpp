#include "widgets/message_bar.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QStyle>
#include <QToolButton>

namespace walklab::widgets {

MessageBar::MessageBar(QWidget* parent) : QFrame(parent) {
  setObjectName(QStringLiteral("MessageBar"));
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(10, 4, 4, 4);
  label_ = new QLabel(this);
  label_->setWordWrap(true);
  label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  row->addWidget(label_, 1);
  auto* close = new QToolButton(this);
  close->setIcon(style()->standardIcon(QStyle::SP_TitleBarCloseButton));
  close->setAutoRaise(true);
  close->setToolTip(tr("Dismiss"));
  row->addWidget(close);
  connect(close, &QToolButton::clicked, this, &QWidget::hide);
  hide();
}

void MessageBar::show_message(const QString& text, Kind kind) {
  kind_ = kind;
  label_->setText(text);
  const char* colours =
      kind == Kind::kError     ? "background:#fbe3e4; border:1px solid #e0a0a4; color:#6b1a1f;"
      : kind == Kind::kWarning ? "background:#fff4d6; border:1px solid #e3c77a; color:#5c4300;"
                               : "background:#e4f0fb; border:1px solid #9cc1e3; color:#17385a;";
  setStyleSheet(
      QStringLiteral("#MessageBar { %1 border-radius: 4px; }").arg(QLatin1String(colours)));
  show();
}

QString MessageBar::text() const {
  return isHidden() ? QString() : label_->text();
}

}  // namespace walklab::widgets
