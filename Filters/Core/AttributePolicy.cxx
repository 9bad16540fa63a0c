// SPDX-License-Identifier: BSD-3-Clause
#include "AttributePolicy.h"

#include <algorithm>
#include <cctype>

namespace solt
{
namespace
{
//------------------------------------------------------------------------------
std::string Lower(const std::string& s)
{
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

//------------------------------------------------------------------------------
bool InListIgnoringCase(const std::vector<std::string>& list, const std::string& name)
{
  const std::string lower = Lower(name);
  return std::any_of(
    list.begin(), list.end(), [&](const std::string& s) { return Lower(s) == lower; });
}

//------------------------------------------------------------------------------
bool Contains(const std::vector<std::string>& list, const std::string& name)
{
  return std::find(list.begin(), list.end(), name) != list.end();
}

//------------------------------------------------------------------------------
bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
} // namespace

//------------------------------------------------------------------------------
const char* AttributeKindName(AttributeKind kind)
{
  return kind == AttributeKind::Categorical ? "categorical" : "continuous";
}

//------------------------------------------------------------------------------
std::vector<std::string> SplitArrayNames(const std::string& list)
{
  std::vector<std::string> names;
  std::size_t begin = 0;
  while (begin <= list.size())
  {
    const std::size_t end = std::min(list.find_first_of(",;", begin), list.size());
    std::string name = list.substr(begin, end - begin);
    const auto blank = [](unsigned char c) { return std::isspace(c) != 0; };
    name.erase(name.begin(), std::find_if_not(name.begin(), name.end(), blank));
    name.erase(std::find_if_not(name.rbegin(), name.rend(), blank).base(), name.end());
    if (!name.empty() && !Contains(names, name))
    {
      names.push_back(name);
    }
    begin = end + 1;
  }
  return names;
}

//------------------------------------------------------------------------------
const std::vector<std::string>& KnownCategoricalNames()
{
  static const std::vector<std::string> names = { "Classification", "ReturnNumber",
    "NumberOfReturns", "PointSourceId", "UserData", "ScannerChannel", "ClassificationFlags",
    "ScanDirectionFlag", "EdgeOfFlightLine", "Class" };
  return names;
}

//------------------------------------------------------------------------------
const std::vector<std::string>& DefaultContinuousNames()
{
  static const std::vector<std::string> names = { "Intensity", "Colors", "Color", "RGB", "RGBA",
    "NIR", "Red", "Green", "Blue", "Infrared", "ScanAngleRank" };
  return names;
}

//------------------------------------------------------------------------------
bool IsIdOrLabelName(const std::string& name)
{
  const std::string lower = Lower(name);
  for (const char* word : { "id", "ids", "label", "labels" })
  {
    if (lower == word || EndsWith(lower, std::string("_") + word))
    {
      return true;
    }
  }
  // A camel-case word: "PointSourceId", "vtkOriginalPointIds", "ClusterID", "SegmentLabel".
  for (const char* word : { "Id", "Ids", "ID", "IDs", "Label", "Labels" })
  {
    const std::string w(word);
    if (name.size() > w.size() && EndsWith(name, w))
    {
      const unsigned char before = static_cast<unsigned char>(name[name.size() - w.size() - 1]);
      if (std::islower(before) || std::isdigit(before))
      {
        return true;
      }
    }
  }
  return false;
}

//------------------------------------------------------------------------------
AttributeKind DefaultAttributeKind(const std::string& name, bool integral)
{
  if (InListIgnoringCase(KnownCategoricalNames(), name) || IsIdOrLabelName(name))
  {
    return AttributeKind::Categorical;
  }
  if (InListIgnoringCase(DefaultContinuousNames(), name))
  {
    return AttributeKind::Continuous;
  }
  return integral ? AttributeKind::Categorical : AttributeKind::Continuous;
}

//------------------------------------------------------------------------------
AttributeOverrides AttributeOverrides::Parse(const char* categorical, const char* continuous)
{
  AttributeOverrides o;
  o.Categorical = SplitArrayNames(categorical ? categorical : "");
  o.Continuous = SplitArrayNames(continuous ? continuous : "");
  return o;
}

//------------------------------------------------------------------------------
std::vector<std::string> AttributeOverrides::Conflicts() const
{
  std::vector<std::string> both;
  for (const std::string& name : this->Categorical)
  {
    if (Contains(this->Continuous, name))
    {
      both.push_back(name);
    }
  }
  return both;
}

//------------------------------------------------------------------------------
std::vector<std::string> AttributeOverrides::Missing(const std::vector<std::string>& existing) const
{
  std::vector<std::string> missing;
  for (const auto* list : { &this->Categorical, &this->Continuous })
  {
    for (const std::string& name : *list)
    {
      if (!Contains(existing, name) && !Contains(missing, name))
      {
        missing.push_back(name);
      }
    }
  }
  return missing;
}

//------------------------------------------------------------------------------
AttributeKind AttributeOverrides::Kind(const std::string& name, bool integral) const
{
  if (Contains(this->Categorical, name))
  {
    return AttributeKind::Categorical;
  }
  if (Contains(this->Continuous, name))
  {
    return AttributeKind::Continuous;
  }
  return DefaultAttributeKind(name, integral);
}
}
