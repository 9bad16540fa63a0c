// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTGlobalKeys.h
 * @brief (private) The global keys of a rank's soup points and triangles, for the
 * distributed feature stages (Filters/Core/DistributedFeatures.h): the ids one process
 * gives them.
 */
#ifndef SOLTGlobalKeys_h
#define SOLTGlobalKeys_h

#include "Core/Communicator.h"
#include "SOLTPolyDataSoup.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cstdint>
#include <vector>

// The global keys of this rank's soup points and triangles (the ids one process gives
// them): the input's GlobalIds (points; cells for the triangles) when it has them, else
// the ranks' ids in rank order. A polygon's fan triangles follow its key. Collective.
inline bool SOLTGlobalKeys(solt::Communicator& comm, vtkPolyData* input, const SOLTPolyDataSoup& gathered,
  std::vector<std::int64_t>& points, std::vector<std::int64_t>& triangles)
{
  std::int64_t counts[2] = { input->GetNumberOfPoints(), input->GetNumberOfCells() };
  solt::Bytes mine;
  solt::AppendBytes(mine, counts, 2);
  std::vector<solt::Bytes> all;
  if (!comm.AllGather(mine, all))
  {
    return false;
  }
  std::int64_t offset[2] = { 0, 0 };
  for (int r = 0; r < comm.GetRank(); ++r)
  {
    solt::ByteReader reader(all[r]);
    offset[0] += reader.Read<std::int64_t>();
    offset[1] += reader.Read<std::int64_t>();
  }
  vtkDataArray* pointIds = input->GetPointData()->GetGlobalIds();
  vtkDataArray* cellIds = input->GetCellData()->GetGlobalIds();
  const solt::TriangleSoup& soup = gathered.Soup;
  points.resize(static_cast<std::size_t>(soup.GetNumberOfPoints()));
  for (std::size_t p = 0; p < points.size(); ++p)
  {
    const vtkIdType id = gathered.Original[p];
    points[p] = pointIds ? static_cast<std::int64_t>(pointIds->GetTuple1(id)) : offset[0] + id;
  }
  triangles.resize(static_cast<std::size_t>(soup.GetNumberOfTriangles()));
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const std::int64_t cell = soup.SourceCell[t];
    const std::int64_t key =
      cellIds ? static_cast<std::int64_t>(cellIds->GetTuple1(cell)) : offset[1] + cell;
    const std::int64_t fan = t > 0 && soup.SourceCell[t - 1] == cell
      ? (triangles[t - 1] & 63) + 1 : 0;
    triangles[t] = key * 64 + std::min<std::int64_t>(fan, 63);
  }
  return true;
}

#endif
