// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshAttack.h"

#include "swmAttackTable.h"
#include "swmVTKBridge.h"

#include "swm/attacks/Attacks.h"
#include "swm/attacks/SignedDistance.h"
#include "swm/mesh/Geometry.h"
#include "swm/metrics/SurfaceDistance.h"

#include "vtkButterflySubdivisionFilter.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCleanPolyData.h"
#include "vtkClipPolyData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLinearSubdivisionFilter.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkObjectFactory.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkQuadricDecimation.h"
#include "vtkSmartPointer.h"
#include "vtkTriangle.h"
#include "vtkTriangleFilter.h"
#include "vtkWindowedSincPolyDataFilter.h"

#include <algorithm>
#include <cstdint>
#include <vector>

vtkStandardNewMacro(vtkMeshAttack);

namespace
{

/// The input with only triangles, which decimation and subdivision need.
vtkSmartPointer<vtkPolyData> triangles(vtkPolyData* input)
{
  auto filter = vtkSmartPointer<vtkTriangleFilter>::New();
  filter->SetInputData(input);
  filter->PassVertsOff();
  filter->PassLinesOff();
  filter->Update();
  vtkSmartPointer<vtkPolyData> result = filter->GetOutput();
  return result;
}

/// The plane offset along `direction` beyond which `fraction` of the area lies.
double cropOffset(vtkPolyData* mesh, const double direction[3], double fraction)
{
  std::vector<std::pair<double, double>> projected; // (centroid projection, area)
  double total = 0.0;
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    double a[3], b[3], c[3];
    mesh->GetPoint(ids[0], a);
    for (vtkIdType k = 1; k + 1 < size; ++k)
    {
      mesh->GetPoint(ids[k], b);
      mesh->GetPoint(ids[k + 1], c);
      const double area = vtkTriangle::TriangleArea(a, b, c);
      const double projection =
        ((a[0] + b[0] + c[0]) * direction[0] + (a[1] + b[1] + c[1]) * direction[1] +
          (a[2] + b[2] + c[2]) * direction[2]) /
        3.0;
      projected.emplace_back(projection, area);
      total += area;
    }
  }
  std::sort(projected.begin(), projected.end());
  double removed = 0.0;
  for (auto p = projected.rbegin(); p != projected.rend(); ++p)
  {
    removed += p->second;
    if (removed >= fraction * total)
    {
      return p->first;
    }
  }
  return projected.empty() ? 0.0 : projected.front().first;
}

/// The points after an attack that moves points only; `matrix` is the similarity's.
std::vector<swm::Point3> movedPoints(
  vtkMeshAttack* attack, vtkPolyData* input, const swm::SurfaceMesh& mesh, swm::Matrix4& matrix)
{
  const std::uint64_t seed = static_cast<std::uint64_t>(attack->GetSeed());
  switch (attack->GetAttackType())
  {
    case vtkMeshAttack::NOISE:
      return swm::addNoise(mesh.points, attack->GetAmplitude(),
        attack->GetNoiseDistribution() == vtkMeshAttack::GAUSSIAN ? swm::NoiseDistribution::Gaussian
                                                                  : swm::NoiseDistribution::Uniform,
        seed);
    case vtkMeshAttack::SMOOTHING:
      return swm::umbrellaSmoothing(mesh.points,
        swm::MeshGraph::fromPolygons(mesh.points, mesh.polygons), attack->GetLambda(),
        attack->GetIterations());
    case vtkMeshAttack::QUANTIZATION:
      return swm::quantize(mesh.points, attack->GetQuantizationBits());
    default:
      if (attack->GetMinimumScale() > attack->GetMaximumScale())
      {
        throw swm::Error("MinimumScale exceeds MaximumScale");
      }
      matrix = swm::randomSimilarity(seed, attack->GetMinimumScale(), attack->GetMaximumScale(),
        attack->GetTranslationFraction() * input->GetLength());
      return swm::transformPoints(mesh.points, matrix);
  }
}

/// The VTK filter, set up, of an attack that makes new cells: simplification, subdivision,
/// windowed-sinc smoothing or crop. `input` becomes what it runs on.
vtkSmartPointer<vtkPolyDataAlgorithm> remeshingFilter(
  vtkMeshAttack* attack, vtkSmartPointer<vtkPolyData>& input)
{
  switch (attack->GetAttackType())
  {
    case vtkMeshAttack::SIMPLIFICATION:
    {
      auto decimate = vtkSmartPointer<vtkQuadricDecimation>::New();
      decimate->SetTargetReduction(attack->GetTargetReduction());
      input = triangles(input);
      return decimate;
    }
    case vtkMeshAttack::SUBDIVISION:
    {
      input = triangles(input);
      if (attack->GetSubdivisionScheme() == vtkMeshAttack::LOOP)
      {
        auto loop = vtkSmartPointer<vtkLoopSubdivisionFilter>::New();
        loop->SetNumberOfSubdivisions(1);
        return loop;
      }
      vtkSmartPointer<vtkInterpolatingSubdivisionFilter> interpolating;
      if (attack->GetSubdivisionScheme() == vtkMeshAttack::LINEAR)
      {
        interpolating = vtkSmartPointer<vtkLinearSubdivisionFilter>::New();
      }
      else
      {
        interpolating = vtkSmartPointer<vtkButterflySubdivisionFilter>::New();
      }
      interpolating->SetNumberOfSubdivisions(1);
      return interpolating;
    }
    case vtkMeshAttack::WINDOWED_SINC_SMOOTHING:
    {
      auto smooth = vtkSmartPointer<vtkWindowedSincPolyDataFilter>::New();
      smooth->SetNumberOfIterations(attack->GetSincIterations());
      smooth->SetPassBand(attack->GetPassBand());
      smooth->NormalizeCoordinatesOn();
      smooth->BoundarySmoothingOff();
      smooth->FeatureEdgeSmoothingOff();
      smooth->NonManifoldSmoothingOn();
      return smooth;
    }
    default:
    {
      // A direction uniform on the sphere, from the seed.
      const swm::Matrix4 rotation =
        swm::randomSimilarity(static_cast<std::uint64_t>(attack->GetSeed()), 1.0, 1.0, 0.0);
      const double direction[3] = { rotation[0], rotation[4], rotation[8] };
      auto plane = vtkSmartPointer<vtkPlane>::New();
      plane->SetNormal(direction[0], direction[1], direction[2]);
      const double offset = cropOffset(input, direction, attack->GetCropFraction());
      plane->SetOrigin(offset * direction[0], offset * direction[1], offset * direction[2]);
      auto clip = vtkSmartPointer<vtkClipPolyData>::New();
      clip->SetClipFunction(plane);
      clip->InsideOutOn(); // keep the side below the plane
      return clip;
    }
  }
}

/// The signed distance grid of `mesh` as image data, for contouring.
vtkSmartPointer<vtkImageData> distanceImage(const swm::DistanceGrid& grid)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(static_cast<int>(grid.dimensions[0]), static_cast<int>(grid.dimensions[1]),
    static_cast<int>(grid.dimensions[2]));
  image->SetOrigin(grid.origin.data());
  image->SetSpacing(grid.spacing, grid.spacing, grid.spacing);
  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetName("SignedDistance");
  values->SetNumberOfValues(static_cast<vtkIdType>(grid.values.size()));
  std::copy(grid.values.begin(), grid.values.end(), values->GetPointer(0));
  image->GetPointData()->SetScalars(values);
  return image;
}

/// The level set's cells whose vertices all lie within `farthest` of the open input `mesh`.
/// Where the input is open its signed distance flips sign across the holes, and the level set
/// closes them with sheets; a clip would interpolate new vertices whose true distance is
/// larger, so whole cells are dropped.
vtkSmartPointer<vtkPolyData> nearCells(
  vtkPolyData* surface, const swm::SurfaceMesh& mesh, double farthest)
{
  std::vector<swm::Point3> points;
  std::string error;
  swm::bridge::getFinitePoints(surface, points, error);
  const std::vector<double> distance = swm::distancesToSurface(points, mesh);
  auto kept = vtkSmartPointer<vtkCellArray>::New();
  auto cells = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    cells->GetCurrentCell(size, ids);
    if (std::all_of(ids, ids + size, [&](vtkIdType id) { return distance[id] <= farthest; }))
    {
      kept->InsertNextCell(size, ids);
    }
  }
  auto near = vtkSmartPointer<vtkPolyData>::New();
  near->SetPoints(surface->GetPoints());
  near->SetPolys(kept);
  return near;
}

} // namespace

//------------------------------------------------------------------------------
vtkMeshAttack::vtkMeshAttack()
  : vtkSpectralWatermarkAlgorithm("attack", "The attack")
{
}

//------------------------------------------------------------------------------
std::string vtkMeshAttack::SelectAttack(const char* name)
{
  try
  {
    // The name outlives the call: GCC 14 takes a reference returned from a temporary argument
    // for a dangling one.
    const std::string attackName = name ? name : "";
    const swm::bridge::AttackDescription& attack = swm::bridge::attackNamed(attackName);
    this->SetAttackType(attack.type);
    for (const swm::bridge::AttackParameter& parameter : attack.parameters)
    {
      parameter.set(this, parameter.defaultValue());
    }
  }
  catch (const swm::Error& e)
  {
    return e.what();
  }
  return {};
}

//------------------------------------------------------------------------------
std::string vtkMeshAttack::SetAttackParameter(const char* name, const char* value)
{
  const swm::bridge::AttackDescription& attack = swm::bridge::attackOfType(this->AttackType);
  const swm::bridge::AttackParameter* parameter = attack.parameter(name ? name : "");
  if (!parameter)
  {
    return "'" + std::string(name ? name : "") + "' is not a parameter of " + attack.name +
      "; its parameters are " + attack.parameterNames();
  }
  try
  {
    parameter->set(this, parameter->parse(value ? value : "", attack.name));
  }
  catch (const swm::Error& e)
  {
    return e.what();
  }
  return {};
}

//------------------------------------------------------------------------------
std::string vtkMeshAttack::SetAttackParameter(const char* name, double value)
{
  const swm::bridge::AttackDescription& attack = swm::bridge::attackOfType(this->AttackType);
  const swm::bridge::AttackParameter* parameter = attack.parameter(name ? name : "");
  return this->SetAttackParameter(
    name, parameter ? parameter->format(value).c_str() : std::to_string(value).c_str());
}

//------------------------------------------------------------------------------
std::string vtkMeshAttack::GetAttackTableHelp()
{
  return swm::bridge::attackHelp();
}

//------------------------------------------------------------------------------
int vtkMeshAttack::GetInputPortKeptByOutput(int outputPort)
{
  const bool movesPoints = this->AttackType == NOISE || this->AttackType == SMOOTHING ||
    this->AttackType == QUANTIZATION || this->AttackType == SIMILARITY;
  return outputPort == 0 && movesPoints ? 0 : -1;
}

//------------------------------------------------------------------------------
int vtkMeshAttack::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  // Every attack is defined on surfaces: points, lines or strips alone are refused.
  swm::SurfaceMesh mesh;
  if (!this->ReadSurface(input, "input", mesh))
  {
    return 0;
  }
  switch (this->AttackType)
  {
    case NOISE:
    case SMOOTHING:
    case QUANTIZATION:
    case SIMILARITY:
      return this->MovePoints(input, mesh, output);
    case IMPLICIT_REMESHING:
      return this->Remesh(mesh, output);
    default:
      return this->MakeNewCells(input, output);
  }
}

//------------------------------------------------------------------------------
int vtkMeshAttack::MovePoints(vtkPolyData* input, const swm::SurfaceMesh& mesh, vtkPolyData* output)
{
  swm::Matrix4 matrix{};
  const std::vector<swm::Point3> attacked = movedPoints(this, input, mesh, matrix);
  vtkFieldData* fields = swm::bridge::copyWithOwnFieldData(output, input);
  swm::bridge::setPoints(output, attacked, input->GetPoints()->GetDataType());
  if (this->AttackType == SIMILARITY)
  {
    fields->AddArray(swm::bridge::newMatrixArray("AttackMatrix", { matrix }));
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMeshAttack::MakeNewCells(vtkPolyData* input, vtkPolyData* output)
{
  vtkSmartPointer<vtkPolyData> source = input;
  vtkSmartPointer<vtkPolyDataAlgorithm> filter = remeshingFilter(this, source);
  filter->SetInputData(source);
  std::string error;
  if (!swm::bridge::runInside(this, filter, error))
  {
    return this->Fail(std::string(filter->GetClassName()) + " failed: " + error);
  }
  if (filter->GetOutput()->GetNumberOfPoints() == 0)
  {
    return this->Fail("nothing of the mesh is left");
  }
  output->ShallowCopy(filter->GetOutput());
  return 1;
}

//------------------------------------------------------------------------------
int vtkMeshAttack::Remesh(const swm::SurfaceMesh& mesh, vtkPolyData* output)
{
  const double spacing = swm::remeshingSpacing(mesh, this->RemeshVertexRatio);
  const swm::DistanceGrid grid = swm::signedDistanceGrid(mesh, spacing);
  this->UpdateProgress(0.8);

  auto contour = vtkSmartPointer<vtkFlyingEdges3D>::New();
  contour->SetInputData(distanceImage(grid));
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkSmartPointer<vtkPolyData> surface = contour->GetOutput();
  if (swm::countBoundaryEdges(mesh.polygons) > 0 && surface->GetNumberOfPoints() > 0)
  {
    auto clean = vtkSmartPointer<vtkCleanPolyData>::New();
    clean->PointMergingOff(); // only drops the points no cell uses
    clean->SetInputData(nearCells(surface, mesh, 0.5 * spacing));
    std::string error;
    if (!swm::bridge::runInside(this, clean, error))
    {
      return this->Fail("vtkCleanPolyData failed: " + error);
    }
    surface = clean->GetOutput();
  }
  if (surface->GetNumberOfPolys() == 0)
  {
    return this->Fail("nothing of the mesh is left after remeshing");
  }
  output->ShallowCopy(surface);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshAttack::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AttackType: " << swm::bridge::attackOfType(this->AttackType).name << "\n";
  // Every member, once, named as the filter names it, whichever attack it belongs to.
  std::vector<std::string> printed;
  for (const swm::bridge::AttackDescription& attack : swm::bridge::attackTable())
  {
    for (const swm::bridge::AttackParameter& p : attack.parameters)
    {
      const std::string member = p.setter + 3;
      if (std::find(printed.begin(), printed.end(), member) == printed.end())
      {
        printed.push_back(member);
        os << indent << member << ": " << p.format(p.get(this)) << "\n";
      }
    }
  }
}
