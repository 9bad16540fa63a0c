// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTAttributeTransfer.h
 * @brief (private) Point attributes of a triangle soup's source carried to samples on it,
 * typed through vtkArrayDispatch, by the policy of Core/AttributePolicy.h:
 *  - CONTINUOUS: the barycentric blend in double, then cast to a floating type, or
 *    rounded to the nearest integer and clamped to the range of an integer type (a
 *    blended unsigned char colour stays in 0..255);
 *  - CATEGORICAL: the tuple of the sample's dominant vertex (SOLTDominantSources: the
 *    largest barycentric weight, ties to the smallest input point id), the same vertex
 *    for every categorical array of a sample, so tuples that belong together (a return
 *    number and its number of returns) stay a source point's.
 * Both threaded with vtkSMPTools; the result does not depend on the thread count.
 */
#ifndef SOLTAttributeTransfer_h
#define SOLTAttributeTransfer_h

#include "Core/AttributePolicy.h"
#include "Core/TriangleSoup.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayAccessor.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

/// True for the integer VTK types (every numeric type but float and double).
inline bool SOLTIsIntegralType(int vtkType)
{
  return vtkType != VTK_FLOAT && vtkType != VTK_DOUBLE;
}

/// For each sample, the source tuple (input point id) of its dominant vertex.
inline std::vector<vtkIdType> SOLTDominantSources(const solt::TriangleSoup& soup,
  const std::vector<vtkIdType>& original, const solt::SampleSet& samples)
{
  std::vector<vtkIdType> dominant(static_cast<std::size_t>(samples.GetNumberOfSamples()));
  vtkSMPTools::For(0, samples.GetNumberOfSamples(), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      const auto* v = soup.Triangle(samples.Triangle[i]);
      const double* w = &samples.Barycentric[3 * i];
      vtkIdType best = original[v[0]];
      double bestWeight = w[0];
      for (int k = 1; k < 3; ++k)
      {
        const vtkIdType id = original[v[k]];
        if (w[k] > bestWeight || (w[k] == bestWeight && id < best))
        {
          best = id;
          bestWeight = w[k];
        }
      }
      dominant[i] = best;
    }
  });
  return dominant;
}

namespace SOLTAttributeTransferDetail
{
// A blended value in the destination type: floating types by a cast, integer types
// rounded to nearest and clamped to their range (NaN, which integer inputs cannot give,
// to 0). T is double for arrays outside the dispatch list (vtkBitArray): `integral`, lo
// and hi then give the rounding and the range.
template <typename T>
T FromBlend(double x, bool integral, double lo, double hi)
{
  if constexpr (std::is_integral<T>::value)
  {
    if (std::isnan(x))
    {
      return T(0);
    }
    x = std::round(x);
    // The bounds compare in double: 2^63 rounds up from INT64_MAX, so >= catches it.
    if (x <= static_cast<double>(std::numeric_limits<T>::lowest()))
    {
      return std::numeric_limits<T>::lowest();
    }
    if (x >= static_cast<double>(std::numeric_limits<T>::max()))
    {
      return std::numeric_limits<T>::max();
    }
    return static_cast<T>(x);
  }
  else
  {
    if (integral && !std::isnan(x))
    {
      return static_cast<T>(std::max(lo, std::min(hi, std::round(x))));
    }
    return static_cast<T>(x);
  }
}

struct Transfer
{
  const solt::TriangleSoup* Soup;
  const std::vector<vtkIdType>* Original; // soup point -> source array tuple
  const solt::SampleSet* Samples;
  const std::vector<vtkIdType>* Dominant; // sample -> source tuple of the categorical value
  solt::AttributeKind Kind;
  bool Sequential; // arrays outside the dispatch (vtkBitArray packs 8 tuples in a byte)

  template <typename SrcArray, typename DstArray>
  void operator()(SrcArray* src, DstArray* dst) const
  {
    using T = typename vtkDataArrayAccessor<DstArray>::APIType;
    vtkDataArrayAccessor<SrcArray> in(src);
    vtkDataArrayAccessor<DstArray> out(dst);
    const int comps = src->GetNumberOfComponents();
    const bool categorical = this->Kind == solt::AttributeKind::Categorical;
    const bool integral = SOLTIsIntegralType(src->GetDataType());
    const double lo = src->GetDataTypeMin(), hi = src->GetDataTypeMax();
    const std::vector<vtkIdType>& original = *this->Original;
    const std::vector<vtkIdType>& dominant = *this->Dominant;
    const solt::SampleSet& s = *this->Samples;
    const solt::TriangleSoup& soup = *this->Soup;
    auto body = [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType i = b; i < e; ++i)
      {
        if (categorical)
        {
          for (int c = 0; c < comps; ++c)
          {
            out.Set(i, c, static_cast<T>(in.Get(dominant[i], c)));
          }
          continue;
        }
        const auto* v = soup.Triangle(s.Triangle[i]);
        const double* w = &s.Barycentric[3 * i];
        for (int c = 0; c < comps; ++c)
        {
          const double x = w[0] * static_cast<double>(in.Get(original[v[0]], c)) +
            w[1] * static_cast<double>(in.Get(original[v[1]], c)) +
            w[2] * static_cast<double>(in.Get(original[v[2]], c));
          out.Set(i, c, FromBlend<T>(x, integral, lo, hi));
        }
      }
    };
    if (this->Sequential)
    {
      body(0, s.GetNumberOfSamples());
    }
    else
    {
      vtkSMPTools::For(0, s.GetNumberOfSamples(), body);
    }
  }
};
} // namespace SOLTAttributeTransferDetail

/// A new array like src (same type, name, components) with one tuple per sample, by
/// `kind`; `dominant` from SOLTDominantSources.
inline vtkSmartPointer<vtkDataArray> SOLTTransferAttribute(vtkDataArray* src,
  solt::AttributeKind kind, const solt::TriangleSoup& soup, const std::vector<vtkIdType>& original,
  const solt::SampleSet& samples, const std::vector<vtkIdType>& dominant)
{
  auto dst = vtkSmartPointer<vtkDataArray>::Take(src->NewInstance());
  dst->SetName(src->GetName());
  dst->SetNumberOfComponents(src->GetNumberOfComponents());
  for (int c = 0; c < src->GetNumberOfComponents(); ++c)
  {
    if (src->GetComponentName(c))
    {
      dst->SetComponentName(c, src->GetComponentName(c));
    }
  }
  dst->SetNumberOfTuples(samples.GetNumberOfSamples());
  SOLTAttributeTransferDetail::Transfer transfer{ &soup, &original, &samples, &dominant, kind,
    false };
  using Dispatcher = vtkArrayDispatch::Dispatch2SameValueType;
  if (!Dispatcher::Execute(src, dst.Get(), transfer))
  {
    transfer.Sequential = true; // arrays outside the dispatch list: through vtkDataArray
    transfer(src, dst.Get());
  }
  return dst;
}

#endif
