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
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"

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

namespace
{

/// Copies the `n` points of `xyz` (3 values each); false at the first point with a coordinate that
/// is not finite, which `bad` and `value` then give.
template <typename Value>
bool copyFinite(
  const Value* xyz, vtkIdType n, std::vector<Point3>& points, vtkIdType& bad, double& value)
{
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      const double x = static_cast<double>(xyz[3 * i + a]);
      if (!std::isfinite(x))
      {
        bad = i;
        value = x;
        return false;
      }
      points[i][a] = x;
    }
  }
  return true;
}

/// Whether every id of a cell array's connectivity lies in [0, points).
bool idsWithin(vtkDataArray* ids, vtkIdType points)
{
  const auto within = [points](const auto* begin, const auto* end)
  { return std::all_of(begin, end, [points](auto id) { return id >= 0 && id < points; }); };
  const vtkIdType n = ids->GetNumberOfTuples();
  if (auto* wide = vtkTypeInt64Array::FastDownCast(ids))
  {
    return within(wide->GetPointer(0), wide->GetPointer(0) + n);
  }
  if (auto* narrow = vtkTypeInt32Array::FastDownCast(ids))
  {
    return within(narrow->GetPointer(0), narrow->GetPointer(0) + n);
  }
  return false; // another storage: the cells one by one decide
}

/// Copies a cell array's offsets or connectivity into the core's indices.
void copyIds(vtkDataArray* ids, std::vector<Index>& to)
{
  to.resize(static_cast<size_t>(ids->GetNumberOfTuples()));
  if (auto* wide = vtkTypeInt64Array::FastDownCast(ids))
  {
    std::copy(wide->GetPointer(0), wide->GetPointer(0) + to.size(), to.begin());
  }
  else if (auto* narrow = vtkTypeInt32Array::FastDownCast(ids))
  {
    std::copy(narrow->GetPointer(0), narrow->GetPointer(0) + to.size(), to.begin());
  }
  else
  {
    for (size_t i = 0; i < to.size(); ++i)
    {
      to[i] = static_cast<Index>(ids->GetComponent(static_cast<vtkIdType>(i), 0));
    }
  }
}

} // namespace

bool getFinitePoints(vtkPointSet* mesh, std::vector<Point3>& points, std::string& error)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  points.resize(n);
  vtkIdType bad = -1;
  double value = 0.0;
  // Straight from the array where it is plain floats or doubles, as readers make it: a call per
  // point is most of the time of reading a scan.
  vtkDataArray* data = n > 0 ? mesh->GetPoints()->GetData() : nullptr;
  auto* floats = vtkFloatArray::FastDownCast(data);
  auto* doubles = vtkDoubleArray::FastDownCast(data);
  bool finite = true;
  if (floats && floats->GetNumberOfComponents() == 3)
  {
    finite = copyFinite(floats->GetPointer(0), n, points, bad, value);
  }
  else if (doubles && doubles->GetNumberOfComponents() == 3)
  {
    finite = copyFinite(doubles->GetPointer(0), n, points, bad, value);
  }
  else
  {
    for (vtkIdType i = 0; i < n && finite; ++i)
    {
      mesh->GetPoint(i, points[i].data());
      for (const double x : points[i])
      {
        if (finite && !std::isfinite(x))
        {
          finite = false;
          bad = i;
          value = x;
        }
      }
    }
  }
  if (!finite)
  {
    std::ostringstream message;
    message << "point " << bad << " has a coordinate that is not a finite number (" << value << ")";
    error = message.str();
    return false;
  }
  return true;
}

PolygonList getPolygons(vtkPolyData* mesh)
{
  PolygonList polygons;
  vtkCellArray* cells = mesh->GetPolys();
  if (!cells || cells->GetNumberOfCells() == 0)
  {
    return polygons;
  }
  // The core's layout is vtkCellArray's own: offsets, then connectivity.
  copyIds(cells->GetOffsetsArray(), polygons.offsets);
  copyIds(cells->GetConnectivityArray(), polygons.connectivity);
  return polygons;
}

void setPoints(vtkPolyData* mesh, const std::vector<Point3>& points, int dataType)
{
  vtkNew<vtkPoints> fresh;
  fresh->SetDataType(dataType);
  fresh->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  // Straight into the array where it is plain floats or doubles: a call per point is most of
  // the time of publishing a scan.
  vtkDataArray* data = fresh->GetData();
  if (auto* floats = vtkFloatArray::FastDownCast(data))
  {
    float* xyz = floats->GetPointer(0);
    for (size_t i = 0; i < points.size(); ++i)
    {
      for (int a = 0; a < 3; ++a)
      {
        xyz[3 * i + a] = static_cast<float>(points[i][a]);
      }
    }
  }
  else if (auto* doubles = vtkDoubleArray::FastDownCast(data))
  {
    static_assert(sizeof(Point3) == 3 * sizeof(double), "points are packed triples");
    if (!points.empty())
    {
      std::copy(
        points.front().data(), points.front().data() + 3 * points.size(), doubles->GetPointer(0));
    }
  }
  else
  {
    for (size_t i = 0; i < points.size(); ++i)
    {
      fresh->SetPoint(static_cast<vtkIdType>(i), points[i].data());
    }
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
    if (!cells || cells->GetNumberOfConnectivityIds() == 0)
    {
      continue;
    }
    // All the ids at once first (not VTK's cached range, which an edit of the cells may leave
    // stale); the cells one by one only to name the bad one.
    if (idsWithin(cells->GetConnectivityArray(), points))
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

std::string describeZeroArea(vtkPolyData* mesh, const std::vector<Point3>& points)
{
  const std::string none = "its polygons have no area (its points coincide or lie on a line)";
  vtkCellArray* cells = mesh->GetPolys();
  if (!cells)
  {
    return none;
  }
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    for (vtkIdType k = 1; k + 1 < size; ++k)
    {
      if (triangleArea(points, { ids[0], ids[k], ids[k + 1] }) > 0.0)
      {
        return {};
      }
    }
  }
  return none;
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
