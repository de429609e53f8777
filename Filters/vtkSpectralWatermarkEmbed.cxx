// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpectralWatermarkEmbed.h"

#include "swmReference.h"
#include "swmVTKBridge.h"

#include "swm/mesh/Geometry.h"
#include "swm/watermark/Embedding.h"
#include "swm/watermark/KeyFile.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkSpectralWatermarkEmbed);

namespace
{

/// The reference: the original mesh with its patches and the layout, never the key.
void writeReference(vtkPolyData* input, const swm::WatermarkLayout& layout, swm::Method method,
  double strength, vtkPolyData* output)
{
  output->ShallowCopy(input);
  auto fields = vtkSmartPointer<vtkFieldData>::New();
  fields->ShallowCopy(input->GetFieldData());
  swm::bridge::writeReferenceFields(fields, layout, method, strength);
  output->SetFieldData(fields);
}

} // namespace

//------------------------------------------------------------------------------
vtkSpectralWatermarkEmbed::vtkSpectralWatermarkEmbed()
  : vtkSpectralWatermarkKeyedAlgorithm("embed", "Embedding")
{
  this->SetNumberOfOutputPorts(2);
  // The eigen-solves, one per patch, are shared by the MPI ranks (swm::distributedFor()).
  this->SharesWorkAcrossRanks = true;
}

//------------------------------------------------------------------------------
vtkSpectralWatermarkEmbed::~vtkSpectralWatermarkEmbed()
{
  this->SetPaperChoices(nullptr);
  this->SetMessage(nullptr);
}

//------------------------------------------------------------------------------
int vtkSpectralWatermarkEmbed::GetInputPortKeptByOutput(int outputPort)
{
  return outputPort == 0 || outputPort == 1 ? 0 : -1;
}

//------------------------------------------------------------------------------
int vtkSpectralWatermarkEmbed::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  swm::SecretKey key;
  if (!this->ResolveKey(key.value))
  {
    return 0;
  }
  if (!this->Message || !*this->Message)
  {
    return this->Fail("no Message was set");
  }
  swm::SurfaceMesh mesh;
  swm::bridge::ReferenceInfo patches;
  std::string error;
  if (!this->ReadSurface(input, "input", mesh))
  {
    return 0;
  }
  if (!swm::bridge::readPatches(input, patches, error))
  {
    return this->Fail("the input: " + error);
  }

  // The watermark: every patch's low frequencies, from the band start on, carry the message.
  const swm::Bits message = swm::parseMessage(this->Message);
  swm::WatermarkLayout layout;
  layout.messageLength = static_cast<swm::Index>(message.size());
  layout.chipRate = this->ChipRate;
  const swm::Method method =
    this->Method == METHOD_OHBUCHI2002 ? swm::Method::Ohbuchi2002 : swm::Method::SpectralWatermark;
  if (!swm::bridge::presetDepartures(method, this->PaperChoices, layout.departures, error))
  {
    return this->Fail(error);
  }
  // The paper's eq. 4 indexes the band from the first coefficient, the constant eigenvector.
  layout.bandStart = layout.departures.has(swm::Departure::BandSkipsConstant) ? this->BandStart : 0;
  // A checksum after the message lets extraction tell a correct message from one with errors;
  // the paper's payload is the message alone.
  layout.checksumBits = layout.departures.has(swm::Departure::Checksum) ? swm::ChecksumBits : 0;
  const std::vector<std::vector<swm::Index>> patchVertices =
    swm::patchVertexLists(patches.patchIds, static_cast<swm::Index>(patches.centers.size()));
  if (layout.chipRate == 0 && !patchVertices.empty())
  {
    size_t smallest = patchVertices.front().size();
    for (const auto& patch : patchVertices)
    {
      smallest = std::min(smallest, patch.size());
    }
    layout.chipRate = swm::automaticChipRate(
      static_cast<swm::Index>(smallest), layout.payloadLength(), layout.bandStart);
  }
  layout.code = layout.departures.has(swm::Departure::ChannelCode) &&
      this->ChannelCode != CHANNEL_CODE_REPETITION
    ? swm::ChannelCode::Convolutional
    : swm::ChannelCode::Repetition;
  if (this->ChannelCode == CHANNEL_CODE_AUTOMATIC && layout.bandLength() < layout.channelLength())
  {
    // Too few chips for the code's channel bits: each payload bit is repeated instead.
    layout.code = swm::ChannelCode::Repetition;
  }
  layout.alpha = this->Strength * swm::longestBoundingBoxEdge(mesh.points);
  if (!(layout.alpha > 0.0))
  {
    return this->Fail("the Strength must be positive");
  }
  const bool targeted = this->TargetMRMS > 0.0;
  swm::EmbeddingResult result = swm::embedWatermark(mesh.points,
    swm::MeshGraph::fromPolygons(mesh.points, mesh.polygons), patchVertices, message,
    swm::ChipSequence(key.value), layout, swm::bridge::execution(this, 0.0, targeted ? 0.6 : 0.95));
  double strength = this->Strength;
  if (targeted)
  {
    // The embedding is linear in the strength: scaling its displacement is embedding at the
    // scaled strength, so the eigen-solves are not repeated.
    const double scale = swm::scaleForTargetMRMS(
      mesh, result.points, this->TargetMRMS, 0.005, swm::bridge::execution(this, 0.6, 0.95));
    result.points = swm::scaledDisplacement(mesh.points, result.points, scale);
    strength *= scale;
    layout.alpha *= scale;
  }

  swm::bridge::writePublished(input, result.points, vtkPolyData::GetData(outputVector, 0));
  writeReference(input, layout, method, strength, vtkPolyData::GetData(outputVector, 1));
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSpectralWatermarkEmbed::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Message: " << (this->Message ? this->Message : "(none)") << "\n";
  os << indent << "ChipRate: " << this->ChipRate << "\n";
  os << indent << "Strength: " << this->Strength << "\n";
  os << indent << "TargetMRMS: " << this->TargetMRMS << "\n";
  os << indent << "BandStart: " << this->BandStart << "\n";
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "PaperChoices: " << (this->PaperChoices ? this->PaperChoices : "(none)") << "\n";
  os << indent << "ChannelCode: " << this->ChannelCode << "\n";
}
