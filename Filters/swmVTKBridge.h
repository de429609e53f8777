#ifndef swmVTKBridge_h
#define swmVTKBridge_h

// Conversions between VTK data and the core's types. Private to the module: the filters are
// thin wrappers, and this is the one place that knows both sides.

#include "swm/Types.h"

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkCallbackCommand;
class vtkDataArray;
class vtkFieldData;
class vtkIdTypeArray;
class vtkPointSet;
class vtkPolyData;

namespace swm
{
namespace bridge
{

/// Copies the points; returns false, with `error` set, when a coordinate is NaN or infinite.
bool getFinitePoints(vtkPointSet* mesh, std::vector<Point3>& points, std::string& error);

/// The polygons of `mesh` (its vtkCellArray of polys), in the core's layout.
PolygonList getPolygons(vtkPolyData* mesh);

/// The first cell, in any of the four cell arrays, that names a point the mesh does not have,
/// for an error message; empty when there is none. Some readers pass such indices through.
std::string describeBadCellIndex(vtkPolyData* mesh);

/// Why `mesh` has no usable polygons (none, or cells naming missing points), for an error
/// message; empty when it has some.
std::string describeMissingPolygons(vtkPolyData* mesh);

/// Why the polygons of `mesh` (with `points`, its finite coordinates) span no surface, for an
/// error message; empty when their area is positive.
std::string describeZeroArea(vtkPolyData* mesh, const std::vector<Point3>& points);

/// A vtkIdTypeArray with the given name and values.
vtkSmartPointer<vtkIdTypeArray> newIdTypeArray(const char* name, const std::vector<Index>& values);

/// The values of an integer-valued array (one component), or empty when it is missing.
std::vector<Index> getIndexArray(vtkDataArray* array);

/// An observer for vtkCommand::ErrorEvent that appends each message to `*messages` instead of
/// printing it, so that a wrapping class can report the inner reader's or writer's error.
vtkSmartPointer<vtkCallbackCommand> newErrorCollector(std::string* messages);

/// The file name's extension in lower case, with its dot (".ply"); empty when it has none.
std::string lowercaseExtension(const std::string& path);

} // namespace bridge
} // namespace swm

#endif
