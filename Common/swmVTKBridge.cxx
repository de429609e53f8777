// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swmVTKBridge.h"

#include "vtkMessageCollector.h"
#include "vtkSpectralWatermarkAlgorithm.h"

#include "swm/mesh/Geometry.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>

namespace swm
{
namespace bridge
{

bool getFinitePoints(vtkPointSet* mesh, std::vector<Point3>& points, std::string& error)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  points.resize(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    mesh->GetPoint(i, points[i].data());
    for (const double x : points[i])
    {
      if (!std::isfinite(x))
      {
        std::ostringstream message;
        message << "point " << i << " has a coordinate that is not a finite number (" << x << ")";
        error = message.str();
        return false;
      }
    }
  }
  return true;
}

PolygonList getPolygons(vtkPolyData* mesh)
{
  PolygonList polygons;
  vtkCellArray* cells = mesh->GetPolys();
  if (!cells)
  {
    return polygons;
  }
  polygons.offsets.reserve(cells->GetNumberOfCells() + 1);
  polygons.connectivity.reserve(cells->GetNumberOfConnectivityIds());
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    polygons.connectivity.insert(polygons.connectivity.end(), ids, ids + size);
    polygons.offsets.push_back(static_cast<Index>(polygons.connectivity.size()));
  }
  return polygons;
}

void setPoints(vtkPolyData* mesh, const std::vector<Point3>& points, int dataType)
{
  vtkNew<vtkPoints> fresh;
  fresh->SetDataType(dataType);
  fresh->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
  {
    fresh->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  }
  mesh->SetPoints(fresh);
}

std::string describeBadCellIndex(vtkPolyData* mesh)
{
  const vtkIdType points = mesh->GetNumberOfPoints();
  const std::pair<vtkCellArray*, const char*> arrays[] = { { mesh->GetVerts(), "vertex" },
    { mesh->GetLines(), "line" }, { mesh->GetPolys(), "polygon" }, { mesh->GetStrips(), "strip" } };
  for (const auto& [cells, kind] : arrays)
  {
    if (!cells)
    {
      continue;
    }
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      it->GetCurrentCell(size, ids);
      for (vtkIdType k = 0; k < size; ++k)
      {
        if (ids[k] < 0 || ids[k] >= points)
        {
          return std::string(kind) + " " + std::to_string(it->GetCurrentCellId()) +
            " refers to point " + std::to_string(ids[k]) + ", but there are " +
            std::to_string(points) + " points";
        }
      }
    }
  }
  return {};
}

std::string describeMissingPolygons(vtkPolyData* mesh)
{
  if (mesh->GetNumberOfPolys() > 0)
  {
    // Filters reach past their points otherwise; readers and hand-made meshes can hold these.
    return describeBadCellIndex(mesh);
  }
  std::ostringstream message;
  message << "it has no polygons (it has " << mesh->GetNumberOfPoints() << " points, "
          << mesh->GetNumberOfStrips() << " triangle strips, " << mesh->GetNumberOfLines()
          << " lines and " << mesh->GetNumberOfVerts() << " vertex cells)";
  if (mesh->GetNumberOfStrips() > 0)
  {
    message << "; convert the strips to triangles first, for example with vtkTriangleFilter";
  }
  return message.str();
}

std::string describeZeroArea(const std::vector<Point3>& points, const PolygonList& polygons)
{
  if (surfaceArea(points, triangulate(polygons)) > 0.0)
  {
    return {};
  }
  return "its polygons have no area (its points coincide or lie on a line)";
}

Execution execution(vtkSpectralWatermarkAlgorithm* filter, double start, double end)
{
  Execution result;
  result.threads = filter->GetNumberOfThreads();
  result.distribution = filter->GetWorkDistribution();
  result.progress = [filter, start, end](double fraction)
  { return filter->ReportProgress(start + (end - start) * fraction); };
  return result;
}

vtkFieldData* copyWithOwnFieldData(vtkPolyData* output, vtkPolyData* input)
{
  output->ShallowCopy(input);
  vtkNew<vtkFieldData> fields;
  fields->ShallowCopy(input->GetFieldData());
  output->SetFieldData(fields);
  return fields;
}

vtkSmartPointer<vtkIdTypeArray> newIdTypeArray(const char* name, const std::vector<Index>& values)
{
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (size_t i = 0; i < values.size(); ++i)
  {
    array->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(values[i]));
  }
  return array;
}

vtkSmartPointer<vtkDoubleArray> newDoubleArray(const char* name, const std::vector<double>& values)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (size_t i = 0; i < values.size(); ++i)
  {
    array->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  return array;
}

vtkSmartPointer<vtkDoubleArray> newMatrixArray(
  const char* name, const std::vector<std::array<double, 16>>& matrices)
{
  std::vector<double> values;
  for (const std::array<double, 16>& m : matrices)
  {
    values.insert(values.end(), m.begin(), m.end());
  }
  return newDoubleArray(name, values);
}

vtkSmartPointer<vtkStringArray> newStringArray(const char* name, const std::string& value)
{
  auto array = vtkSmartPointer<vtkStringArray>::New();
  array->SetName(name);
  array->InsertNextValue(value);
  return array;
}

std::array<double, 16> getMatrix(vtkDataArray* array, Index which)
{
  std::array<double, 16> matrix{};
  const int components = array->GetNumberOfComponents();
  for (int k = 0; k < 16; ++k)
  {
    const vtkIdType index = static_cast<vtkIdType>(16 * which + k);
    matrix[k] = array->GetComponent(index / components, static_cast<int>(index % components));
  }
  return matrix;
}

std::vector<Index> getIndexArray(vtkDataArray* array)
{
  std::vector<Index> values;
  if (!array || array->GetNumberOfComponents() != 1)
  {
    return values;
  }
  values.resize(array->GetNumberOfTuples());
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    values[i] = static_cast<Index>(std::llround(array->GetComponent(i, 0)));
  }
  return values;
}

bool runInside(vtkAlgorithm* owner, vtkAlgorithm* algorithm, std::string& error)
{
  vtkNew<vtkMessageCollector> messages;
  const bool succeeded = messages->Update(algorithm);
  const std::string warnings = messages->GetWarnings();
  if (!warnings.empty())
  {
    vtkWarningWithObjectMacro(owner, << warnings);
  }
  if (succeeded)
  {
    return true;
  }
  error = messages->GetErrors();
  std::replace(error.begin(), error.end(), '\n', ' ');
  return false;
}

std::string lowercaseExtension(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

} // namespace bridge
} // namespace swm
