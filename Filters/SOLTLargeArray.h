// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTLargeArray.h
 * @brief (private) VTK arrays whose storage comes from solt::AllocateLarge (huge pages for
 * big buffers, Core/LargeAllocator.h), owned and freed by VTK: at millions of points the
 * page faults of ordinary arrays alone cost tenths of a second.
 */
#ifndef SOLTLargeArray_h
#define SOLTLargeArray_h

#include "Core/LargeAllocator.h"

#include "vtkAbstractArray.h"
#include "vtkSmartPointer.h"

#include <algorithm>

/// Gives array room for tuples x components values (contents undefined).
template <typename ArrayT>
void SOLTAllocateLarge(ArrayT* array, vtkIdType tuples, int components)
{
  using T = typename ArrayT::ValueType;
  const vtkIdType values = tuples * components;
  T* storage = static_cast<T*>(
    solt::AllocateLarge(sizeof(T) * static_cast<std::size_t>(std::max<vtkIdType>(values, 1))));
  array->SetNumberOfComponents(components);
  array->SetArray(storage, values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
}

/// A new array of tuples x components values on a large allocation.
template <typename ArrayT>
vtkSmartPointer<ArrayT> SOLTLargeArray(vtkIdType tuples, int components)
{
  auto array = vtkSmartPointer<ArrayT>::New();
  SOLTAllocateLarge(array.Get(), tuples, components);
  return array;
}

#endif
