#pragma once
// Class names come from the schema JSON ("substructure"), so tr() never sees them as literals:
// the names of the shipped schemas are listed here for lupdate (context "ClassSchema") and
// looked up at display time. A name a custom schema brings stays as written.

#include <QString>

#include <string>

namespace trestle
{

/// The display name of a schema class in the interface language, e.g. "하부구조" for
/// "substructure" under Korean; unknown names are returned unchanged.
QString translatedClassName(const std::string& name);

} // namespace trestle
