// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTAttributeTransfer.h
 * @brief (private) Point attributes of a triangle soup's source carried to samples on it,
 * typed through vtkArrayDispatch: floating-point arrays interpolated barycentrically (in
 * double, then cast to the array's type), every other array taken from the vertex of the
 * largest barycentric weight (ids, labels, categories are never blended).
 */
#ifndef SOLTAttributeTransfer_h
#define SOLTAttributeTransfer_h

#include "Core/TriangleSoup.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayAccessor.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <vector>

namespace SOLTAttributeTransferDetail
{
struct Transfer
{
  const solt::TriangleSoup* Soup;
  const std::vector<vtkIdType>* Original; // soup point -> source array tuple
  const solt::SampleSet* Samples;

  template <typename SrcArray, typename DstArray>
  void operator()(SrcArray* src, DstArray* dst) const
  {
    using T = typename vtkDataArrayAccessor<DstArray>::APIType;
    vtkDataArrayAccessor<SrcArray> in(src);
    vtkDataArrayAccessor<DstArray> out(dst);
    const int comps = src->GetNumberOfComponents();
    const bool blend = src->GetDataType() == VTK_FLOAT || src->GetDataType() == VTK_DOUBLE;
    const std::vector<vtkIdType>& original = *this->Original;
    const solt::SampleSet& s = *this->Samples;
    const solt::TriangleSoup& soup = *this->Soup;
    vtkSMPTools::For(0, s.GetNumberOfSamples(), [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType i = b; i < e; ++i)
      {
        const auto* v = soup.Triangle(s.Triangle[i]);
        const double* w = &s.Barycentric[3 * i];
        if (!blend)
        {
          const int k = (w[0] >= w[1] && w[0] >= w[2]) ? 0 : (w[1] >= w[2] ? 1 : 2);
          for (int c = 0; c < comps; ++c)
          {
            out.Set(i, c, static_cast<T>(in.Get(original[v[k]], c)));
          }
          continue;
        }
        for (int c = 0; c < comps; ++c)
        {
          const double x = w[0] * static_cast<double>(in.Get(original[v[0]], c)) +
            w[1] * static_cast<double>(in.Get(original[v[1]], c)) +
            w[2] * static_cast<double>(in.Get(original[v[2]], c));
          out.Set(i, c, static_cast<T>(x));
        }
      }
    });
  }
};
} // namespace SOLTAttributeTransferDetail

/// A new array like src (same type, name, components) with one tuple per sample.
inline vtkSmartPointer<vtkDataArray> SOLTTransferAttribute(vtkDataArray* src,
  const solt::TriangleSoup& soup, const std::vector<vtkIdType>& original,
  const solt::SampleSet& samples)
{
  auto dst = vtkSmartPointer<vtkDataArray>::Take(src->NewInstance());
  dst->SetName(src->GetName());
  dst->SetNumberOfComponents(src->GetNumberOfComponents());
  dst->SetNumberOfTuples(samples.GetNumberOfSamples());
  SOLTAttributeTransferDetail::Transfer transfer{ &soup, &original, &samples };
  using Dispatcher = vtkArrayDispatch::Dispatch2SameValueType;
  if (!Dispatcher::Execute(src, dst.Get(), transfer))
  {
    transfer(src, dst.Get()); // arrays outside the dispatch list: through vtkDataArray
  }
  return dst;
}

#endif
