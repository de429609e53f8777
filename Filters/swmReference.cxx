// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swmReference.h"

#include "swmVTKBridge.h"

#include "swm/watermark/Message.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleMeshPointNormals.h"

#include <cmath>
#include <sstream>

namespace swm
{
namespace bridge
{

const char* const PatchIdName = "PatchId";
const char* const PatchCenterIdsName = "PatchCenterIds";
const char* const PatchSizesName = "PatchSizes";

namespace
{
const char* const FormatVersionName = "WatermarkFormatVersion";
const char* const MessageLengthName = "WatermarkMessageLength";
const char* const ChipRateName = "WatermarkChipRate";
const char* const BandStartName = "WatermarkBandStart";
const char* const BandLengthName = "WatermarkBandLength";
const char* const StrengthName = "WatermarkStrength";
const char* const AlphaName = "WatermarkAlpha";
const char* const MethodName = "WatermarkMethod";
const char* const ChecksumBitsName = "WatermarkChecksumBits";
const char* const ChannelCodeName = "WatermarkChannelCode";
const char* const DeparturesName = "WatermarkDepartures";

/// Whether a format version records WatermarkMethod.
bool recordsMethod(double version)
{
  return version == ReferenceFormatVersionWithMethod ||
    version == ReferenceFormatVersionWithChecksum || version == ReferenceFormatVersionWithCode ||
    version == ReferenceFormatVersionWithDepartures;
}

/// Whether a format version records WatermarkChecksumBits.
bool recordsChecksum(double version)
{
  return version == ReferenceFormatVersionWithChecksum ||
    version == ReferenceFormatVersionWithCode || version == ReferenceFormatVersionWithDepartures;
}

void addInteger(vtkFieldData* fieldData, const char* name, vtkIdType value)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->InsertNextValue(static_cast<int>(value));
  fieldData->AddArray(array);
}

void addReal(vtkFieldData* fieldData, const char* name, double value)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->InsertNextValue(value);
  fieldData->AddArray(array);
}

/// The single value of a one-tuple field array; false when it is missing or not a number.
bool scalar(vtkFieldData* fieldData, const char* name, double& value, std::string& error)
{
  vtkDataArray* array = fieldData ? fieldData->GetArray(name) : nullptr;
  if (!array || array->GetNumberOfTuples() != 1 || array->GetNumberOfComponents() != 1)
  {
    error = std::string("the reference has no field ") + name;
    return false;
  }
  value = array->GetTuple1(0);
  if (!std::isfinite(value))
  {
    error = std::string("the reference's field ") + name + " is not a finite number";
    return false;
  }
  return true;
}

bool wholeNumber(double value)
{
  return value == std::floor(value) && std::abs(value) < 1e15;
}

} // namespace

const char* const ReferenceFieldNames[] = { "PatchCenterIds", "PatchSizes",
  "WatermarkFormatVersion", "WatermarkMessageLength", "WatermarkChipRate", "WatermarkBandStart",
  "WatermarkBandLength", "WatermarkStrength", "WatermarkAlpha", "WatermarkMethod",
  "WatermarkChecksumBits", "WatermarkChannelCode", "WatermarkDepartures" };
const int NumberOfReferenceFieldNames =
  static_cast<int>(sizeof(ReferenceFieldNames) / sizeof(ReferenceFieldNames[0]));

void writeReferenceFields(
  vtkFieldData* fieldData, const WatermarkLayout& layout, Method method, double strength)
{
  const Departures departures = layout.departures.layoutPart();
  const int version = departures != Departures::of(method).layoutPart()
    ? ReferenceFormatVersionWithDepartures
    : layout.code != ChannelCode::Repetition ? ReferenceFormatVersionWithCode
    : layout.checksumBits > 0                ? ReferenceFormatVersionWithChecksum
    : method != Method::SpectralWatermark    ? ReferenceFormatVersionWithMethod
                                             : ReferenceFormatVersion;
  addInteger(fieldData, FormatVersionName, version);
  if (recordsMethod(version))
  {
    addInteger(fieldData, MethodName, static_cast<int>(method));
  }
  if (recordsChecksum(version))
  {
    addInteger(fieldData, ChecksumBitsName, layout.checksumBits);
  }
  if (version >= ReferenceFormatVersionWithCode)
  {
    addInteger(fieldData, ChannelCodeName, static_cast<int>(layout.code));
  }
  if (version == ReferenceFormatVersionWithDepartures)
  {
    addInteger(fieldData, DeparturesName, static_cast<int>(departures.mask()));
  }
  addInteger(fieldData, MessageLengthName, layout.messageLength);
  addInteger(fieldData, ChipRateName, layout.chipRate);
  addInteger(fieldData, BandStartName, layout.bandStart);
  addInteger(fieldData, BandLengthName, layout.bandLength());
  addReal(fieldData, StrengthName, strength);
  addReal(fieldData, AlphaName, layout.alpha);
}

bool readPatches(vtkPolyData* mesh, ReferenceInfo& info, std::string& error)
{
  vtkDataArray* ids = mesh->GetPointData()->GetArray(PatchIdName);
  vtkDataArray* centers =
    mesh->GetFieldData() ? mesh->GetFieldData()->GetArray(PatchCenterIdsName) : nullptr;
  if (!ids || !centers)
  {
    error = std::string("it has no ") +
      (!ids ? "point array PatchId" : "field array PatchCenterIds") +
      "; make patches first with vtkWatermarkPatchFilter";
    return false;
  }
  if (ids->GetNumberOfComponents() != 1 || ids->GetNumberOfTuples() != mesh->GetNumberOfPoints())
  {
    error = "its PatchId array does not have one value per point";
    return false;
  }
  info.patchIds = getIndexArray(ids);
  info.centers = getIndexArray(centers);
  const Index patches = static_cast<Index>(info.centers.size());
  for (Index v = 0; v < static_cast<Index>(info.patchIds.size()); ++v)
  {
    if (info.patchIds[v] < -1 || info.patchIds[v] >= patches)
    {
      error = "point " + std::to_string(v) + " has PatchId " + std::to_string(info.patchIds[v]) +
        ", outside the " + std::to_string(patches) + " patches of PatchCenterIds";
      return false;
    }
  }
  for (Index p = 0; p < patches; ++p)
  {
    const Index c = info.centers[p];
    if (c < 0 || c >= static_cast<Index>(info.patchIds.size()) || info.patchIds[c] != p)
    {
      error = "PatchCenterIds and PatchId disagree: the centre of patch " + std::to_string(p) +
        " is not in it";
      return false;
    }
  }
  return true;
}

bool readMethod(vtkPolyData* reference, Method& method, std::string& error)
{
  vtkFieldData* fields = reference->GetFieldData();
  method = Method::SpectralWatermark;
  vtkDataArray* version = fields ? fields->GetArray(FormatVersionName) : nullptr;
  const bool withMethod = version && version->GetNumberOfTuples() == 1 &&
    version->GetNumberOfComponents() == 1 && recordsMethod(version->GetTuple1(0));
  if (!withMethod)
  {
    if (fields && fields->GetArray(MethodName))
    {
      error = "the reference records a method but not a format version that has one (" +
        std::to_string(ReferenceFormatVersionWithMethod) + " or " +
        std::to_string(ReferenceFormatVersionWithChecksum) + "): it is damaged";
      return false;
    }
    return true;
  }
  double value = 0.0;
  if (!scalar(fields, MethodName, value, error))
  {
    return false;
  }
  const double v = version->GetTuple1(0);
  const bool known = value == static_cast<double>(static_cast<int>(Method::Ohbuchi2002)) ||
    (v == ReferenceFormatVersionWithDepartures &&
      value == static_cast<double>(static_cast<int>(Method::SpectralWatermark))) ||
    (recordsChecksum(v) &&
      value == static_cast<double>(static_cast<int>(Method::SpectralWatermark)));
  if (!known)
  {
    std::ostringstream text;
    text << "the reference records the method " << value
         << ", which is not one that format version " << v << " records";
    error = text.str();
    return false;
  }
  method = static_cast<Method>(static_cast<int>(value));
  return true;
}

bool resolveMethod(int property, vtkPolyData* reference, Method& method, std::string& error)
{
  if (!readMethod(reference, method, error))
  {
    return false;
  }
  vtkFieldData* fields = reference->GetFieldData();
  if (property >= 0 && !(fields && fields->GetArray(FormatVersionName)))
  {
    // A plain mesh, not a reference: it records nothing, so the property decides.
    method = static_cast<Method>(property);
    return true;
  }
  if (property >= 0 && property != static_cast<int>(method))
  {
    const Method asked = property == static_cast<int>(Method::Ohbuchi2002)
      ? Method::Ohbuchi2002
      : Method::SpectralWatermark;
    error = "the reference was made with the method " + methodName(method) +
      ", and Method asks for " + methodName(asked) +
      "; a reference is read with the method that made it";
    return false;
  }
  return true;
}

namespace
{

/// The departures a reference records: its method's preset before format version 5, and at 5
/// its layout's (the patches' part of the preset does not matter to extraction).
bool readDepartures(
  vtkFieldData* fields, double version, Method method, Departures& departures, std::string& error)
{
  departures = Departures::of(method);
  if (version != ReferenceFormatVersionWithDepartures)
  {
    if (fields->GetArray(DeparturesName))
    {
      error = "the reference records departures but not format version " +
        std::to_string(ReferenceFormatVersionWithDepartures) + ": it is damaged";
      return false;
    }
    return true;
  }
  double value = 0.0;
  if (!scalar(fields, DeparturesName, value, error))
  {
    return false;
  }
  const double layoutMask = static_cast<double>(Departures::all().layoutPart().mask());
  if (!wholeNumber(value) || value < 0.0 || value > layoutMask ||
    (static_cast<unsigned>(value) & ~Departures::all().layoutPart().mask()) != 0u)
  {
    std::ostringstream text;
    text << "the reference records the departures " << value
         << ", which name choices this build does not know";
    error = text.str();
    return false;
  }
  const Departures patches = Departures::of(method);
  departures = Departures::fromMask(static_cast<unsigned>(value))
                 .with(Departure::PatchPartition, patches.has(Departure::PatchPartition))
                 .with(Departure::SeedDirection, patches.has(Departure::SeedDirection));
  return true;
}

/// The code a reference records: repetition before format version 4.
bool readChannelCode(
  vtkFieldData* fields, double version, WatermarkLayout& layout, std::string& error)
{
  layout.code = ChannelCode::Repetition;
  if (version < ReferenceFormatVersionWithCode)
  {
    if (fields->GetArray(ChannelCodeName))
    {
      error = "the reference records a channel code but not format version " +
        std::to_string(ReferenceFormatVersionWithCode) + ": it is damaged";
      return false;
    }
    return true;
  }
  double value = 0.0;
  if (!scalar(fields, ChannelCodeName, value, error))
  {
    return false;
  }
  const bool repetition = value == static_cast<double>(static_cast<int>(ChannelCode::Repetition));
  if (repetition && version == ReferenceFormatVersionWithDepartures)
  {
    return true;
  }
  if (value != static_cast<double>(static_cast<int>(ChannelCode::Convolutional)) ||
    !layout.departures.has(Departure::ChannelCode))
  {
    std::ostringstream text;
    text << "the reference records the channel code " << value
         << ", which is not one that format version " << version << " records for its method";
    error = text.str();
    return false;
  }
  layout.code = ChannelCode::Convolutional;
  return true;
}

} // namespace

bool readReference(vtkPolyData* reference, ReferenceInfo& info, std::string& error)
{
  vtkFieldData* fields = reference->GetFieldData();
  double version = 0.0;
  if (!scalar(fields, FormatVersionName, version, error))
  {
    error += ": it is not a SpectralWatermark reference (embed port 1, or a reference file)";
    return false;
  }
  if (version != ReferenceFormatVersion && !recordsMethod(version))
  {
    std::ostringstream text;
    text << "the reference has format version " << version << ", and this build reads versions "
         << ReferenceFormatVersion << " to " << ReferenceFormatVersionWithDepartures;
    error = text.str();
    return false;
  }
  Method method = Method::SpectralWatermark;
  if (!readMethod(reference, method, error) ||
    !readDepartures(fields, version, method, info.layout.departures, error))
  {
    return false;
  }
  if (!readChannelCode(fields, version, info.layout, error))
  {
    return false;
  }
  double checksumBits = 0.0;
  if (recordsChecksum(version))
  {
    if (!scalar(fields, ChecksumBitsName, checksumBits, error))
    {
      return false;
    }
    if (checksumBits != 0.0 && checksumBits != ChecksumBits)
    {
      std::ostringstream value;
      value << checksumBits;
      error = "the reference records a checksum of " + value.str() +
        " bits; this build knows checksums of " + std::to_string(ChecksumBits) + " bits";
      return false;
    }
  }
  else if (fields->GetArray(ChecksumBitsName))
  {
    error = "the reference records a checksum but not format version " +
      std::to_string(ReferenceFormatVersionWithChecksum) + ": it is damaged";
    return false;
  }
  info.layout.checksumBits = static_cast<Index>(checksumBits);
  double messageLength, chipRate, bandStart, bandLength, strength, alpha;
  if (!scalar(fields, MessageLengthName, messageLength, error) ||
    !scalar(fields, ChipRateName, chipRate, error) ||
    !scalar(fields, BandStartName, bandStart, error) ||
    !scalar(fields, BandLengthName, bandLength, error) ||
    !scalar(fields, StrengthName, strength, error) || !scalar(fields, AlphaName, alpha, error))
  {
    return false;
  }
  if (!wholeNumber(messageLength) || !wholeNumber(chipRate) || !wholeNumber(bandStart) ||
    messageLength < 1 || chipRate < 1 ||
    bandStart < (info.layout.departures.has(Departure::BandSkipsConstant) ? 1 : 0) ||
    !(alpha > 0.0) || (checksumBits > 0 && !info.layout.departures.has(Departure::Checksum)) ||
    !(strength > 0.0) || bandLength != (messageLength + checksumBits) * chipRate ||
    bandLength < static_cast<double>(channelLength(
                   info.layout.code, static_cast<Index>(messageLength + checksumBits))) ||
    bandStart + bandLength > static_cast<double>(reference->GetNumberOfPoints()))
  {
    error = "the reference's watermark fields are inconsistent (message length, chip rate, band "
            "and amplitude, or a band larger than the mesh)";
    return false;
  }
  info.layout.messageLength = static_cast<Index>(messageLength);
  info.layout.chipRate = static_cast<Index>(chipRate);
  info.layout.bandStart = static_cast<Index>(bandStart);
  info.layout.alpha = alpha;
  info.strength = strength;
  std::string patchError;
  if (!readPatches(reference, info, patchError))
  {
    error = "the reference is damaged: " + patchError;
    return false;
  }
  return true;
}

namespace
{

/// `departures` less the paper choices of a filter's PaperChoices; false with `error` set for an
/// unknown name.
bool applyPaperChoices(
  Departures departures, const char* paperChoices, Departures& chosen, std::string& error)
{
  try
  {
    chosen = withPaperChoices(departures, paperChoices ? paperChoices : "");
  }
  catch (const Error& e)
  {
    error = std::string("PaperChoices: ") + e.what();
    return false;
  }
  return true;
}

} // namespace

bool presetDepartures(
  Method method, const char* paperChoices, Departures& departures, std::string& error)
{
  return applyPaperChoices(Departures::of(method), paperChoices, departures, error);
}

bool resolveDepartures(int property, const char* paperChoices, vtkPolyData* reference,
  Departures& departures, std::string& error)
{
  Method method = Method::SpectralWatermark;
  if (!resolveMethod(property, reference, method, error))
  {
    return false;
  }
  vtkFieldData* fields = reference->GetFieldData();
  vtkDataArray* version = fields ? fields->GetArray(FormatVersionName) : nullptr;
  departures = Departures::of(method);
  if (version && version->GetNumberOfTuples() == 1 &&
    !readDepartures(fields, version->GetTuple1(0), method, departures, error))
  {
    return false;
  }
  Departures chosen = departures;
  if (!applyPaperChoices(departures, paperChoices, chosen, error))
  {
    return false;
  }
  // The layout's choices are made at embedding: reading them otherwise would misread the chips.
  for (const Departure d : { Departure::ChipInterleaving, Departure::ChipsPerAxis,
         Departure::BandSkipsConstant, Departure::Checksum, Departure::ChannelCode })
  {
    if (version && departures.has(d) && !chosen.has(d))
    {
      error = "PaperChoices names " + departureName(d) +
        ", which the reference's layout departs from: it is chosen at embedding";
      return false;
    }
  }
  departures = chosen;
  return true;
}

void removeWatermarkArrays(vtkPolyData* mesh)
{
  mesh->GetPointData()->RemoveArray(PatchIdName);
  if (vtkFieldData* fields = mesh->GetFieldData())
  {
    for (int i = 0; i < NumberOfReferenceFieldNames; ++i)
    {
      fields->RemoveArray(ReferenceFieldNames[i]);
    }
  }
}

namespace
{

/// Replaces the input's normals by ones computed on the moved points.
void recomputeNormals(vtkPolyData* mesh, bool pointNormals, bool cellNormals)
{
  // vtkPolyDataNormals passes normals it is given straight through (VTK 9.4 on, and ParaView
  // 5.13's VTK), which would publish the original's normals: it gets the mesh without them.
  auto bare = vtkSmartPointer<vtkPolyData>::New();
  bare->ShallowCopy(mesh);
  bare->GetPointData()->SetNormals(nullptr);
  bare->GetCellData()->SetNormals(nullptr);
  // A triangle mesh's point normals by VTK's fast path, area-weighted: vtkPolyDataNormals took
  // 19 s of a 12.4-million-vertex scan's publication, vtkTriangleMeshPointNormals 3 s.
  const bool triangles = mesh->GetPolys()->IsHomogeneous() == 3 && mesh->GetNumberOfVerts() == 0 &&
    mesh->GetNumberOfLines() == 0 && mesh->GetNumberOfStrips() == 0;
  if (pointNormals && triangles)
  {
    auto fast = vtkSmartPointer<vtkTriangleMeshPointNormals>::New();
    fast->SetInputData(bare);
    fast->Update();
    vtkDataArray* fresh = fast->GetOutput()->GetPointData()->GetNormals();
    fresh->SetName(mesh->GetPointData()->GetNormals()->GetName());
    mesh->GetPointData()->SetNormals(fresh);
    pointNormals = false;
  }
  if (!pointNormals && !cellNormals)
  {
    return;
  }
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(bare);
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

void writePublished(vtkPolyData* input, const std::vector<swm::Point3>& moved, vtkPolyData* output)
{
  output->ShallowCopy(input);
  auto fieldData = vtkSmartPointer<vtkFieldData>::New();
  fieldData->DeepCopy(input->GetFieldData());
  output->SetFieldData(fieldData);
  auto pointData = vtkSmartPointer<vtkPointData>::New();
  pointData->ShallowCopy(input->GetPointData());
  output->GetPointData()->ShallowCopy(pointData);
  removeWatermarkArrays(output);
  setPoints(output, moved, input->GetPoints()->GetDataType());
  const bool pointNormals = input->GetPointData()->GetNormals() != nullptr;
  const bool cellNormals = input->GetCellData()->GetNormals() != nullptr;
  if (pointNormals || cellNormals)
  {
    recomputeNormals(output, pointNormals, cellNormals);
  }
}

} // namespace bridge
} // namespace swm
