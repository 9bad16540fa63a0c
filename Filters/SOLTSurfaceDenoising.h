// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTSurfaceDenoising.h
 * @brief (private) vtkSOLTSurface's optional denoising stage: runs solt::Denoising
 * (Core/Denoising.h) on the finite points and their neighbourhoods, then gives the output
 * its denoised points (a new vtkPoints in the input's precision), the point array
 * `DenoiseDisplacement` (float, the length of each point's move) and the field array
 * `DenoiseNoiseScale` (double, the input's noise scale, Denoising::GetInputNoiseScale;
 * vtkBlueNoiseResampler's projection of the samples reads it).
 */
#ifndef SOLTSurfaceDenoising_h
#define SOLTSurfaceDenoising_h

#include "Core/Denoising.h"
#include "Core/Stopwatch.h"

#include "SOLTExecution.h"
#include "SOLTFinitePoints.h"
#include "SOLTLargeArray.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <memory>
#include <string>

class SOLTSurfaceDenoising
{
public:
  /// Off: every method is a no-op and Positions() gives the finite points unchanged.
  /// On: the output gets a zero `DenoiseDisplacement` array at once, so every early
  /// return of the filter still carries it.
  SOLTSurfaceDenoising(bool on, vtkPolyData* output)
    : On(on)
  {
    if (on)
    {
      this->Displacement->SetName("DenoiseDisplacement");
      SOLTAllocateLarge(this->Displacement.Get(), output->GetNumberOfPoints(), 1);
      this->Displacement->Fill(0.0);
      output->GetPointData()->AddArray(this->Displacement);
    }
  }

  /// Moves the points (progress p0 to p1); *seconds gets the time. False on abort.
  bool Run(vtkAlgorithm* self, const SOLTFinitePoints& finite, const solt::Neighborhoods& nbrs,
    const std::uint8_t* excluded, const solt::DenoisingOptions& options, double p0, double p1,
    double* seconds)
  {
    if (!this->On)
    {
      return true;
    }
    solt::Stopwatch clock;
    auto silent = [](const std::string&) {};
    this->Core.reset(new solt::Denoising(finite.XYZ.data(),
      static_cast<solt::Index>(finite.GetNumberOfPoints()), nbrs, excluded, options));
    const bool ok = this->Core->Run(SOLTExecution(self, silent, silent), p0, p1);
    *seconds = clock.Seconds();
    return ok;
  }

  /// The points to triangulate (translated by finite.Center, compact order).
  const double* Positions(const SOLTFinitePoints& finite) const
  {
    return this->Core ? this->Core->GetPositions().data() : finite.XYZ.data();
  }

  /// The denoised points replace the output's (points that did not move, and NaN/Inf
  /// points, keep their input coordinates exactly) and the displacement array is filled.
  void SetOutputPoints(vtkPolyData* output, vtkPoints* input, const SOLTFinitePoints& finite)
  {
    if (!this->Core)
    {
      return;
    }
    vtkNew<vtkPoints> points;
    points->SetDataType(input->GetDataType());
    points->DeepCopy(input);
    const double* xyz = this->Core->GetPositions().data();
    float* displacement = this->Displacement->GetPointer(0);
    for (vtkIdType i = 0; i < finite.GetNumberOfPoints(); ++i)
    {
      const double* x = xyz + 3 * i;
      const double* x0 = finite.XYZ.data() + 3 * i;
      if (x[0] == x0[0] && x[1] == x0[1] && x[2] == x0[2])
      {
        continue; // not moved: the input's coordinates, bit for bit
      }
      points->SetPoint(finite.Original[i], x[0] + finite.Center[0], x[1] + finite.Center[1],
        x[2] + finite.Center[2]);
      displacement[finite.Original[i]] =
        static_cast<float>(this->Core->GetDisplacement(static_cast<solt::Index>(i)));
    }
    output->SetPoints(points);
    vtkNew<vtkDoubleArray> noise;
    noise->SetName("DenoiseNoiseScale");
    noise->InsertNextValue(this->Core->GetInputNoiseScale());
    output->GetFieldData()->AddArray(noise);
  }

  /// Points fitted one-sidedly at a crease (0 when off).
  solt::Index GetNumberOfCreasePoints() const
  {
    return this->Core ? this->Core->GetNumberOfCreasePoints() : 0;
  }

private:
  bool On;
  std::unique_ptr<solt::Denoising> Core;
  vtkNew<vtkFloatArray> Displacement;
};

#endif
