// The shipped Korean catalogue loads and translates the window's strings; the language choice
// follows --lang, then the Preferences, then the system locale.

#include "translations/ClassNameTranslation.h"
#include "translations/TranslationCatalog.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTranslator>

#include <gtest/gtest.h>

using trestle::TranslationCatalog;

namespace
{
const QString kQmFolder = QStringLiteral(TRESTLE_BINARY_DIR "/translations");

QCoreApplication& application()
{
  static int argc = 1;
  static char name[] = "translation_tests";
  static char* argv[] = { name, nullptr };
  static QCoreApplication* app = [] {
    QStandardPaths::setTestModeEnabled(true); // QSettings go to a scratch location
    auto* created = new QCoreApplication(argc, argv);
    QCoreApplication::setOrganizationName("TrestleTranslationTest");
    QCoreApplication::setApplicationName("translation_tests");
    // ctest runs each test as its own process, two at a time: each process keeps its settings
    // in a folder of its own (as GuiTestMain does), or one test's clear() wipes another's values.
    static QTemporaryDir settingsDir;
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
    return created;
  }();
  return *app;
}

/// Each test starts from the source strings and empty Preferences.
class TranslationCatalogTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    application();
    QSettings().clear();
  }
  void TearDown() override
  {
    for (QTranslator* translator : application().findChildren<QTranslator*>())
    {
      QCoreApplication::removeTranslator(translator);
      delete translator;
    }
    QSettings().clear();
  }
};

QString fileMenu()
{
  return QCoreApplication::translate("trestle::gui::MainWindow", "&File");
}
} // namespace

TEST_F(TranslationCatalogTest, KoreanCatalogueTranslatesTheMenuTitles)
{
  QTranslator translator;
  ASSERT_TRUE(translator.load(kQmFolder + "/trestle_ko.qm")) << "built by the translations target";
  EXPECT_EQ(translator.translate("trestle::gui::MainWindow", "&File"), QString::fromUtf8("파일(&F)"));
  EXPECT_EQ(translator.translate("trestle::gui::MainWindow", "&Edit"), QString::fromUtf8("편집(&E)"));
  EXPECT_EQ(translator.translate("trestle::gui::MainWindow", "&View"), QString::fromUtf8("보기(&V)"));
}

TEST_F(TranslationCatalogTest, KoreanCatalogueKeepsTheNamespacedContextsOfEveryLayer)
{
  // moc names a context after the namespaced class; lupdate needs -I to see that in widgets/.
  QTranslator translator;
  ASSERT_TRUE(translator.load(kQmFolder + "/trestle_ko.qm"));
  EXPECT_EQ(translator.translate("trestle::widgets::BrushTool", "&Brush"),
    QString::fromUtf8("브러시(&B)"));
  EXPECT_EQ(translator.translate("trestle::gui::PreferencesDialog", "&Preferences..."),
    QString::fromUtf8("환경 설정(&P)..."));
  EXPECT_EQ(translator.translate("ClassSchema", "substructure"), QString::fromUtf8("하부구조"));
}

TEST_F(TranslationCatalogTest, BuildTreeFolderIsSearchedAndKoreanIsOffered)
{
  const QString expected = QDir::cleanPath(QFileInfo(kQmFolder).absoluteFilePath());
  EXPECT_TRUE(TranslationCatalog::directories().contains(expected))
    << qPrintable(TranslationCatalog::directories().join(", "));
  const QStringList languages = TranslationCatalog::availableLanguages();
  EXPECT_TRUE(languages.contains("ko")) << qPrintable(languages.join(", "));
  EXPECT_TRUE(languages.contains("en"));
}

TEST_F(TranslationCatalogTest, InstallingKoreanTranslatesThroughTheApplication)
{
  EXPECT_EQ(TranslationCatalog::install(application(), "ko"), "ko");
  EXPECT_EQ(fileMenu(), QString::fromUtf8("파일(&F)"));
}

TEST_F(TranslationCatalogTest, RegionalKoreanFallsBackToKorean)
{
  EXPECT_EQ(TranslationCatalog::install(application(), "ko_KR"), "ko");
  EXPECT_EQ(fileMenu(), QString::fromUtf8("파일(&F)"));
}

TEST_F(TranslationCatalogTest, SchemaClassNamesAreTranslatedAndUnknownOnesKept)
{
  EXPECT_EQ(trestle::translatedClassName("parapet"), "parapet") << "source language";
  ASSERT_EQ(TranslationCatalog::install(application(), "ko"), "ko");
  EXPECT_EQ(trestle::translatedClassName("background"), QString::fromUtf8("배경"));
  EXPECT_EQ(trestle::translatedClassName("superstructure"), QString::fromUtf8("상부구조"));
  EXPECT_EQ(trestle::translatedClassName("pier cap"), "pier cap") << "a custom schema's name";
}

TEST_F(TranslationCatalogTest, EnglishAndUnknownLanguagesKeepTheSourceStrings)
{
  EXPECT_EQ(TranslationCatalog::install(application(), "en"), "en");
  EXPECT_EQ(fileMenu(), "&File");
  EXPECT_EQ(TranslationCatalog::install(application(), "tlh"), "en");
  EXPECT_EQ(fileMenu(), "&File");
}

TEST_F(TranslationCatalogTest, CommandLineWinsOverPreferences)
{
  EXPECT_EQ(TranslationCatalog::preferredLanguage(), "") << "nothing stored: the system locale";
  QSettings().setValue(TranslationCatalog::kLanguageKey, "ko");
  EXPECT_EQ(TranslationCatalog::preferredLanguage(), "ko");
  EXPECT_EQ(TranslationCatalog::preferredLanguage("en"), "en");
}

TEST_F(TranslationCatalogTest, LanguageArgumentForms)
{
  EXPECT_EQ(TranslationCatalog::languageArgument({ "trestle", "--lang", "ko", "a.ply" }), "ko");
  EXPECT_EQ(TranslationCatalog::languageArgument({ "trestle", "a.ply", "--lang=en" }), "en");
  EXPECT_EQ(TranslationCatalog::languageArgument({ "trestle", "a.ply" }), "");
  EXPECT_EQ(TranslationCatalog::languageArgument({ "trestle", "--lang" }), "") << "no value";
  EXPECT_EQ(TranslationCatalog::languageArgument({ "trestle", "--", "--lang", "ko" }), "")
    << "after -- it is a file name";
}
