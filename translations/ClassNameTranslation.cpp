#include "ClassNameTranslation.h"

#include <QCoreApplication>

namespace trestle
{
namespace
{
// The names of resources/schemas/*.json and ClassSchema::bridge4(), for lupdate. Keep in step
// with the shipped schemas; TranslationFileTest checks the Korean file covers them.
[[maybe_unused]] const char* const kShippedClassNames[] = {
  QT_TRANSLATE_NOOP("ClassSchema", "background"),
  QT_TRANSLATE_NOOP("ClassSchema", "substructure"),
  QT_TRANSLATE_NOOP("ClassSchema", "superstructure"),
  QT_TRANSLATE_NOOP("ClassSchema", "parapet"),
  QT_TRANSLATE_NOOP("ClassSchema", "unlabelled"),
};
} // namespace

QString translatedClassName(const std::string& name)
{
  return QCoreApplication::translate("ClassSchema", name.c_str());
}

} // namespace trestle
