// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkWatermarkCarrier.h"
#include "vtkWatermarkCarrierTransfer.h"

#include "swmTestSupport.h"
#include "swmVTKBridge.h"

#include "swm/mesh/TriangleBVH.h"

#include "vtkFieldData.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"

#include <cmath>

namespace
{

vtkSmartPointer<vtkPolyData> loopSubdivided(vtkPolyData* mesh)
{
  auto loop = vtkSmartPointer<vtkLoopSubdivisionFilter>::New();
  loop->SetInputData(mesh);
  loop->SetNumberOfSubdivisions(1);
  loop->Update();
  return loop->GetOutput();
}

vtkSmartPointer<vtkPolyData> carrierOf(vtkPolyData* mesh, vtkIdType target, std::string& errors)
{
  auto carrier = vtkSmartPointer<vtkWatermarkCarrier>::New();
  carrier->SetInputData(mesh);
  carrier->SetTargetNumberOfPoints(target);
  swmtest::MessageCatcher catcher(carrier);
  carrier->Update();
  errors = catcher.errors();
  return carrier->GetOutput();
}

/// The transfer's output and errors.
vtkSmartPointer<vtkPolyData> transfer(
  vtkPolyData* mesh, vtkPolyData* carrier, vtkPolyData* watermarked, std::string& errors)
{
  auto filter = vtkSmartPointer<vtkWatermarkCarrierTransfer>::New();
  filter->SetMeshData(mesh);
  filter->SetCarrierData(carrier);
  filter->SetWatermarkedCarrierData(watermarked);
  swmtest::MessageCatcher catcher(filter);
  filter->Update();
  errors = catcher.errors();
  return filter->GetOutput();
}

} // namespace

TEST(WatermarkCarrier, AMeshOfAtMostTwiceTheTargetIsItsOwnCarrier)
{
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_libigl_3485v.off"));
  std::string errors;
  for (const vtkIdType target : { vtkIdType(0), vtkIdType(1743), vtkIdType(5000) })
  {
    vtkSmartPointer<vtkPolyData> carrier = carrierOf(bunny, target, errors);
    EXPECT_EQ(errors, "");
    EXPECT_EQ(carrier->GetPoints()->GetData(), bunny->GetPoints()->GetData()) << target;
    EXPECT_EQ(carrier->GetFieldData()->GetArray("WatermarkCarrierOf"), nullptr);
  }
  EXPECT_FALSE(vtkWatermarkCarrier::Simplifies(3486, 1743));
  EXPECT_TRUE(vtkWatermarkCarrier::Simplifies(3487, 1743));
  EXPECT_FALSE(vtkWatermarkCarrier::Simplifies(1 << 30, 0));
}

TEST(WatermarkCarrier, TheCarrierLiesOnTheMeshWithAboutTheTargetSize)
{
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_closed_34835v.off"));
  // 34,835 vertices: decimation alone; after a Loop step, 139,310: clustering first.
  for (const vtkIdType target : { vtkIdType(8000), vtkIdType(30000) })
  {
    vtkSmartPointer<vtkPolyData> mesh = target == 8000 ? bunny : loopSubdivided(bunny);
    std::string errors;
    vtkSmartPointer<vtkPolyData> carrier = carrierOf(mesh, target, errors);
    ASSERT_EQ(errors, "");
    const vtkIdType n = carrier->GetNumberOfPoints();
    EXPECT_GT(n, 0.95 * target) << target;
    EXPECT_LT(n, 1.05 * target) << target;
    ASSERT_NE(carrier->GetFieldData()->GetArray("WatermarkCarrierOf"), nullptr);
    EXPECT_EQ(carrier->GetFieldData()->GetArray("WatermarkCarrierOf")->GetTuple1(0),
      mesh->GetNumberOfPoints());
    std::vector<swm::Point3> meshPoints;
    std::vector<swm::Point3> carrierPoints;
    ASSERT_TRUE(swm::bridge::getFinitePoints(mesh, meshPoints, errors));
    ASSERT_TRUE(swm::bridge::getFinitePoints(carrier, carrierPoints, errors));
    const swm::TriangleBVH surface(meshPoints, swm::bridge::getPolygons(mesh));
    double worst = 0.0;
    for (const swm::Point3& p : carrierPoints)
    {
      worst = std::max(worst, surface.closestDistance(p));
    }
    // On it up to the rounding of the input's point type (float after Loop subdivision).
    const double rounding = mesh->GetPoints()->GetDataType() == VTK_FLOAT ? 1e-7 : 1e-12;
    EXPECT_LT(worst, rounding * mesh->GetLength()) << target;
    // And the mesh lies near the carrier: the simplification keeps the shape.
    const swm::TriangleBVH carrierSurface(carrierPoints, swm::bridge::getPolygons(carrier));
    double farthest = 0.0;
    for (const swm::Point3& p : meshPoints)
    {
      farthest = std::max(farthest, carrierSurface.closestDistance(p));
    }
    EXPECT_LT(farthest, 0.01 * mesh->GetLength()) << target;
  }
}

TEST(WatermarkCarrierTransfer, MovesTheMeshByTheCarriersDisplacementAndKeepsItsArrays)
{
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_closed_34835v.off"));
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(bunny);
  normals->SplittingOff();
  normals->Update();
  vtkSmartPointer<vtkPolyData> mesh = normals->GetOutput();
  std::string errors;
  vtkSmartPointer<vtkPolyData> carrier = carrierOf(mesh, 5000, errors);
  ASSERT_EQ(errors, "");
  // The carrier translated by 1% of the diagonal: every vertex moves by exactly that.
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->DeepCopy(carrier);
  const double shift = 0.01 * mesh->GetLength();
  for (vtkIdType i = 0; i < moved->GetNumberOfPoints(); ++i)
  {
    double p[3];
    moved->GetPoint(i, p);
    p[1] += shift;
    moved->GetPoints()->SetPoint(i, p);
  }
  vtkSmartPointer<vtkPolyData> published = transfer(mesh, carrier, moved, errors);
  ASSERT_EQ(errors, "");
  ASSERT_EQ(published->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  EXPECT_EQ(published->GetNumberOfPolys(), mesh->GetNumberOfPolys());
  double worst = 0.0;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double a[3];
    double b[3];
    mesh->GetPoint(i, a);
    published->GetPoint(i, b);
    worst = std::max(
      { worst, std::abs(b[0] - a[0]), std::abs(b[1] - a[1] - shift), std::abs(b[2] - a[2]) });
  }
  // The points keep the input's type: float rounding, far below the shift.
  EXPECT_LT(worst, 1e-6 * mesh->GetLength());
  ASSERT_NE(published->GetPointData()->GetNormals(), nullptr);
  EXPECT_NE(published->GetPointData()->GetNormals(), mesh->GetPointData()->GetNormals());

  // A mesh that is its own carrier gets the watermarked carrier itself.
  vtkSmartPointer<vtkPolyData> itself = transfer(carrier, carrier, moved, errors);
  EXPECT_EQ(errors, "");
  EXPECT_EQ(itself->GetPoints()->GetData(), moved->GetPoints()->GetData());
}

TEST(WatermarkCarrierTransfer, RefusesACarrierThatIsNotTheWatermarkedOnesOriginal)
{
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_closed_34835v.off"));
  vtkSmartPointer<vtkPolyData> small =
    swmtest::readMesh(swmtest::dataFile("bunny_libigl_3485v.off"));
  std::string errors;
  vtkSmartPointer<vtkPolyData> published = transfer(bunny, small, bunny, errors);
  EXPECT_NE(errors.find("the watermarked carrier is not the carrier moved"), std::string::npos)
    << errors;
  EXPECT_EQ(published->GetNumberOfPoints(), 0);
  auto missing = vtkSmartPointer<vtkWatermarkCarrierTransfer>::New();
  missing->SetMeshData(bunny);
  swmtest::MessageCatcher catcher(missing);
  missing->Update();
  EXPECT_NE(catcher.errors(), "");
}
