#pragma once
// Which user-interface languages Trestle ships and which one a run uses: `--lang CODE` first,
// then the Preferences choice (QSettings "ui/language"), then the system locale. The catalogues
// are trestle_<lang>.qm in share/trestle/translations (installed) or the build tree's
// translations/ folder; Qt's own qtbase_<lang>.qm (file dialogs, buttons) comes along when the
// system has it (Debian: qttranslations5-l10n).

#include <QString>
#include <QStringList>

class QCoreApplication;

namespace trestle
{

class TranslationCatalog
{
public:
  /// QSettings key of the Preferences choice: a language code, or empty for the system locale.
  static constexpr const char* kLanguageKey = "ui/language";

  /// Existing folders searched for trestle_<lang>.qm, in order.
  static QStringList directories();
  /// Codes of the shipped languages ("ko", ...) plus "en", the source language; sorted.
  static QStringList availableLanguages();
  /// The value of `--lang CODE` / `--lang=CODE` in `arguments`, or an empty string.
  static QString languageArgument(const QStringList& arguments);
  /// `requested` when not empty, else the stored Preferences choice (empty: the system locale).
  static QString preferredLanguage(const QString& requested = QString());
  /// Installs Trestle's and Qt's translators into `app` for `language` (empty: the system
  /// locale's UI languages). Returns the code of the catalogue loaded, or "en" when the source
  /// strings stay (English asked for, or no catalogue for the language; the latter is warned
  /// about when the language was asked for explicitly).
  static QString install(QCoreApplication& app, const QString& language);
  /// Reads --lang from the application's arguments and the Preferences, then install().
  static QString installForApplication(QCoreApplication& app);
};

} // namespace trestle
