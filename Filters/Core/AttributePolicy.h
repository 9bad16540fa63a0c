// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AttributePolicy.h
 * @brief VTK-free rule deciding how a per-point attribute is carried to a new sample
 * on a triangle: CATEGORICAL (the value of one source vertex) or CONTINUOUS (the
 * barycentric blend of the three).
 *
 * Why: a class label, a return number or a scanner id has no meaning between two values
 * (blending ground 2 and building 6 gives 4, "medium vegetation"); intensities, colours,
 * times and heights do. The type alone cannot tell them apart: LAS intensities and
 * colours are integers, and a label may be stored as float.
 *
 * Rule (DefaultAttributeKind), first match wins:
 *  1. the name is in the user's categorical or continuous list (AttributeOverrides);
 *  2. a known categorical name (KnownCategoricalNames(): the LAS/PDAL point attributes
 *     Classification, ReturnNumber, NumberOfReturns, PointSourceId, UserData,
 *     ScannerChannel, ClassificationFlags, ScanDirectionFlag, EdgeOfFlightLine, Class),
 *     compared without case, or an id or label name (IsIdOrLabelName: Id, Ids, Label,
 *     Labels in any case; a name ending in Id, Ids, ID, IDs, Label or Labels after a
 *     lower-case letter or a digit, as PointSourceId or vtkOriginalPointIds; a name
 *     ending in _id, _ids, _label or _labels in any case): CATEGORICAL, whatever the type;
 *  3. a known continuous name (DefaultContinuousNames(): Intensity, Colors, Color, RGB,
 *     RGBA, NIR, Red, Green, Blue, Infrared, ScanAngleRank), compared without case:
 *     CONTINUOUS;
 *  4. an integer type: CATEGORICAL; a floating-point type: CONTINUOUS.
 * User lists compare names exactly (array names are case-sensitive).
 */
#ifndef solt_AttributePolicy_h
#define solt_AttributePolicy_h

#include <string>
#include <vector>

namespace solt
{
enum class AttributeKind
{
  Categorical,
  Continuous
};

/// "categorical" or "continuous".
const char* AttributeKindName(AttributeKind kind);

/// The names of a list separated by ',' or ';' with the blanks around each trimmed;
/// empty names are dropped, a repeated name is kept once (first position).
std::vector<std::string> SplitArrayNames(const std::string& list);

/// Rule 2 and 3's name lists (see the file comment).
const std::vector<std::string>& KnownCategoricalNames();
const std::vector<std::string>& DefaultContinuousNames();

/// True for a name ending in an id or label word (rule 2's suffixes).
bool IsIdOrLabelName(const std::string& name);

/// Rules 2 to 4 for an array called `name` of an integer (`integral`) or floating type.
AttributeKind DefaultAttributeKind(const std::string& name, bool integral);

/// Rule 1: the user's lists.
struct AttributeOverrides
{
  std::vector<std::string> Categorical;
  std::vector<std::string> Continuous;

  /// From the two list strings (SplitArrayNames; null = empty).
  static AttributeOverrides Parse(const char* categorical, const char* continuous);
  /// The names in both lists (in the categorical list's order): an error for the caller.
  std::vector<std::string> Conflicts() const;
  /// The names of both lists that are not in `existing` (in list order).
  std::vector<std::string> Missing(const std::vector<std::string>& existing) const;
  /// The whole rule.
  AttributeKind Kind(const std::string& name, bool integral) const;
};
}

#endif
