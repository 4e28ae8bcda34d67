// LabelExport: each training form read back (columns, codes, the label list), a snapshot that
// later edits do not reach, and a failed write that leaves no file.
#include "core/cloud/ClassSchema.h"
#include "core/cloud/PointCloud.h"
#include "core/io/CloudIO.h"
#include "core/io/LabelExport.h"
#include "core/util/Error.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <unistd.h>

using namespace trestle;
namespace fs = std::filesystem;

namespace
{
PointCloud labelledCloud()
{
  PointCloud cloud;
  cloud.resize(5);
  for (std::size_t i = 0; i < 5; ++i)
    for (int a = 0; a < 3; ++a)
      cloud.xyz()[3 * i + a] = float(i + a);
  Column& intensity = cloud.addColumn("intensity", ScalarType::UInt16);
  for (std::size_t i = 0; i < 5; ++i)
    intensity.as<std::uint16_t>()[i] = std::uint16_t(100 * i);
  const std::uint8_t labels[5] = { 0, 1, 2, 3, 255 };
  std::copy(labels, labels + 5, cloud.allocateLabels());
  return cloud;
}

fs::path scratch(const std::string& name)
{
  const fs::path dir = fs::temp_directory_path() / ("trestle-label-export-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}
} // namespace

TEST(LabelExport, SptAndCloudComparePlyCarryTheirColumnNames)
{
  const PointCloud cloud = labelledCloud();
  const ClassSchema schema = ClassSchema::bridge4();
  for (const auto& [format, intensity, klass] :
    { std::tuple{ LabelFormat::SptPly, "intensity", "class" },
      std::tuple{ LabelFormat::CloudComparePly, "scalar_intensity", "scalar_class" } })
  {
    const fs::path file = scratch(std::string(klass) + ".ply");
    LabelExport(cloud, cloud.labels(), schema, format).write(file);
    const PointCloud back = readCloud(file);
    ASSERT_EQ(back.size(), 5u);
    ASSERT_TRUE(back.hasLabels());
    EXPECT_EQ(back.labelOrigin().name, klass);
    EXPECT_EQ(std::vector<std::uint8_t>(back.labels(), back.labels() + 5),
      (std::vector<std::uint8_t>{ 0, 1, 2, 3, 255 }));
    const Column* i = back.findColumn(intensity);
    ASSERT_NE(i, nullptr) << intensity;
    EXPECT_EQ(i->type(), ScalarType::Float32);
    EXPECT_FLOAT_EQ(i->as<float>()[3], 300.f);
  }
}

TEST(LabelExport, LasHoldsTheSchemaCodesAndALabelListOneIdPerLine)
{
  PointCloud cloud = labelledCloud();
  const ClassSchema schema = ClassSchema::bridge4();
  const LabelExport las(cloud, cloud.labels(), schema, LabelFormat::Las);
  const LabelExport list(cloud, cloud.labels(), schema, LabelFormat::LabelList);
  cloud.labels()[0] = 2; // a stroke after the export was asked for
  const fs::path lasFile = scratch("codes.las"), listFile = scratch("ids.labels");
  las.write(lasFile);
  list.write(listFile);
  // The LAS holds only schema codes, so it reads back as class ids.
  const PointCloud back = readCloud(lasFile);
  ASSERT_TRUE(back.hasLabels());
  EXPECT_EQ(std::vector<std::uint8_t>(back.labels(), back.labels() + 5),
    (std::vector<std::uint8_t>{ 0, 1, 2, 3, 255 }));
  std::ifstream in(listFile);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "0\n1\n2\n3\n255\n") << "the snapshot, not the later stroke";
  EXPECT_THROW(las.write(scratch("no-such-folder") / "x.las"), Error);
  EXPECT_FALSE(fs::exists(scratch("no-such-folder") / "x.las"));
}
