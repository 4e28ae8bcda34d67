#include "core/cloud/ClassSchema.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

using namespace trestle;

TEST(ClassSchema, BundledBridgeSchemaHasThePapersFourClasses)
{
  const ClassSchema& s = ClassSchema::bridge4();
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s.find(0)->name, "background");
  EXPECT_EQ(s.find(1)->name, "substructure");
  EXPECT_EQ(s.find(2)->name, "superstructure");
  EXPECT_EQ(s.find(3)->name, "parapet");
  EXPECT_EQ(s.find(255), nullptr);
  EXPECT_EQ(s.label(255), "unlabelled");
  EXPECT_EQ(s.label(9), "id 9 (not in schema)");
  EXPECT_EQ(s.idForLasCode(s.lasCode(2)), 2);
  EXPECT_EQ(s.idForLasCode(200), 255);
}

TEST(ClassSchema, FileOnDiskMatchesCompiledCopy)
{
  ClassSchema f = ClassSchema::fromFile(TRESTLE_SOURCE_DIR "/resources/schemas/bridge-4class.json");
  EXPECT_EQ(f.fingerprint(), ClassSchema::bridge4().fingerprint());
}

TEST(ClassSchema, InvalidSchemasAreRefusedWithAReason)
{
  EXPECT_THROW(ClassSchema::fromJson("{"), Error);
  EXPECT_THROW(ClassSchema::fromJson(R"({"schema":"x","classes":[]})"), Error);
  try
  {
    ClassSchema::fromJson(
      R"({"schema":"x","classes":[{"id":0,"name":"a"},{"id":0,"name":"b"}]})");
    FAIL();
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("used twice"), std::string::npos);
  }
  EXPECT_THROW(ClassSchema::fromJson(R"({"schema":"x","classes":[{"id":1,"name":"a","color":"red"}]})"), Error);
}
