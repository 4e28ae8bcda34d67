#pragma once
// Edit > Preferences: the interface language (used from the next start, stored in QSettings
// "ui/language") and the view defaults the main window reads at start (point budget, point size),
// which also apply at once to the window's 3D view.

#include <QDialog>

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QMainWindow;

namespace trestle::gui
{

class PreferencesDialog : public QDialog
{
  Q_OBJECT

public:
  explicit PreferencesDialog(QWidget* parent = nullptr);

  /// Adds "Preferences..." to `window`'s Edit menu (after Redo), or to its first menu when it has
  /// no Redo action; the action opens the dialog. Returns the action.
  static QAction* addToMenu(QMainWindow& window);

  /// The language picked in the dialog: a code such as "ko", or empty for the system locale.
  QString chosenLanguage() const;

  /// Stores the choices; tells the user the language changes at the next start when it changed.
  void accept() override;

Q_SIGNALS:
  /// Emitted by accept() when the stored language differs from the one before.
  void languageChanged(const QString& language);

private:
  QComboBox* language_ = nullptr;
  QDoubleSpinBox* pointBudgetMillions_ = nullptr;
  QDoubleSpinBox* pointSize_ = nullptr;
  QString storedLanguage_;
};

} // namespace trestle::gui
