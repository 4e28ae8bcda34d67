#include "TranslationCatalog.h"

#include "core/util/DataPaths.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

#include <cstdio>

#ifndef TRESTLE_BUILD_TRANSLATIONS
#define TRESTLE_BUILD_TRANSLATIONS ""
#endif

namespace trestle
{
namespace
{
const QString kCatalogue = QStringLiteral("trestle");

bool isEnglish(const QString& language)
{
  return QLocale(language).language() == QLocale::English;
}

/// Loads `name`_<lang>.qm for `locale` from the first folder that has one.
QTranslator* loadFrom(const QStringList& folders, const QString& name, const QLocale& locale,
  QObject* parent)
{
  for (const QString& folder : folders)
  {
    auto* translator = new QTranslator(parent);
    // load(QLocale, ...) tries each UI language of the locale (ko_KR, then ko, ...).
    if (translator->load(locale, name, QStringLiteral("_"), folder) && !translator->isEmpty())
      return translator;
    delete translator;
  }
  return nullptr;
}
} // namespace

QStringList TranslationCatalog::directories()
{
  QStringList candidates;
  for (const auto& dir : dataDirectories())
    candidates << QString::fromStdString((dir / "translations").string());
  // Not installed: the build tree writes the .qm files next to bin/.
  candidates << QCoreApplication::applicationDirPath() + QStringLiteral("/../translations");
  if (*TRESTLE_BUILD_TRANSLATIONS)
    candidates << QString::fromUtf8(TRESTLE_BUILD_TRANSLATIONS);
  QStringList existing;
  for (const QString& candidate : candidates)
  {
    const QString path = QDir::cleanPath(QFileInfo(candidate).absoluteFilePath());
    if (QFileInfo(path).isDir() && !existing.contains(path))
      existing << path;
  }
  return existing;
}

QStringList TranslationCatalog::availableLanguages()
{
  QStringList languages{ QStringLiteral("en") };
  const QString prefix = kCatalogue + QLatin1Char('_');
  for (const QString& folder : directories())
    for (const QString& file : QDir(folder).entryList({ prefix + QStringLiteral("*.qm") }))
    {
      const QString code = file.mid(prefix.size()).chopped(3);
      if (!code.isEmpty() && !languages.contains(code))
        languages << code;
    }
  languages.sort();
  return languages;
}

QString TranslationCatalog::languageArgument(const QStringList& arguments)
{
  for (int i = 1; i < arguments.size(); ++i)
  {
    const QString& argument = arguments[i];
    if (argument == QLatin1String("--"))
      break;
    if (argument == QLatin1String("--lang") && i + 1 < arguments.size())
      return arguments[i + 1];
    if (argument.startsWith(QLatin1String("--lang=")))
      return argument.mid(7);
  }
  return QString();
}

QString TranslationCatalog::preferredLanguage(const QString& requested)
{
  if (!requested.isEmpty())
    return requested;
  return QSettings().value(kLanguageKey).toString();
}

QString TranslationCatalog::install(QCoreApplication& app, const QString& language)
{
  if (!language.isEmpty() && isEnglish(language))
    return QStringLiteral("en");
  const QLocale locale = language.isEmpty() ? QLocale::system() : QLocale(language);
  QTranslator* trestle = loadFrom(directories(), kCatalogue, locale, &app);
  if (!trestle)
  {
    if (!language.isEmpty())
      std::fprintf(stderr, "trestle: no translation for language '%s'; the interface stays in "
                           "English (shipped: %s)\n",
        qUtf8Printable(language), qUtf8Printable(availableLanguages().join(", ")));
    return QStringLiteral("en");
  }
  app.installTranslator(trestle);
  // Qt's own strings (standard buttons, file dialogs): optional, from the system's Qt.
  if (QTranslator* qt = loadFrom({ QLibraryInfo::location(QLibraryInfo::TranslationsPath) },
        QStringLiteral("qtbase"), locale, &app))
    app.installTranslator(qt);
  const QString loaded = trestle->language().isEmpty() ? locale.name() : trestle->language();
  return loaded.section(QLatin1Char('_'), 0, 0).section(QLatin1Char('-'), 0, 0);
}

QString TranslationCatalog::installForApplication(QCoreApplication& app)
{
  return install(app, preferredLanguage(languageArgument(QCoreApplication::arguments())));
}

} // namespace trestle
