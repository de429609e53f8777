// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// Every filter, on every input it cannot use, in every input slot: a specific error, empty
// outputs, no crash. The CLI's hostile-file test does the same through files; this is the
// same matrix one level down, where VTK applications and ParaView meet the filters.

#include "vtkConnectivityResample.h"
#include "vtkMeshAlignPowell.h"
#include "vtkMeshAttack.h"
#include "vtkMeshDistortion.h"
#include "vtkSpectralWatermarkEmbed.h"
#include "vtkSpectralWatermarkExtract.h"
#include "vtkWatermarkCarrier.h"
#include "vtkWatermarkCarrierTransfer.h"
#include "vtkWatermarkPatchFilter.h"

#include "swmFigures.h"
#include "swmTestSupport.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace
{

/// An input no filter can use, and the words its error must hold.
struct BadInput
{
  std::string name;
  vtkSmartPointer<vtkPolyData> mesh;
  std::vector<std::string> explanation; // the error names one of these
};

vtkSmartPointer<vtkPolyData> tetrahedron(const std::vector<std::array<double, 3>>& corners)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  for (const auto& p : corners)
  {
    points->InsertNextPoint(p.data());
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType faces[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };
  for (const auto& face : faces)
  {
    polys->InsertNextCell(3, face);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

std::vector<BadInput> badInputs()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<BadInput> inputs;
  inputs.push_back({ "empty", vtkSmartPointer<vtkPolyData>::New(), { "no polygons", "empty" } });

  auto pointsOnly = tetrahedron({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } });
  pointsOnly->SetPolys(nullptr);
  inputs.push_back({ "points only", pointsOnly, { "no polygons" } });

  auto linesOnly = tetrahedron({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } });
  auto line = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType polyline[3] = { 0, 1, 2 };
  line->InsertNextCell(3, polyline);
  linesOnly->SetPolys(nullptr);
  linesOnly->SetLines(line);
  inputs.push_back({ "lines only", linesOnly, { "no polygons" } });

  auto stripsOnly = tetrahedron({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 } });
  auto strip = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType stripIds[4] = { 0, 1, 2, 3 };
  strip->InsertNextCell(4, stripIds);
  stripsOnly->SetPolys(nullptr);
  stripsOnly->SetStrips(strip);
  inputs.push_back({ "strips only", stripsOnly, { "vtkTriangleFilter" } });

  inputs.push_back({ "NaN coordinate",
    tetrahedron({ { 0, 0, 0 }, { 1, nan, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }), { "finite" } });
  inputs.push_back({ "infinite coordinate",
    tetrahedron({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, inf, 0 }, { 0, 0, 1 } }), { "finite" } });
  inputs.push_back(
    { "all points identical", tetrahedron({ { 1, 1, 1 }, { 1, 1, 1 }, { 1, 1, 1 }, { 1, 1, 1 } }),
      { "area", "without extent" } });
  inputs.push_back({ "zero area",
    tetrahedron({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 } }), { "area" } });
  auto pastThePoints = tetrahedron({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } });
  const vtkIdType badFace[3] = { 0, 1, 9 };
  pastThePoints->GetPolys()->InsertNextCell(3, badFace);
  inputs.push_back({ "a polygon past the points", pastThePoints, { "refers to point 9" } });
  auto noPoints = tetrahedron({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } });
  noPoints->SetPoints(vtkSmartPointer<vtkPoints>::New());
  inputs.push_back({ "polygons without points", noPoints, { "but there are 0 points", "empty" } });
  return inputs;
}

/// What one filter run reported.
struct Outcome
{
  std::string errors;
  vtkIdType outputPoints = 0;
};

/// Runs the filter; outputPoints counts the points and rows of all its outputs.
template <typename Filter>
Outcome run(Filter* filter)
{
  swmtest::MessageCatcher catcher(filter);
  filter->Update();
  Outcome outcome;
  outcome.errors = catcher.errors();
  for (int port = 0; port < filter->GetNumberOfOutputPorts(); ++port)
  {
    vtkDataObject* output = filter->GetOutputDataObject(port);
    if (auto* mesh = vtkPolyData::SafeDownCast(output))
    {
      outcome.outputPoints += mesh->GetNumberOfPoints();
    }
    if (auto* table = vtkTable::SafeDownCast(output))
    {
      outcome.outputPoints += table->GetNumberOfRows();
    }
  }
  return outcome;
}

using Slot = std::function<Outcome(vtkPolyData*)>;

/// Every input slot of every filter, with good inputs in the other slots.
std::map<std::string, Slot> inputSlots(const swmtest::Embedded& good)
{
  std::map<std::string, Slot> slots;
  slots["patches"] = [](vtkPolyData* bad)
  {
    vtkNew<vtkWatermarkPatchFilter> filter;
    filter->SetInputData(bad);
    filter->SetPatchSize(3);
    return run(filter.Get());
  };
  slots["embed"] = [](vtkPolyData* bad)
  {
    vtkNew<vtkSpectralWatermarkEmbed> filter;
    filter->SetInputData(bad);
    filter->SetKey("k");
    filter->SetMessage("0xf");
    return run(filter.Get());
  };
  slots["extract, suspect"] = [&](vtkPolyData* bad)
  {
    vtkNew<vtkSpectralWatermarkExtract> filter;
    filter->SetReferenceData(good.reference);
    filter->SetSuspectData(bad);
    filter->SetKey("matrix key");
    return run(filter.Get());
  };
  slots["extract, reference"] = [&](vtkPolyData* bad)
  {
    vtkNew<vtkSpectralWatermarkExtract> filter;
    filter->SetReferenceData(bad);
    filter->SetSuspectData(good.watermarked);
    filter->SetKey("matrix key");
    return run(filter.Get());
  };
  slots["align, suspect"] = [&](vtkPolyData* bad)
  {
    vtkNew<vtkMeshAlignPowell> filter;
    filter->SetSuspectData(bad);
    filter->SetReferenceData(good.reference);
    return run(filter.Get());
  };
  slots["align, reference"] = [&](vtkPolyData* bad)
  {
    vtkNew<vtkMeshAlignPowell> filter;
    filter->SetSuspectData(good.watermarked);
    filter->SetReferenceData(bad);
    return run(filter.Get());
  };
  slots["resample, suspect"] = [&](vtkPolyData* bad)
  {
    vtkNew<vtkConnectivityResample> filter;
    filter->SetReferenceData(good.reference);
    filter->SetSuspectData(bad);
    return run(filter.Get());
  };
  slots["resample, reference"] = [&](vtkPolyData* bad)
  {
    vtkNew<vtkConnectivityResample> filter;
    filter->SetReferenceData(bad);
    filter->SetSuspectData(good.watermarked);
    return run(filter.Get());
  };
  slots["distortion, reference"] = [&](vtkPolyData* bad)
  {
    vtkNew<vtkMeshDistortion> filter;
    filter->SetReferenceData(bad);
    filter->SetDistortedData(good.watermarked);
    return run(filter.Get());
  };
  slots["distortion, distorted"] = [&](vtkPolyData* bad)
  {
    vtkNew<vtkMeshDistortion> filter;
    filter->SetReferenceData(good.reference);
    filter->SetDistortedData(bad);
    return run(filter.Get());
  };
  slots["carrier"] = [](vtkPolyData* bad)
  {
    vtkNew<vtkWatermarkCarrier> filter;
    filter->SetInputData(bad);
    filter->SetTargetNumberOfPoints(1);
    return run(filter.Get());
  };
  // The transfer's three slots, with the bunny as its own carrier in the other two.
  for (int port = 0; port < 3; ++port)
  {
    const char* names[3] = { "mesh", "carrier", "watermarked carrier" };
    slots[std::string("carrier transfer, ") + names[port]] = [&good, port](vtkPolyData* bad)
    {
      vtkNew<vtkWatermarkCarrierTransfer> filter;
      filter->SetMeshData(port == 0 ? bad : good.reference.Get());
      filter->SetCarrierData(port == 1 ? bad : good.reference.Get());
      filter->SetWatermarkedCarrierData(port == 2 ? bad : good.watermarked.Get());
      return run(filter.Get());
    };
  }
  for (int type = vtkMeshAttack::NOISE; type <= vtkMeshAttack::IMPLICIT_REMESHING; ++type)
  {
    slots["attack " + std::to_string(type)] = [type](vtkPolyData* bad)
    {
      vtkNew<vtkMeshAttack> filter;
      filter->SetInputData(bad);
      filter->SetAttackType(type);
      return run(filter.Get());
    };
  }
  return slots;
}

} // namespace

TEST(BadInputMatrix, EveryFilterRefusesEveryUnusableInputInEverySlot)
{
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_libigl_3485v.off"));
  const swmtest::Embedded good = swmtest::embed(bunny, 1000, "matrix key", "0xbeef", 3, 0.002);
  ASSERT_EQ(good.errors, "");
  const std::map<std::string, Slot> slots = inputSlots(good);

  int cases = 0;
  for (const BadInput& input : badInputs())
  {
    for (const auto& [slot, runSlot] : slots)
    {
      const Outcome outcome = runSlot(input.mesh);
      const std::string where = slot + " on " + input.name + ": ";
      EXPECT_NE(outcome.errors, "") << where << "no error";
      EXPECT_EQ(outcome.outputPoints, 0) << where << "an output";
      // Extraction checks the reference's polygons, then its fields, then the suspect's points.
      std::vector<std::string> explanation = input.explanation;
      if (slot == "extract, reference")
      {
        explanation.push_back("not a SpectralWatermark reference");
      }
      if (slot == "extract, suspect")
      {
        explanation = { "resample it onto the reference first" };
      }
      bool explained = false;
      for (const std::string& word : explanation)
      {
        explained = explained || outcome.errors.find(word) != std::string::npos;
      }
      EXPECT_TRUE(explained) << where << "the error does not say why: " << outcome.errors;
      ++cases;
    }
  }
  EXPECT_EQ(cases, 10 * 23);
  swmtest::recordFigure("bad_input_cases", cases);
}

TEST(BadInputMatrix, ExtractRefusesASuspectWithTheReferencesCellsButBadPoints)
{
  // The suspect slots above stop at the point count; these get past it.
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_libigl_3485v.off"));
  const swmtest::Embedded good = swmtest::embed(bunny, 1000, "matrix key", "0xbeef", 3, 0.002);
  ASSERT_EQ(good.errors, "");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double bad : { nan, inf })
  {
    auto suspect = vtkSmartPointer<vtkPolyData>::New();
    suspect->DeepCopy(good.watermarked);
    suspect->GetPoints()->SetPoint(17, 0.0, bad, 0.0);
    vtkNew<vtkSpectralWatermarkExtract> filter;
    filter->SetReferenceData(good.reference);
    filter->SetSuspectData(suspect);
    filter->SetKey("matrix key");
    const Outcome outcome = run(filter.Get());
    EXPECT_NE(outcome.errors.find("point 17 has a coordinate that is not a finite number"),
      std::string::npos)
      << outcome.errors;
    EXPECT_EQ(outcome.outputPoints, 0);
  }
}
