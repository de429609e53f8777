// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpectralWatermarkExtract.h"

#include "swmReference.h"
#include "swmVTKBridge.h"
#include "vtkConnectivityResample.h"

#include "swm/watermark/ChannelMeasurement.h"
#include "swm/watermark/Extraction.h"
#include "swm/watermark/KeyFile.h"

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

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

vtkStandardNewMacro(vtkSpectralWatermarkExtract);

namespace
{

/// What extraction reads from its two inputs, checked.
struct Inputs
{
  swm::bridge::ReferenceInfo info;
  swm::SurfaceMesh reference;
  std::vector<swm::Point3> suspect;
  std::vector<std::vector<swm::Index>> patches;
  /// Per vertex, 1 where the suspect was really sampled (ResampleHit), else 0; empty when the
  /// suspect carries no ResampleHit, and every vertex counts.
  std::vector<double> sampled;
};

/// Why `suspect` cannot be read against the reference in `inputs`; empty when it can, with the
/// suspect's points and sampling weights added to `inputs`.
std::string readSuspect(vtkPolyData* reference, vtkPolyData* suspect, Inputs& inputs)
{
  if (suspect->GetNumberOfPoints() != reference->GetNumberOfPoints())
  {
    return "the suspect has " + std::to_string(suspect->GetNumberOfPoints()) +
      " points and the reference " + std::to_string(reference->GetNumberOfPoints()) +
      "; resample it onto the reference first (vtkConnectivityResample)";
  }
  if (!vtkConnectivityResample::HasSameCells(reference, suspect))
  {
    return "the suspect's cells differ from the reference's; resample it onto the reference "
           "first (vtkConnectivityResample)";
  }
  std::string error;
  if (!swm::bridge::getFinitePoints(suspect, inputs.suspect, error))
  {
    return "the suspect is not a usable surface: " + error;
  }
  if (vtkDataArray* hits = suspect->GetPointData()->GetArray("ResampleHit"))
  {
    inputs.sampled.resize(suspect->GetNumberOfPoints());
    for (vtkIdType i = 0; i < suspect->GetNumberOfPoints(); ++i)
    {
      inputs.sampled[i] = hits->GetTuple1(i) > 0 ? 1.0 : 0.0;
    }
  }
  return {};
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
  fields->AddArray(swm::bridge::newStringArray("Message", swm::formatHex(result.message)));
  fields->AddArray(swm::bridge::newStringArray("Bits", swm::formatBits(result.message)));
  const std::array<std::pair<const char*, int>, 3> integers = {
    { { "Detected", result.detected ? 1 : 0 }, { "Verified", result.verified ? 1 : 0 },
      { "ListRank", static_cast<int>(result.listRank) } }
  };
  for (const auto& [name, value] : integers)
  {
    auto field = vtkSmartPointer<vtkIntArray>::New();
    field->SetName(name);
    field->InsertNextValue(value);
    fields->AddArray(field);
  }
  using swm::bridge::newDoubleArray;
  fields->AddArray(newDoubleArray("DetectionScore", { result.score }));
  fields->AddArray(newDoubleArray("DetectionStatistic", { result.statistic }));
  fields->AddArray(newDoubleArray("FalseAlarmProbability", { result.falseAlarmProbability }));
  fields->AddArray(
    newDoubleArray("Log10FalseAlarmProbability", { result.log10FalseAlarmProbability }));
  fields->AddArray(newDoubleArray("FalseAlarmThreshold", { threshold }));
  fields->AddArray(newDoubleArray("PatchCorrelation", result.patchCorrelation));
  fields->AddArray(newDoubleArray("PatchCoverage", result.patchCoverage));
}

/// The channel that carried the expected message (see swm::measureChannel()).
void addChannelFields(vtkFieldData* fields, const swm::ChannelMeasurement& channel)
{
  using swm::bridge::newDoubleArray;
  fields->AddArray(newDoubleArray("ChannelGain", { channel.gain }));
  fields->AddArray(newDoubleArray("ChannelNoise", { channel.noise }));
  fields->AddArray(newDoubleArray("ChannelEbN0dB", { swm::decibels(channel.ebN0) }));
  fields->AddArray(newDoubleArray("ChannelCapacityBits", { channel.capacityBits }));
  fields->AddArray(newDoubleArray("ChannelPartGain", channel.partGain));
  fields->AddArray(newDoubleArray("ChannelPartSNR", channel.partSnr));
}

/// |suspect - reference| on patch vertices, 0 elsewhere.
vtkSmartPointer<vtkDoubleArray> residualArray(const Inputs& inputs)
{
  std::vector<double> residual(inputs.suspect.size(), 0.0);
  for (const std::vector<swm::Index>& patch : inputs.patches)
  {
    for (const swm::Index v : patch)
    {
      const swm::Point3& a = inputs.reference.points[v];
      const swm::Point3& b = inputs.suspect[v];
      residual[v] = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
        (a[2] - b[2]) * (a[2] - b[2]));
    }
  }
  return swm::bridge::newDoubleArray("WatermarkResidual", residual);
}

/// One row per payload bit: its index, value, whether it is a checksum bit, correlation,
/// confidence and z-score.
void fillBitTable(vtkTable* table, const swm::ExtractionResult& result)
{
  auto bit = vtkSmartPointer<vtkIntArray>::New();
  bit->SetName("Bit");
  auto value = vtkSmartPointer<vtkIntArray>::New();
  value->SetName("Value");
  auto checksum = vtkSmartPointer<vtkIntArray>::New();
  checksum->SetName("Checksum");
  for (size_t b = 0; b < result.bits.size(); ++b)
  {
    bit->InsertNextValue(static_cast<int>(b));
    value->InsertNextValue(result.bits[b] ? 1 : 0);
    checksum->InsertNextValue(b >= result.message.size() ? 1 : 0);
  }
  table->AddColumn(bit);
  table->AddColumn(value);
  table->AddColumn(checksum);
  table->AddColumn(swm::bridge::newDoubleArray("Correlation", result.correlation));
  table->AddColumn(swm::bridge::newDoubleArray("Confidence", result.confidence));
  table->AddColumn(swm::bridge::newDoubleArray("ZScore", result.zScore));
}

} // namespace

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

  /// The residual of `suspect` against `reference`, measured again unless neither they nor
  /// the shape-response switch changed since the last one. If the measurement throws, nothing
  /// is kept of it, but the spectra it finished.
  const swm::SpectralResidual& residualOf(vtkPolyData* referenceMesh, vtkPolyData* suspectMesh,
    const Inputs& inputs, bool removeShape, const swm::Execution& execution)
  {
    const bool unchanged = this->reference == referenceMesh && this->suspect == suspectMesh &&
      this->referenceTime == referenceMesh->GetMTime() &&
      this->suspectTime == suspectMesh->GetMTime() &&
      this->residual.coverage.size() == inputs.patches.size() &&
      this->removeShapeResponse == removeShape;
    // With MPI ranks sharing the patches, either all measure again or none does: a rank whose
    // last request failed has no residual to reuse.
    if (swm::onEveryProcess(execution, unchanged))
    {
      return this->residual;
    }
    this->reference = nullptr;
    this->suspect = nullptr;
    this->residual = swm::SpectralResidual();
    const swm::MeshGraph graph =
      swm::MeshGraph::fromPolygons(inputs.reference.points, inputs.reference.polygons);
    swm::checkPatchesConnected(graph, inputs.patches);
    const swm::Index patches = static_cast<swm::Index>(inputs.patches.size());
    if (this->spectraReference != referenceMesh || this->spectraTime != referenceMesh->GetMTime() ||
      this->spectra.size() != patches)
    {
      this->spectra.reset(patches);
      this->spectraReference = referenceMesh;
      this->spectraTime = referenceMesh->GetMTime();
    }
    swm::ExtractionOptions options;
    options.removeShapeResponse = removeShape;
    options.spectra = &this->spectra;
    this->residual = swm::measureSpectralResidual(inputs.reference.points, inputs.suspect, graph,
      inputs.patches, inputs.sampled, inputs.info.layout, options, execution);
    this->reference = referenceMesh;
    this->suspect = suspectMesh;
    this->referenceTime = referenceMesh->GetMTime();
    this->suspectTime = suspectMesh->GetMTime();
    this->removeShapeResponse = removeShape;
    return this->residual;
  }
};

//------------------------------------------------------------------------------
vtkSpectralWatermarkExtract::vtkSpectralWatermarkExtract()
  : vtkSpectralWatermarkKeyedAlgorithm("extract", "Extraction")
  , Cached(std::make_unique<Cache>())
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  // The eigen-solves, one per patch, are shared by the MPI ranks (swm::distributedFor()).
  this->SharesWorkAcrossRanks = true;
}

//------------------------------------------------------------------------------
vtkSpectralWatermarkExtract::~vtkSpectralWatermarkExtract()
{
  this->SetPaperChoices(nullptr);
  this->SetExpectedMessage(nullptr);
}

//------------------------------------------------------------------------------
vtkTable* vtkSpectralWatermarkExtract::GetBitTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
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
int vtkSpectralWatermarkExtract::GetInputPortKeptByOutput(int outputPort)
{
  return outputPort == 0 ? 1 : -1;
}

//------------------------------------------------------------------------------
int vtkSpectralWatermarkExtract::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* reference = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* suspect = vtkPolyData::GetData(inputVector[1], 0);
  if (!reference || !suspect)
  {
    return this->Fail("it needs a reference on port 0 and a suspect on port 1");
  }
  swm::SecretKey key;
  if (!this->ResolveKey(key.value))
  {
    return 0;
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
      return this->Fail(std::string("the ExpectedMessage is wrong: ") + e.what());
    }
  }

  // The inputs, checked: the reference and its watermark fields, then the suspect against it.
  Inputs inputs;
  std::string error;
  if (!this->ReadSurface(reference, "reference", inputs.reference))
  {
    return 0;
  }
  // The layout's departures are the reference's; extraction may follow the paper in its own.
  if (!swm::bridge::readReference(reference, inputs.info, error) ||
    !swm::bridge::resolveDepartures(
      this->Method, this->PaperChoices, reference, inputs.info.layout.departures, error))
  {
    return this->Fail(error);
  }
  const swm::Index bits = inputs.info.layout.messageLength;
  if (!expected.empty() && static_cast<swm::Index>(expected.size()) != bits)
  {
    return this->Fail("the ExpectedMessage has " + std::to_string(expected.size()) +
      " bits, and the reference's message " + std::to_string(bits));
  }
  error = readSuspect(reference, suspect, inputs);
  if (!error.empty())
  {
    return this->Fail(error);
  }
  inputs.patches = swm::patchVertexLists(
    inputs.info.patchIds, static_cast<swm::Index>(inputs.info.centers.size()));

  // The measurement (the eigen-solves, kept for later suspects), then the key's correlation.
  const swm::SpectralResidual& residual = this->Cached->residualOf(reference, suspect, inputs,
    this->RemoveShapeResponse && inputs.info.layout.departures.has(swm::Departure::ShapeResponse),
    swm::bridge::execution(this, 0.0, 0.95));
  const swm::ChipSequence chips(key.value);
  const swm::ExtractionResult result = swm::correlateWatermark(residual, chips, inputs.info.layout,
    this->FalseAlarmThreshold, static_cast<swm::Index>(this->ListSize));

  int bitErrors = -1;
  if (!expected.empty())
  {
    bitErrors = 0;
    for (size_t b = 0; b < expected.size(); ++b)
    {
      bitErrors += expected[b] != result.message[b] ? 1 : 0;
    }
  }
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkFieldData* fields = swm::bridge::copyWithOwnFieldData(output, suspect);
  output->GetPointData()->AddArray(residualArray(inputs));
  output->GetPointData()->SetActiveScalars("WatermarkResidual");
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  fillBitTable(table, result);
  auto tableFields = vtkSmartPointer<vtkFieldData>::New();
  // The channel is measured when the message is known and some patch was sampled.
  const bool sampled = std::any_of(
    residual.coverage.begin(), residual.coverage.end(), [](double c) { return c > 0.0; });
  const bool measured = !expected.empty() && sampled;
  const swm::ChannelMeasurement channel = measured
    ? swm::measureChannel(residual, chips, inputs.info.layout, expected)
    : swm::ChannelMeasurement{};
  for (vtkFieldData* f : { fields, tableFields.Get() })
  {
    addResultFields(f, result, this->FalseAlarmThreshold, bitErrors);
    if (measured)
    {
      addChannelFields(f, channel);
    }
  }
  table->SetFieldData(tableFields);
  this->UpdateProgress(1.0);
  return 1;
}

// The header states the core's list sizes without including it.
static_assert(swm::DefaultListSize == 16 && swm::MaximumListSize == 64,
  "vtkSpectralWatermarkExtract's ListSize default and range are the core's");

//------------------------------------------------------------------------------
void vtkSpectralWatermarkExtract::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ExpectedMessage: " << (this->ExpectedMessage ? this->ExpectedMessage : "(none)")
     << "\n";
  os << indent << "RemoveShapeResponse: " << (this->RemoveShapeResponse ? "On" : "Off") << "\n";
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "PaperChoices: " << (this->PaperChoices ? this->PaperChoices : "(none)") << "\n";
  os << indent << "FalseAlarmThreshold: " << this->FalseAlarmThreshold << "\n";
  os << indent << "ListSize: " << this->ListSize << "\n";
}
