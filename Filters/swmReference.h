// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmReference_h
#define swmReference_h

// The reference mesh's watermark fields: their names, how embedding writes them, and how
// extraction reads and checks them. Private to the module.

#include "swm/watermark/WatermarkLayout.h"

#include <string>
#include <vector>

class vtkFieldData;
class vtkPolyData;

namespace swm
{
namespace bridge
{

/// Format of the watermark fields of a reference made with Method::SpectralWatermark.
constexpr int ReferenceFormatVersion = 1;
/// Format of a reference made with another method: it adds `WatermarkMethod`, and its own
/// version number makes builds that predate methods refuse it rather than misread it.
constexpr int ReferenceFormatVersionWithMethod = 2;
/// Format of a reference whose payload holds a checksum after the message: it records
/// `WatermarkMethod` and `WatermarkChecksumBits`, and builds that predate checksums refuse it
/// rather than read the checksum as part of the message.
constexpr int ReferenceFormatVersionWithChecksum = 3;
/// Format of a reference whose channel bits are the payload under a code other than
/// repetition: it adds `WatermarkChannelCode` to version 3, and builds that predate codes
/// refuse it rather than read the code's channel bits as the payload.
constexpr int ReferenceFormatVersionWithCode = 4;
/// Format of a reference whose layout follows the paper in some choices and departs from it in
/// others (see swm::Departure), as the benchmark's ablation makes them: it records
/// `WatermarkMethod` (the preset it started from), `WatermarkChecksumBits`,
/// `WatermarkChannelCode` and `WatermarkDepartures` (swm::Departures::mask() of the layout's).
/// A reference that follows one preset exactly keeps its earlier version.
constexpr int ReferenceFormatVersionWithDepartures = 5;

/// The names of everything the embedding adds: the published mesh must carry none of them.
extern const char* const PatchIdName;
extern const char* const PatchCenterIdsName;
extern const char* const PatchSizesName;
extern const char* const ReferenceFieldNames[];
extern const int NumberOfReferenceFieldNames;

/// What a reference holds besides the mesh.
struct ReferenceInfo
{
  WatermarkLayout layout;
  double strength = 0.0;
  std::vector<Index> patchIds;
  std::vector<Index> centers;
};

/// Writes the layout, the preset it started from and the strength as field data, with the
/// format version.
void writeReferenceFields(
  vtkFieldData* fieldData, const WatermarkLayout& layout, Method method, double strength);

/// Reads the patches (PatchId, PatchCenterIds) of a mesh; false with `error` set when they are
/// missing or inconsistent.
bool readPatches(vtkPolyData* mesh, ReferenceInfo& info, std::string& error);

/// Reads and checks everything extraction needs from a reference; false with `error` set.
bool readReference(vtkPolyData* reference, ReferenceInfo& info, std::string& error);

/**
 * The method a reference records (Method::SpectralWatermark for a mesh without watermark
 * fields, and for a version 1 reference); false with `error` set for an unknown or damaged one.
 */
bool readMethod(vtkPolyData* reference, Method& method, std::string& error);

/**
 * The method a filter's `Method` property selects for this reference: what the reference
 * records for METHOD_FROM_REFERENCE (-1); false with `error` set when the reference records
 * another method than the property names, so that a reference is never read with the other.
 */
bool resolveMethod(int property, vtkPolyData* reference, Method& method, std::string& error);

/// The departures of `method`'s preset less the paper choices that `paperChoices` names (a
/// filter's PaperChoices, see swm::withPaperChoices()); false with `error` set for an unknown
/// name.
bool presetDepartures(
  Method method, const char* paperChoices, Departures& departures, std::string& error);

/**
 * The departures a filter follows (see swm::Departure): those the reference records (its
 * layout's, with the rest of its method's preset), or the preset of the filter's `Method` for a
 * mesh that is not a reference, less the paper choices that `paperChoices` names (see
 * swm::withPaperChoices()). False with `error` set as resolveMethod() does, for an unknown name,
 * and for a paper choice of the layout that the reference departs from: those are made at
 * embedding.
 */
bool resolveDepartures(int property, const char* paperChoices, vtkPolyData* reference,
  Departures& departures, std::string& error);

/// Removes every array the embedding adds from the mesh's point and field data.
void removeWatermarkArrays(vtkPolyData* mesh);

/**
 * The mesh to publish: `input`'s cells and arrays with the `moved` points (of the input's
 * point type), no trace of the watermark (removeWatermarkArrays()), and normals recomputed on
 * the moved points where the input had them.
 */
void writePublished(vtkPolyData* input, const std::vector<Point3>& moved, vtkPolyData* output);

} // namespace bridge
} // namespace swm

#endif
