#include "swmVTKBridge.h"

#include "swm/Geometry.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkIdTypeArray.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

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
  message << "the mesh has no polygons (it has " << mesh->GetNumberOfPoints() << " points, "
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
  if (surfaceArea(points, triangulate(getPolygons(mesh))) > 0.0)
  {
    return {};
  }
  return "its polygons have no area (its points coincide or lie on a line)";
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

namespace
{
void appendError(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* messages = static_cast<std::string*>(clientData);
  std::string text = callData ? static_cast<const char*>(callData) : "unknown error";
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  // Drop VTK's decorations: an "ERROR: In file, line N" line, then "vtkClassName (0x...): ".
  for (const char* header : { "ERROR: In ", "Warning: In ", "Generic Warning: In " })
  {
    if (text.rfind(header, 0) == 0 && text.find('\n') != std::string::npos)
    {
      text.erase(0, text.find('\n') + 1);
    }
  }
  const size_t address = text.find(" (0x");
  const size_t colon = text.find("): ");
  if (address != std::string::npos && colon != std::string::npos && address < colon &&
    text.find(' ') == address)
  {
    text.erase(0, colon + 3);
  }
  *messages += (messages->empty() ? "" : " ") + text;
}
} // namespace

vtkSmartPointer<vtkCallbackCommand> newErrorCollector(std::string* messages)
{
  auto command = vtkSmartPointer<vtkCallbackCommand>::New();
  command->SetCallback(appendError);
  command->SetClientData(messages);
  return command;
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
