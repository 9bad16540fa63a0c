// SPDX-License-Identifier: BSD-3-Clause
// solt::AttributePolicy: the default categorical/continuous rule, the name lists, the
// user's overrides and their parsing.
#include "AttributePolicy.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using solt::AttributeKind;
using solt::AttributeOverrides;
using solt::DefaultAttributeKind;

TEST(AttributePolicy, LASAttributesGetTheirKindWhateverTheType)
{
  for (const char* name : { "Classification", "ReturnNumber", "NumberOfReturns", "PointSourceId",
         "UserData", "ScannerChannel", "ClassificationFlags", "ScanDirectionFlag",
         "EdgeOfFlightLine" })
  {
    EXPECT_EQ(DefaultAttributeKind(name, true), AttributeKind::Categorical) << name;
    EXPECT_EQ(DefaultAttributeKind(name, false), AttributeKind::Categorical) << name;
  }
  for (const char* name : { "Intensity", "Colors", "RGB", "NIR", "Red", "Green", "Blue" })
  {
    EXPECT_EQ(DefaultAttributeKind(name, true), AttributeKind::Continuous) << name;
  }
  EXPECT_EQ(DefaultAttributeKind("intensity", true), AttributeKind::Continuous);
  EXPECT_EQ(DefaultAttributeKind("classification", false), AttributeKind::Categorical);
  EXPECT_EQ(DefaultAttributeKind("GpsTime", false), AttributeKind::Continuous);
  EXPECT_EQ(DefaultAttributeKind("ScanAngle", false), AttributeKind::Continuous);
}

TEST(AttributePolicy, OtherArraysFollowTheirType)
{
  EXPECT_EQ(DefaultAttributeKind("Height", false), AttributeKind::Continuous);
  EXPECT_EQ(DefaultAttributeKind("Height", true), AttributeKind::Categorical);
  EXPECT_EQ(DefaultAttributeKind("IsOutlier", true), AttributeKind::Categorical);
  EXPECT_EQ(DefaultAttributeKind("", false), AttributeKind::Continuous);
}

TEST(AttributePolicy, IdAndLabelNamesAreCategorical)
{
  for (const char* name : { "Id", "ids", "Label", "labels", "PointSourceId", "vtkOriginalPointIds",
         "ClusterID", "SegmentIDs", "SegmentLabel", "class_label", "point_id", "Object2Id" })
  {
    EXPECT_TRUE(solt::IsIdOrLabelName(name)) << name;
    EXPECT_EQ(DefaultAttributeKind(name, false), AttributeKind::Categorical) << name;
  }
  // Words that merely end in the same letters.
  for (const char* name : { "Grid", "Valid", "Fluid", "Acid", "ID_count", "Relabel" })
  {
    EXPECT_FALSE(solt::IsIdOrLabelName(name)) << name;
    EXPECT_EQ(DefaultAttributeKind(name, false), AttributeKind::Continuous) << name;
  }
}

TEST(AttributePolicy, ListsSplitOnCommasAndSemicolons)
{
  const std::vector<std::string> expected = { "Intensity", "Classification", "User Data" };
  EXPECT_EQ(solt::SplitArrayNames(" Intensity ,Classification; User Data;"), expected);
  EXPECT_EQ(solt::SplitArrayNames("Intensity,,Intensity;Classification,User Data"), expected);
  EXPECT_TRUE(solt::SplitArrayNames("").empty());
  EXPECT_TRUE(solt::SplitArrayNames(" , ; ").empty());
}

TEST(AttributePolicy, OverridesWinAndCompareExactly)
{
  const AttributeOverrides o = AttributeOverrides::Parse("Intensity;Height", "Classification");
  EXPECT_EQ(o.Kind("Intensity", true), AttributeKind::Categorical);
  EXPECT_EQ(o.Kind("Height", false), AttributeKind::Categorical);
  EXPECT_EQ(o.Kind("Classification", true), AttributeKind::Continuous);
  EXPECT_EQ(o.Kind("intensity", true), AttributeKind::Continuous) << "exact names only";
  EXPECT_EQ(o.Kind("Other", true), AttributeKind::Categorical);
  EXPECT_TRUE(o.Conflicts().empty());
  const std::vector<std::string> missing = { "Height", "Classification" };
  EXPECT_EQ(o.Missing({ "Intensity", "X" }), missing);
  EXPECT_TRUE(AttributeOverrides::Parse(nullptr, nullptr).Categorical.empty());
}

TEST(AttributePolicy, ANameInBothListsIsAConflict)
{
  const AttributeOverrides o = AttributeOverrides::Parse("A,Intensity,B", "B;Intensity");
  const std::vector<std::string> both = { "Intensity", "B" };
  EXPECT_EQ(o.Conflicts(), both);
}
