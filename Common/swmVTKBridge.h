// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmVTKBridge_h
#define swmVTKBridge_h

// Conversions between VTK data and the core's types, for the modules' filters and readers. Not
// installed: the filters are thin wrappers, and this is the one place that knows both sides.

#include "swm/Parallel.h"
#include "swm/Types.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <array>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkDoubleArray;
class vtkFieldData;
class vtkIdTypeArray;
class vtkPointSet;
class vtkPolyData;
class vtkSpectralWatermarkAlgorithm;
class vtkStringArray;

namespace swm
{
namespace bridge
{

/// Copies the points; returns false, with `error` set, when a coordinate is NaN or infinite.
bool getFinitePoints(vtkPointSet* mesh, std::vector<Point3>& points, std::string& error);

/// The polygons of `mesh` (its vtkCellArray of polys), in the core's layout.
PolygonList getPolygons(vtkPolyData* mesh);

/// Replaces the points of `mesh` by `points`, stored as `dataType` (VTK_FLOAT or VTK_DOUBLE).
void setPoints(vtkPolyData* mesh, const std::vector<Point3>& points, int dataType = VTK_DOUBLE);

/// The first cell, in any of the four cell arrays, that names a point the mesh does not have,
/// for an error message; empty when there is none. Some readers pass such indices through.
std::string describeBadCellIndex(vtkPolyData* mesh);

/// Why `mesh` has no usable polygons (none, or cells naming missing points), for an error
/// message; empty when it has some.
std::string describeMissingPolygons(vtkPolyData* mesh);

/// Why the polygons of `mesh` over `points` (its points, as getFinitePoints() gives them) span
/// no surface, for an error message; empty when their area is positive. Stops at the first
/// triangle of a fan with an area, so it costs nothing on a usable mesh.
std::string describeZeroArea(vtkPolyData* mesh, const std::vector<Point3>& points);

/// The filter's thread count and progress for the core: the core's progress from 0 to 1 is
/// reported as the filter's from `start` to `end`, and an abort of the filter stops the core.
Execution execution(vtkSpectralWatermarkAlgorithm* filter, double start = 0.0, double end = 1.0);

/// `output` becomes a shallow copy of `input` with field data of its own (a shallow copy of the
/// input's), so that arrays added to it never show in the input; returns that field data.
vtkFieldData* copyWithOwnFieldData(vtkPolyData* output, vtkPolyData* input);

/// A vtkIdTypeArray with the given name and values.
vtkSmartPointer<vtkIdTypeArray> newIdTypeArray(const char* name, const std::vector<Index>& values);

/// A vtkDoubleArray with the given name and values, one component.
vtkSmartPointer<vtkDoubleArray> newDoubleArray(const char* name, const std::vector<double>& values);

/// A vtkDoubleArray with the given name and the matrices' values, 16 a matrix, row-major.
vtkSmartPointer<vtkDoubleArray> newMatrixArray(
  const char* name, const std::vector<std::array<double, 16>>& matrices);

/// A vtkStringArray with the given name and one value.
vtkSmartPointer<vtkStringArray> newStringArray(const char* name, const std::string& value);

/// Matrix `which` of an array of row-major 4x4 matrices (16 values each, in any tuple layout).
std::array<double, 16> getMatrix(vtkDataArray* array, Index which = 0);

/// The values of an integer-valued array (one component), or empty when it is missing.
std::vector<Index> getIndexArray(vtkDataArray* array);

/**
 * Runs a VTK algorithm inside one of ours (`owner`): true when it succeeded. Otherwise `error`
 * holds its errors on one line ("<class> failed" when it gave none). Its warnings become the
 * owner's.
 */
bool runInside(vtkAlgorithm* owner, vtkAlgorithm* algorithm, std::string& error);

/// The file name's extension in lower case, with its dot (".ply"); empty when it has none.
std::string lowercaseExtension(const std::string& path);

} // namespace bridge
} // namespace swm

#endif
