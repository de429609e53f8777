#include "vtkMeshAttack.h"

#include "swmVTKBridge.h"

#include "swm/Attacks.h"
#include "swm/Geometry.h"
#include "swm/SignedDistance.h"
#include "swm/SurfaceDistance.h"

#include "vtkButterflySubdivisionFilter.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCleanPolyData.h"
#include "vtkClipPolyData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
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

/// Runs a VTK filter on `input`; false, with its error message, when it fails or gives nothing.
bool runFilter(
  vtkPolyDataAlgorithm* filter, vtkPolyData* input, vtkPolyData* output, std::string& error)
{
  std::string errors;
  std::string pipeline;
  filter->AddObserver(vtkCommand::ErrorEvent, swm::bridge::newErrorCollector(&errors));
  filter->GetExecutive()->AddObserver(
    vtkCommand::ErrorEvent, swm::bridge::newErrorCollector(&pipeline));
  filter->SetInputData(input);
  filter->Update();
  if (!errors.empty() || !pipeline.empty())
  {
    error = std::string(filter->GetClassName()) +
      " failed: " + (errors.empty() ? "no reason given" : errors);
    return false;
  }
  output->ShallowCopy(filter->GetOutput());
  return true;
}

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

} // namespace

//------------------------------------------------------------------------------
int vtkMeshAttack::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output mesh.");
    return 0;
  }
  if (input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("Cannot attack an empty mesh.");
    return 0;
  }
  // Every attack is defined on surfaces: points, lines or strips alone are refused.
  const std::string noPolygons = swm::bridge::describeMissingPolygons(input);
  if (!noPolygons.empty())
  {
    vtkErrorMacro("Cannot attack the mesh: " << noPolygons << ".");
    return 0;
  }
  std::vector<swm::Point3> points;
  std::string error;
  if (!swm::bridge::getFinitePoints(input, points, error))
  {
    vtkErrorMacro("Cannot attack the mesh: " << error << ".");
    return 0;
  }
  error = swm::bridge::describeZeroArea(input, points);
  if (!error.empty())
  {
    vtkErrorMacro("Cannot attack the mesh: " << error << ".");
    return 0;
  }

  std::vector<swm::Point3> attacked;
  swm::Matrix4 matrix{};
  try
  {
    switch (this->AttackType)
    {
      case NOISE:
        attacked = swm::addNoise(points, this->Amplitude,
          this->NoiseDistribution == GAUSSIAN ? swm::NoiseDistribution::Gaussian
                                              : swm::NoiseDistribution::Uniform,
          static_cast<std::uint64_t>(this->Seed));
        break;
      case SMOOTHING:
        attacked = swm::umbrellaSmoothing(points,
          swm::MeshGraph::fromPolygons(points, swm::bridge::getPolygons(input)), this->Lambda,
          this->Iterations);
        break;
      case QUANTIZATION:
        attacked = swm::quantize(points, this->QuantizationBits);
        break;
      case SIMILARITY:
        if (this->MinimumScale > this->MaximumScale)
        {
          vtkErrorMacro("MinimumScale exceeds MaximumScale.");
          return 0;
        }
        matrix = swm::randomSimilarity(static_cast<std::uint64_t>(this->Seed), this->MinimumScale,
          this->MaximumScale, this->TranslationFraction * input->GetLength());
        attacked = swm::transformPoints(points, matrix);
        break;
      case SIMPLIFICATION:
      case SUBDIVISION:
      case CROP:
      case WINDOWED_SINC_SMOOTHING:
        return this->RemeshingAttack(input, output);
      case IMPLICIT_REMESHING:
        return this->ImplicitRemeshing(input, output);
      default:
        vtkErrorMacro("Unknown AttackType " << this->AttackType << ".");
        return 0;
    }
  }
  catch (const swm::Error& e)
  {
    vtkErrorMacro("Cannot attack the mesh: " << e.what() << ".");
    return 0;
  }

  output->ShallowCopy(input);
  auto moved = vtkSmartPointer<vtkPoints>::New();
  moved->SetDataType(input->GetPoints()->GetDataType());
  moved->SetNumberOfPoints(input->GetNumberOfPoints());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    moved->SetPoint(i, attacked[i].data());
  }
  output->SetPoints(moved);
  if (this->AttackType == SIMILARITY)
  {
    auto fields = vtkSmartPointer<vtkFieldData>::New();
    fields->ShallowCopy(input->GetFieldData());
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetName("AttackMatrix");
    for (const double value : matrix)
    {
      array->InsertNextValue(value);
    }
    fields->AddArray(array);
    output->SetFieldData(fields);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMeshAttack::RemeshingAttack(vtkPolyData* input, vtkPolyData* output)
{
  const std::string noPolygons = swm::bridge::describeMissingPolygons(input);
  if (!noPolygons.empty())
  {
    vtkErrorMacro("Cannot attack the mesh: " << noPolygons << ".");
    return 0;
  }
  std::string error;
  bool ok = false;
  if (this->AttackType == SIMPLIFICATION)
  {
    auto decimate = vtkSmartPointer<vtkQuadricDecimation>::New();
    decimate->SetTargetReduction(this->TargetReduction);
    ok = runFilter(decimate, triangles(input), output, error);
  }
  else if (this->AttackType == SUBDIVISION)
  {
    vtkSmartPointer<vtkInterpolatingSubdivisionFilter> interpolating;
    vtkSmartPointer<vtkApproximatingSubdivisionFilter> approximating;
    if (this->SubdivisionScheme == LOOP)
    {
      auto loop = vtkSmartPointer<vtkLoopSubdivisionFilter>::New();
      loop->SetNumberOfSubdivisions(1);
      ok = runFilter(loop, triangles(input), output, error);
    }
    else
    {
      if (this->SubdivisionScheme == LINEAR)
      {
        interpolating = vtkSmartPointer<vtkLinearSubdivisionFilter>::New();
      }
      else
      {
        interpolating = vtkSmartPointer<vtkButterflySubdivisionFilter>::New();
      }
      interpolating->SetNumberOfSubdivisions(1);
      ok = runFilter(interpolating, triangles(input), output, error);
    }
  }
  else if (this->AttackType == WINDOWED_SINC_SMOOTHING)
  {
    auto smooth = vtkSmartPointer<vtkWindowedSincPolyDataFilter>::New();
    smooth->SetNumberOfIterations(this->Iterations);
    smooth->SetPassBand(this->PassBand);
    smooth->NormalizeCoordinatesOn();
    smooth->BoundarySmoothingOff();
    smooth->FeatureEdgeSmoothingOff();
    smooth->NonManifoldSmoothingOn();
    ok = runFilter(smooth, input, output, error);
  }
  else
  {
    // A direction uniform on the sphere, from the seed.
    const swm::Matrix4 rotation =
      swm::randomSimilarity(static_cast<std::uint64_t>(this->Seed), 1.0, 1.0, 0.0);
    const double direction[3] = { rotation[0], rotation[4], rotation[8] };
    auto plane = vtkSmartPointer<vtkPlane>::New();
    plane->SetNormal(direction[0], direction[1], direction[2]);
    const double offset = cropOffset(input, direction, this->CropFraction);
    plane->SetOrigin(offset * direction[0], offset * direction[1], offset * direction[2]);
    auto clip = vtkSmartPointer<vtkClipPolyData>::New();
    clip->SetClipFunction(plane);
    clip->InsideOutOn(); // keep the side below the plane
    ok = runFilter(clip, input, output, error);
  }
  if (!ok)
  {
    vtkErrorMacro("Cannot attack the mesh: " << error << ".");
    return 0;
  }
  if (output->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The attack left nothing of the mesh.");
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMeshAttack::ImplicitRemeshing(vtkPolyData* input, vtkPolyData* output)
{
  const std::string noPolygons = swm::bridge::describeMissingPolygons(input);
  if (!noPolygons.empty())
  {
    vtkErrorMacro("Cannot remesh the mesh: " << noPolygons << ".");
    return 0;
  }
  swm::SurfaceMesh mesh;
  std::string error;
  swm::bridge::getFinitePoints(input, mesh.points, error);
  mesh.polygons = swm::bridge::getPolygons(input);
  const double area = swm::surfaceArea(mesh.points, swm::triangulate(mesh.polygons));
  if (!(area > 0.0))
  {
    vtkErrorMacro("Cannot remesh the mesh: its polygons have no area.");
    return 0;
  }
  // A level set crosses about 1.5 grid edges per squared grid step of surface (the mean of
  // |nx| + |ny| + |nz| over directions), and puts a vertex on each crossing.
  const double wanted = this->RemeshVertexRatio * static_cast<double>(input->GetNumberOfPoints());
  const double spacing = std::sqrt(1.5 * area / wanted);
  swm::DistanceGrid grid;
  try
  {
    grid = swm::signedDistanceGrid(mesh, spacing);
  }
  catch (const swm::Error& e)
  {
    vtkErrorMacro("Cannot remesh the mesh: " << e.what() << ".");
    return 0;
  }
  this->UpdateProgress(0.8);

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
  auto contour = vtkSmartPointer<vtkFlyingEdges3D>::New();
  contour->SetInputData(image);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkSmartPointer<vtkPolyData> surface = contour->GetOutput();

  if (swm::countBoundaryEdges(mesh.polygons) > 0 && surface->GetNumberOfPoints() > 0)
  {
    std::vector<swm::Point3> points;
    swm::bridge::getFinitePoints(surface, points, error);
    const std::vector<double> distance = swm::distancesToSurface(points, mesh);
    // Where the input is open its signed distance flips sign across the holes, and the level
    // set closes them with sheets. Every cell with a vertex farther than half a grid step from
    // the input is dropped; a clip would interpolate new vertices whose true distance is
    // larger.
    const double farthest = 0.5 * spacing;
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
    auto clean = vtkSmartPointer<vtkCleanPolyData>::New();
    clean->PointMergingOff(); // only drops the points no cell uses
    if (!runFilter(clean, near, surface, error))
    {
      vtkErrorMacro("Cannot remesh the mesh: " << error << ".");
      return 0;
    }
  }
  if (surface->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("The remeshing left nothing of the mesh.");
    return 0;
  }
  output->ShallowCopy(surface);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshAttack::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* names[] = { "Noise", "Smoothing", "Quantization", "Similarity", "Simplification",
    "Subdivision", "Crop", "WindowedSincSmoothing", "ImplicitRemeshing" };
  os << indent << "AttackType: " << names[this->AttackType] << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Amplitude: " << this->Amplitude << "\n";
  os << indent
     << "NoiseDistribution: " << (this->NoiseDistribution == GAUSSIAN ? "Gaussian" : "Uniform")
     << "\n";
  os << indent << "Lambda: " << this->Lambda << "\n";
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "QuantizationBits: " << this->QuantizationBits << "\n";
  os << indent << "MinimumScale: " << this->MinimumScale << "\n";
  os << indent << "MaximumScale: " << this->MaximumScale << "\n";
  os << indent << "TranslationFraction: " << this->TranslationFraction << "\n";
  os << indent << "TargetReduction: " << this->TargetReduction << "\n";
  os << indent << "SubdivisionScheme: " << this->SubdivisionScheme << "\n";
  os << indent << "CropFraction: " << this->CropFraction << "\n";
  os << indent << "PassBand: " << this->PassBand << "\n";
  os << indent << "RemeshVertexRatio: " << this->RemeshVertexRatio << "\n";
}
