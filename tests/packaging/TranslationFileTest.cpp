// translations/trestle_ko.ts is complete and consistent: every entry translated (none unfinished,
// obsolete or vanished), placeholders and menu accelerators kept, and no string in app/ or
// widgets/ missing from it (lupdate over the sources finds nothing the file lacks).

#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QStringList>
#include <QTemporaryDir>
#include <QXmlStreamReader>

#include <gtest/gtest.h>

#include <map>
#include <vector>

namespace
{
const QString kKoreanTs = QStringLiteral(TRESTLE_SOURCE_DIR "/translations/trestle_ko.ts");

struct Message
{
  QString context;
  QString source;
  QString comment; ///< disambiguation: tr("Open", "verb") and tr("Open", "state") differ
  QStringList translations; ///< one entry, or one per plural form
  QString type;             ///< the translation's type attribute: "", unfinished, obsolete, vanished
  int line = 0;
};

/// Parses a Qt Linguist .ts file; fails the test on XML errors.
std::vector<Message> readTs(const QString& path)
{
  std::vector<Message> messages;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
  {
    ADD_FAILURE() << "cannot open " << qPrintable(path);
    return messages;
  }
  QXmlStreamReader xml(&file);
  QString context;
  Message current;
  while (!xml.atEnd())
  {
    xml.readNext();
    if (!xml.isStartElement())
      continue;
    const auto name = xml.name();
    if (name == QLatin1String("name") && current.source.isNull())
      context = xml.readElementText();
    else if (name == QLatin1String("message"))
    {
      current = Message{};
      current.context = context;
      current.line = static_cast<int>(xml.lineNumber());
    }
    else if (name == QLatin1String("source"))
      current.source = xml.readElementText();
    else if (name == QLatin1String("comment"))
      current.comment = xml.readElementText();
    else if (name == QLatin1String("translation"))
    {
      current.type = xml.attributes().value("type").toString();
      // Plural messages hold <numerusform> children; plain ones hold the text directly.
      QString text;
      bool numerus = false;
      while (!(xml.isEndElement() && xml.name() == QLatin1String("translation")) && !xml.atEnd())
      {
        xml.readNext();
        if (xml.isStartElement() && xml.name() == QLatin1String("numerusform"))
        {
          numerus = true;
          current.translations << xml.readElementText();
        }
        else if (xml.isCharacters() && !numerus)
          text += xml.text();
      }
      if (!numerus)
        current.translations << text;
      messages.push_back(current);
      current = Message{};
    }
  }
  EXPECT_FALSE(xml.hasError()) << qPrintable(path) << ": " << qPrintable(xml.errorString());
  return messages;
}

/// The %1..%99 placeholders of a string, sorted (%n is the plural count).
QStringList placeholders(const QString& text)
{
  QStringList found;
  static const QRegularExpression pattern(QStringLiteral("%(\\d{1,2}|n)"));
  for (auto it = pattern.globalMatch(text); it.hasNext();)
    found << it.next().captured(0);
  found.sort();
  return found;
}

/// Whether a menu/label string has a keyboard accelerator ("&File"; "&&" is a literal ampersand).
bool hasAccelerator(const QString& text)
{
  QString stripped = text;
  stripped.replace(QLatin1String("&&"), QString());
  static const QRegularExpression accelerator(QStringLiteral("&[^\\s;]"));
  // "&amp;" entities are decoded by the XML reader; HTML entities such as "&nbsp;" are not
  // accelerators, hence [^\s;] and the check for a following letter run without ';'.
  static const QRegularExpression entity(QStringLiteral("&[a-zA-Z]+;"));
  stripped.remove(entity);
  return stripped.contains(accelerator);
}

QString key(const Message& m)
{
  return m.context + QChar(0) + m.source + QChar(0) + m.comment;
}

QString describe(const Message& m)
{
  return QStringLiteral("%1 (line %2) \"%3\"").arg(m.context).arg(m.line).arg(m.source);
}
} // namespace

TEST(TranslationFile, EveryKoreanEntryIsFinished)
{
  const auto messages = readTs(kKoreanTs);
  // The window, the brush, jobs, review and export hold a few hundred strings; far fewer means
  // lupdate found no sources or the file was cut.
  EXPECT_GE(messages.size(), 150u);
  for (const Message& m : messages)
  {
    EXPECT_TRUE(m.type.isEmpty()) << qPrintable(describe(m)) << " is " << qPrintable(m.type);
    ASSERT_FALSE(m.translations.isEmpty()) << qPrintable(describe(m));
    for (const QString& translation : m.translations)
      EXPECT_FALSE(translation.trimmed().isEmpty() && !m.source.trimmed().isEmpty())
        << qPrintable(describe(m)) << " has an empty translation";
  }
}

TEST(TranslationFile, KoreanKeepsPlaceholdersAndAccelerators)
{
  for (const Message& m : readTs(kKoreanTs))
  {
    const bool plural = m.translations.size() > 1 || m.source.contains(QLatin1String("%n"));
    for (const QString& translation : m.translations)
    {
      QStringList wanted = placeholders(m.source);
      QStringList got = placeholders(translation);
      if (plural) // Korean has one plural form and may leave the count out of a phrase
      {
        wanted.removeAll(QStringLiteral("%n"));
        got.removeAll(QStringLiteral("%n"));
      }
      EXPECT_EQ(got, wanted) << qPrintable(describe(m)) << " -> " << qPrintable(translation);
      EXPECT_EQ(hasAccelerator(translation), hasAccelerator(m.source))
        << qPrintable(describe(m)) << " -> " << qPrintable(translation);
    }
  }
}

TEST(TranslationFile, KoreanFileCoversEveryStringInTheSources)
{
  QTemporaryDir scratch;
  ASSERT_TRUE(scratch.isValid());
  const QString fresh = scratch.filePath("fresh_ko.ts");
  QProcess lupdate;
  lupdate.setProcessChannelMode(QProcess::MergedChannels);
  lupdate.setWorkingDirectory(TRESTLE_SOURCE_DIR);
  // -I: sources include "widgets/X.h" from the root; without it lupdate loses the namespace.
  lupdate.start(TRESTLE_LUPDATE, { "-silent", "-no-obsolete", "-locations", "none", "-I",
                                   TRESTLE_SOURCE_DIR,
                                   TRESTLE_SOURCE_DIR "/app", TRESTLE_SOURCE_DIR "/widgets",
                                   TRESTLE_SOURCE_DIR "/translations", "-ts", fresh });
  ASSERT_TRUE(lupdate.waitForFinished(120000)) << "lupdate did not finish";
  ASSERT_EQ(lupdate.exitCode(), 0) << lupdate.readAll().toStdString();

  QSet<QString> committed;
  for (const Message& m : readTs(kKoreanTs))
    committed.insert(key(m));
  int missing = 0;
  for (const Message& m : readTs(fresh))
    if (!committed.contains(key(m)))
    {
      ++missing;
      ADD_FAILURE() << "not in trestle_ko.ts (run the lupdate target and translate it): "
                    << qPrintable(m.context) << " \"" << qPrintable(m.source) << "\"";
    }
  EXPECT_EQ(missing, 0);
}
