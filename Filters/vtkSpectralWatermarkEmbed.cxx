#include "vtkSpectralWatermarkEmbed.h"

#include "swmReference.h"
#include "swmVTKBridge.h"

#include "swm/Embedding.h"
#include "swm/KeyFile.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSmartPointer.h"

#include <string>

vtkStandardNewMacro(vtkSpectralWatermarkEmbed);

namespace
{

/// Replaces the input's normals by ones computed on the moved points.
void recomputeNormals(vtkPolyData* mesh, bool pointNormals, bool cellNormals)
{
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(mesh);
  normals->SplittingOff();
  normals->ConsistencyOff();
  normals->AutoOrientNormalsOff();
  normals->NonManifoldTraversalOff();
  normals->SetComputePointNormals(pointNormals);
  normals->SetComputeCellNormals(cellNormals);
  normals->SetOutputPointsPrecision(vtkAlgorithm::DEFAULT_PRECISION);
  normals->Update();
  vtkPolyData* computed = normals->GetOutput();
  if (pointNormals)
  {
    vtkDataArray* fresh = computed->GetPointData()->GetNormals();
    fresh->SetName(mesh->GetPointData()->GetNormals()->GetName());
    mesh->GetPointData()->SetNormals(fresh);
  }
  if (cellNormals)
  {
    vtkDataArray* fresh = computed->GetCellData()->GetNormals();
    fresh->SetName(mesh->GetCellData()->GetNormals()->GetName());
    mesh->GetCellData()->SetNormals(fresh);
  }
}

} // namespace

//------------------------------------------------------------------------------
vtkSpectralWatermarkEmbed::vtkSpectralWatermarkEmbed()
{
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkSpectralWatermarkEmbed::~vtkSpectralWatermarkEmbed()
{
  swm::wipe(this->Key);
  this->SetMessage(nullptr);
  this->SetKeyFile(nullptr);
}

//------------------------------------------------------------------------------
void vtkSpectralWatermarkEmbed::SetKey(const char* key)
{
  swm::SecretKey wanted; // wiped when it goes, like every copy of the key made here
  wanted.value = key ? key : "";
  if (wanted.value == this->Key)
  {
    return;
  }
  // Overwrite the old key before its memory can be reused.
  swm::wipe(this->Key);
  this->Key = wanted.value;
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkSpectralWatermarkEmbed::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* watermarked = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* reference = vtkPolyData::GetData(outputVector, 1);
  if (!input || !watermarked || !reference)
  {
    vtkErrorMacro("Missing input or output mesh.");
    return 0;
  }
  swm::SecretKey key;
  {
    std::string keyError;
    if (!swm::bridge::resolveKey(this->Key, this->KeyFile, key.value, keyError))
    {
      vtkErrorMacro("Cannot embed: " << keyError << ".");
      return 0;
    }
  }
  if (!this->Message || !*this->Message)
  {
    vtkErrorMacro("Cannot embed: no Message was set.");
    return 0;
  }
  if (!(this->Strength > 0.0))
  {
    vtkErrorMacro("Cannot embed: the Strength must be positive.");
    return 0;
  }
  const std::string noPolygons = swm::bridge::describeMissingPolygons(input);
  if (!noPolygons.empty())
  {
    vtkErrorMacro("Cannot embed: " << noPolygons << ".");
    return 0;
  }
  std::vector<swm::Point3> points;
  std::string error;
  swm::bridge::ReferenceInfo patches;
  if (swm::bridge::getFinitePoints(input, points, error))
  {
    error = swm::bridge::describeZeroArea(input, points);
  }
  if (!error.empty() || !swm::bridge::readPatches(input, patches, error))
  {
    vtkErrorMacro("Cannot embed the input mesh: " << error << ".");
    return 0;
  }

  swm::EmbeddingResult result;
  swm::WatermarkLayout layout;
  try
  {
    const swm::Bits message = swm::parseMessage(this->Message);
    const swm::ChipSequence chips(key.value);
    const swm::MeshGraph graph =
      swm::MeshGraph::fromPolygons(points, swm::bridge::getPolygons(input));
    const std::vector<std::vector<swm::Index>> patchVertices =
      swm::patchVertexLists(patches.patchIds, static_cast<swm::Index>(patches.centers.size()));
    layout.messageLength = static_cast<swm::Index>(message.size());
    layout.chipRate = this->ChipRate;
    layout.bandStart = this->BandStart;
    layout.alpha = this->Strength * swm::longestBoundingBoxEdge(points);
    if (!(layout.alpha > 0.0))
    {
      vtkErrorMacro("Cannot embed: the mesh has no extent (all its points coincide).");
      return 0;
    }
    swm::Execution execution;
    execution.threads = this->NumberOfThreads;
    execution.progress = [this](double fraction)
    { return swm::bridge::reportProgress(this, 0.95 * fraction); };
    result = swm::embedWatermark(points, graph, patchVertices, message, chips, layout, execution);
  }
  catch (const swm::Aborted&)
  {
    return swm::bridge::finishAborted(this, outputVector, "Embedding");
  }
  catch (const swm::Error& e)
  {
    vtkErrorMacro("Cannot embed: " << e.what() << ".");
    return 0;
  }

  // The published mesh: moved points, the input's cells and arrays, no trace of the watermark.
  watermarked->ShallowCopy(input);
  auto fieldData = vtkSmartPointer<vtkFieldData>::New();
  fieldData->DeepCopy(input->GetFieldData());
  watermarked->SetFieldData(fieldData);
  auto pointData = vtkSmartPointer<vtkPointData>::New();
  pointData->ShallowCopy(input->GetPointData());
  watermarked->GetPointData()->ShallowCopy(pointData);
  swm::bridge::removeWatermarkArrays(watermarked);
  auto moved = vtkSmartPointer<vtkPoints>::New();
  moved->SetDataType(input->GetPoints()->GetDataType());
  moved->SetNumberOfPoints(input->GetNumberOfPoints());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    moved->SetPoint(i, result.points[i].data());
  }
  watermarked->SetPoints(moved);
  const bool pointNormals = input->GetPointData()->GetNormals() != nullptr;
  const bool cellNormals = input->GetCellData()->GetNormals() != nullptr;
  if (pointNormals || cellNormals)
  {
    recomputeNormals(watermarked, pointNormals, cellNormals);
  }

  // The reference: the original mesh with its patches and the layout, never the key.
  reference->ShallowCopy(input);
  auto referenceFields = vtkSmartPointer<vtkFieldData>::New();
  referenceFields->ShallowCopy(input->GetFieldData());
  swm::bridge::writeReferenceFields(referenceFields, layout, this->Strength);
  reference->SetFieldData(referenceFields);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSpectralWatermarkEmbed::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Key: " << (this->Key.empty() ? "(none)" : "(set, not shown)") << "\n";
  os << indent << "KeyFile: " << (this->KeyFile ? this->KeyFile : "(none)") << "\n";
  os << indent << "Message: " << (this->Message ? this->Message : "(none)") << "\n";
  os << indent << "ChipRate: " << this->ChipRate << "\n";
  os << indent << "Strength: " << this->Strength << "\n";
  os << indent << "BandStart: " << this->BandStart << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
