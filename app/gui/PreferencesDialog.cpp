#include "PreferencesDialog.h"

#include "translations/TranslationCatalog.h"
#include "widgets/CloudView.h"

#include <QAction>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLocale>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace trestle::gui
{
namespace
{
// The keys MainWindow reads when it starts.
const char* const kPointBudgetKey = "view/pointBudget";
const char* const kPointSizeKey = "view/pointSize";
constexpr double kDefaultPointSize = 2.0;

/// A language's own name ("한국어"), so a user who cannot read the current one finds theirs.
QString nativeName(const QString& code)
{
  if (code == QLatin1String("en"))
    return QStringLiteral("English");
  QString name = QLocale(code).nativeLanguageName();
  if (name.isEmpty())
    return code;
  name[0] = name[0].toUpper();
  return name;
}

widgets::CloudView* viewOf(QWidget* window)
{
  return window ? window->findChild<widgets::CloudView*>() : nullptr;
}
} // namespace

PreferencesDialog::PreferencesDialog(QWidget* parent)
  : QDialog(parent)
{
  setObjectName("preferencesDialog");
  setWindowTitle(tr("Preferences"));
  QSettings settings;
  storedLanguage_ = settings.value(TranslationCatalog::kLanguageKey).toString();

  language_ = new QComboBox(this);
  language_->setObjectName("languageCombo");
  language_->addItem(
    tr("System default (%1)").arg(nativeName(QLocale::system().name().section('_', 0, 0))),
    QString());
  for (const QString& code : TranslationCatalog::availableLanguages())
    language_->addItem(nativeName(code), code);
  const int current = language_->findData(storedLanguage_);
  if (current >= 0)
    language_->setCurrentIndex(current);
  else if (!storedLanguage_.isEmpty()) // stored but not shipped (any more): show it, keep it
  {
    language_->addItem(storedLanguage_, storedLanguage_);
    language_->setCurrentIndex(language_->count() - 1);
  }

  pointBudgetMillions_ = new QDoubleSpinBox(this);
  pointBudgetMillions_->setObjectName("pointBudgetSpin");
  pointBudgetMillions_->setRange(0.1, 100.0);
  pointBudgetMillions_->setDecimals(1);
  pointBudgetMillions_->setSingleStep(0.5);
  pointBudgetMillions_->setSuffix(tr(" million points"));
  pointBudgetMillions_->setToolTip(tr("Points drawn while the camera moves; the whole cloud is "
                                      "drawn once it rests. Lower it on a slow graphics card."));
  const auto budget = settings
                        .value(kPointBudgetKey,
                          static_cast<qulonglong>(widgets::CloudView::kDefaultPointBudget))
                        .toULongLong();
  pointBudgetMillions_->setValue(static_cast<double>(budget) / 1e6);

  pointSize_ = new QDoubleSpinBox(this);
  pointSize_->setObjectName("pointSizeSpin");
  pointSize_->setRange(1.0, 10.0);
  pointSize_->setDecimals(1);
  pointSize_->setSingleStep(0.5);
  pointSize_->setSuffix(tr(" px"));
  pointSize_->setValue(settings.value(kPointSizeKey, kDefaultPointSize).toDouble());

  auto* form = new QFormLayout;
  form->addRow(tr("&Language:"), language_);
  form->addRow(tr("Point &budget:"), pointBudgetMillions_);
  form->addRow(tr("Point &size:"), pointSize_);
  auto* note = new QLabel(
    tr("The language changes when Trestle starts again; the view settings apply at once."), this);
  note->setWordWrap(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(note);
  layout->addWidget(buttons);
}

QString PreferencesDialog::chosenLanguage() const
{
  return language_->currentData().toString();
}

void PreferencesDialog::accept()
{
  QSettings settings;
  const QString language = chosenLanguage();
  settings.setValue(TranslationCatalog::kLanguageKey, language);
  const auto budget =
    static_cast<qulonglong>(std::llround(pointBudgetMillions_->value() * 1e6));
  settings.setValue(kPointBudgetKey, budget);
  settings.setValue(kPointSizeKey, pointSize_->value());
  if (widgets::CloudView* view = viewOf(parentWidget()))
  {
    view->setPointBudget(static_cast<std::size_t>(budget));
    view->setPointSize(pointSize_->value());
  }
  QDialog::accept();

  if (language != storedLanguage_)
  {
    storedLanguage_ = language;
    Q_EMIT languageChanged(language);
    // Not modal: the dialog is gone and nothing waits on the answer.
    auto* box = new QMessageBox(QMessageBox::Information, tr("Language"),
      tr("Trestle will use %1 when it starts again.").arg(language_->currentText()),
      QMessageBox::Ok, parentWidget());
    box->setObjectName("languageRestartNotice");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
  }
}

QAction* PreferencesDialog::addToMenu(QMainWindow& window)
{
  auto* action = new QAction(tr("&Preferences..."), &window);
  action->setObjectName("actionPreferences");
  action->setMenuRole(QAction::PreferencesRole);
  action->setStatusTip(tr("Language, point budget and point size"));
  QObject::connect(action, &QAction::triggered, &window, [&window] {
    PreferencesDialog dialog(&window);
    dialog.exec();
  });

  QMenu* menu = nullptr;
  QAction* after = window.findChild<QAction*>("actionRedo");
  if (after)
    for (QWidget* widget : after->associatedWidgets())
      if ((menu = qobject_cast<QMenu*>(widget)))
        break;
  if (!menu)
  {
    after = nullptr;
    const auto menus = window.menuBar()->findChildren<QMenu*>(QString(), Qt::FindDirectChildrenOnly);
    menu = menus.isEmpty() ? window.menuBar()->addMenu(tr("&Edit")) : menus.front();
  }
  const QList<QAction*> actions = menu->actions();
  const int position = after ? static_cast<int>(actions.indexOf(after)) + 1 : actions.size();
  if (position < actions.size())
  {
    menu->insertSeparator(actions[position]);
    menu->insertAction(actions[position], action);
  }
  else
  {
    menu->addSeparator();
    menu->addAction(action);
  }
  return action;
}

} // namespace trestle::gui
