#include "vtkSpectralWatermarkExtract.h"

#include "swmReference.h"
#include "swmVTKBridge.h"
#include "vtkConnectivityResample.h"

#include "swm/Extraction.h"
#include "swm/KeyFile.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cmath>

vtkStandardNewMacro(vtkSpectralWatermarkExtract);

/// The reference's patch spectra, reused while the reference does not change, and the last
/// spectral residual, reused while neither input changes.
struct vtkSpectralWatermarkExtract::Cache
{
  vtkPolyData* spectraReference = nullptr;
  vtkMTimeType spectraTime = 0;
  swm::SpectrumCache spectra;

  vtkPolyData* reference = nullptr;
  vtkPolyData* suspect = nullptr;
  vtkMTimeType referenceTime = 0;
  vtkMTimeType suspectTime = 0;
  bool removeShapeResponse = true;
  swm::SpectralResidual residual;

  void forgetResidual()
  {
    this->reference = nullptr;
    this->suspect = nullptr;
    this->residual = swm::SpectralResidual();
  }
};

namespace
{

vtkSmartPointer<vtkDoubleArray> doubleArray(const char* name, const std::vector<double>& values)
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

vtkSmartPointer<vtkStringArray> stringArray(const char* name, const std::string& value)
{
  auto array = vtkSmartPointer<vtkStringArray>::New();
  array->SetName(name);
  array->InsertNextValue(value);
  return array;
}

void addResultFields(
  vtkFieldData* fields, const swm::ExtractionResult& result, double threshold, int bitErrors)
{
  if (bitErrors >= 0)
  {
    auto errors = vtkSmartPointer<vtkIntArray>::New();
    errors->SetName("BitErrors");
    errors->InsertNextValue(bitErrors);
    fields->AddArray(errors);
  }
  fields->AddArray(stringArray("Message", swm::formatHex(result.bits)));
  fields->AddArray(stringArray("Bits", swm::formatBits(result.bits)));
  auto detected = vtkSmartPointer<vtkIntArray>::New();
  detected->SetName("Detected");
  detected->InsertNextValue(result.detected ? 1 : 0);
  fields->AddArray(detected);
  fields->AddArray(doubleArray("DetectionScore", { result.score }));
  fields->AddArray(doubleArray("DetectionStatistic", { result.statistic }));
  fields->AddArray(doubleArray("FalseAlarmProbability", { result.falseAlarmProbability }));
  fields->AddArray(
    doubleArray("Log10FalseAlarmProbability", { result.log10FalseAlarmProbability }));
  fields->AddArray(doubleArray("FalseAlarmThreshold", { threshold }));
  fields->AddArray(doubleArray("PatchCorrelation", result.patchCorrelation));
  fields->AddArray(doubleArray("PatchCoverage", result.patchCoverage));
}

} // namespace

//------------------------------------------------------------------------------
vtkSpectralWatermarkExtract::vtkSpectralWatermarkExtract()
  : Cached(std::make_unique<Cache>())
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkSpectralWatermarkExtract::~vtkSpectralWatermarkExtract()
{
  swm::wipe(this->Key);
  this->SetExpectedMessage(nullptr);
  this->SetKeyFile(nullptr);
}

//------------------------------------------------------------------------------
vtkTable* vtkSpectralWatermarkExtract::GetBitTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

//------------------------------------------------------------------------------
void vtkSpectralWatermarkExtract::SetKey(const char* key)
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
int vtkSpectralWatermarkExtract::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    // Optional to the pipeline, so that a GUI can connect the ports one at a time;
    // RequestData reports a missing suspect.
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkSpectralWatermarkExtract::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkTable");
  return 1;
}

//------------------------------------------------------------------------------
int vtkSpectralWatermarkExtract::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* reference = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* suspect = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  if (!reference || !suspect)
  {
    vtkErrorMacro("Cannot extract: it needs a reference on port 0 and a suspect on port 1.");
    return 0;
  }
  swm::SecretKey key;
  {
    std::string keyError;
    if (!swm::bridge::resolveKey(this->Key, this->KeyFile, key.value, keyError))
    {
      vtkErrorMacro("Cannot extract: " << keyError << ".");
      return 0;
    }
  }
  swm::Bits expected;
  if (this->ExpectedMessage && *this->ExpectedMessage)
  {
    try
    {
      expected = swm::parseMessage(this->ExpectedMessage);
    }
    catch (const swm::Error& e)
    {
      vtkErrorMacro("Cannot extract: the ExpectedMessage is wrong: " << e.what() << ".");
      return 0;
    }
  }
  swm::bridge::ReferenceInfo info;
  std::string error = swm::bridge::describeMissingPolygons(reference);
  if (!error.empty())
  {
    vtkErrorMacro("Cannot extract: the reference: " << error << ".");
    return 0;
  }
  if (!swm::bridge::readReference(reference, info, error))
  {
    vtkErrorMacro("Cannot extract: " << error << ".");
    return 0;
  }
  if (!expected.empty() && static_cast<swm::Index>(expected.size()) != info.layout.messageLength)
  {
    vtkErrorMacro("Cannot extract: the ExpectedMessage has "
      << expected.size() << " bits, and the reference's message " << info.layout.messageLength
      << ".");
    return 0;
  }
  if (suspect->GetNumberOfPoints() != reference->GetNumberOfPoints())
  {
    vtkErrorMacro("Cannot extract: the suspect has "
      << suspect->GetNumberOfPoints() << " points and the reference "
      << reference->GetNumberOfPoints()
      << "; resample it onto the reference first (vtkConnectivityResample).");
    return 0;
  }
  if (!vtkConnectivityResample::HasSameCells(reference, suspect))
  {
    vtkErrorMacro("Cannot extract: the suspect's cells differ from the reference's; resample it "
                  "onto the reference first (vtkConnectivityResample).");
    return 0;
  }
  std::vector<swm::Point3> referencePoints;
  std::vector<swm::Point3> suspectPoints;
  if (!swm::bridge::getFinitePoints(reference, referencePoints, error))
  {
    vtkErrorMacro("Cannot extract: in the reference, " << error << ".");
    return 0;
  }
  if (!swm::bridge::getFinitePoints(suspect, suspectPoints, error))
  {
    vtkErrorMacro("Cannot extract: in the suspect, " << error << ".");
    return 0;
  }
  std::vector<double> sampled;
  if (vtkDataArray* hits = suspect->GetPointData()->GetArray("ResampleHit"))
  {
    sampled.resize(suspect->GetNumberOfPoints());
    for (vtkIdType i = 0; i < suspect->GetNumberOfPoints(); ++i)
    {
      sampled[i] = hits->GetTuple1(i) > 0 ? 1.0 : 0.0;
    }
  }

  swm::ExtractionResult result;
  std::vector<std::vector<swm::Index>> patches;
  try
  {
    patches = swm::patchVertexLists(info.patchIds, static_cast<swm::Index>(info.centers.size()));
    Cache& cache = *this->Cached;
    const bool reuse = cache.reference == reference && cache.suspect == suspect &&
      cache.referenceTime == reference->GetMTime() && cache.suspectTime == suspect->GetMTime() &&
      cache.residual.coverage.size() == patches.size() &&
      cache.removeShapeResponse == this->RemoveShapeResponse;
    if (!reuse)
    {
      const swm::MeshGraph graph =
        swm::MeshGraph::fromPolygons(referencePoints, swm::bridge::getPolygons(reference));
      swm::checkPatchesConnected(graph, patches);
      swm::Execution execution;
      execution.threads = this->NumberOfThreads;
      execution.progress = [this](double fraction)
      { return swm::bridge::reportProgress(this, 0.95 * fraction); };
      cache.forgetResidual();
      if (cache.spectraReference != reference || cache.spectraTime != reference->GetMTime() ||
        cache.spectra.size() != static_cast<swm::Index>(patches.size()))
      {
        cache.spectra.reset(static_cast<swm::Index>(patches.size()));
        cache.spectraReference = reference;
        cache.spectraTime = reference->GetMTime();
      }
      swm::ExtractionOptions options;
      options.removeShapeResponse = this->RemoveShapeResponse;
      options.spectra = &cache.spectra;
      cache.residual = swm::measureSpectralResidual(
        referencePoints, suspectPoints, graph, patches, sampled, info.layout, options, execution);
      cache.reference = reference;
      cache.suspect = suspect;
      cache.referenceTime = reference->GetMTime();
      cache.suspectTime = suspect->GetMTime();
      cache.removeShapeResponse = this->RemoveShapeResponse;
    }
    result = swm::correlateWatermark(
      cache.residual, swm::ChipSequence(key.value), info.layout, this->FalseAlarmThreshold);
  }
  catch (const swm::Aborted&)
  {
    this->Cached->forgetResidual();
    return swm::bridge::finishAborted(this, outputVector, "Extraction");
  }
  catch (const swm::Error& e)
  {
    this->Cached->forgetResidual();
    vtkErrorMacro("Cannot extract: " << e.what() << ".");
    return 0;
  }

  output->ShallowCopy(suspect);
  auto fields = vtkSmartPointer<vtkFieldData>::New();
  fields->ShallowCopy(suspect->GetFieldData());
  output->SetFieldData(fields);
  auto residual = vtkSmartPointer<vtkDoubleArray>::New();
  residual->SetName("WatermarkResidual");
  residual->SetNumberOfValues(suspect->GetNumberOfPoints());
  residual->FillValue(0.0);
  for (const std::vector<swm::Index>& patch : patches)
  {
    for (const swm::Index v : patch)
    {
      const swm::Point3& a = referencePoints[v];
      const swm::Point3& b = suspectPoints[v];
      residual->SetValue(v,
        std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
          (a[2] - b[2]) * (a[2] - b[2])));
    }
  }
  output->GetPointData()->AddArray(residual);
  output->GetPointData()->SetActiveScalars("WatermarkResidual");
  int bitErrors = -1;
  if (!expected.empty())
  {
    bitErrors = 0;
    for (size_t b = 0; b < expected.size(); ++b)
    {
      bitErrors += expected[b] != result.bits[b] ? 1 : 0;
    }
  }
  addResultFields(fields, result, this->FalseAlarmThreshold, bitErrors);

  const vtkIdType bits = static_cast<vtkIdType>(result.bits.size());
  auto bit = vtkSmartPointer<vtkIntArray>::New();
  bit->SetName("Bit");
  auto value = vtkSmartPointer<vtkIntArray>::New();
  value->SetName("Value");
  for (vtkIdType b = 0; b < bits; ++b)
  {
    bit->InsertNextValue(static_cast<int>(b));
    value->InsertNextValue(result.bits[b] ? 1 : 0);
  }
  table->AddColumn(bit);
  table->AddColumn(value);
  table->AddColumn(doubleArray("Correlation", result.correlation));
  table->AddColumn(doubleArray("Confidence", result.confidence));
  table->AddColumn(doubleArray("ZScore", result.zScore));
  auto tableFields = vtkSmartPointer<vtkFieldData>::New();
  addResultFields(tableFields, result, this->FalseAlarmThreshold, bitErrors);
  table->SetFieldData(tableFields);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSpectralWatermarkExtract::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Key: " << (this->Key.empty() ? "(none)" : "(set, not shown)") << "\n";
  os << indent << "KeyFile: " << (this->KeyFile ? this->KeyFile : "(none)") << "\n";
  os << indent << "ExpectedMessage: " << (this->ExpectedMessage ? this->ExpectedMessage : "(none)")
     << "\n";
  os << indent << "RemoveShapeResponse: " << (this->RemoveShapeResponse ? "On" : "Off") << "\n";
  os << indent << "FalseAlarmThreshold: " << this->FalseAlarmThreshold << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
