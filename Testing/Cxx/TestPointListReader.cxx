// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "TestShapes.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointListReader.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

using namespace testshapes;

namespace
{
using Read = ReadResult;

Read ReadText(const std::string& text, const std::string& name = "points.xyz")
{
  return ReadAsFile<vtkPointListReader>(text, name);
}

void ExpectPoint(vtkPolyData* cloud, vtkIdType i, double x, double y, double z)
{
  double p[3];
  cloud->GetPoint(i, p);
  EXPECT_DOUBLE_EQ(p[0], x) << i;
  EXPECT_DOUBLE_EQ(p[1], y) << i;
  EXPECT_DOUBLE_EQ(p[2], z) << i;
}

void ExpectNormal(vtkPolyData* cloud, vtkIdType i, double x, double y, double z)
{
  vtkDataArray* normals = cloud->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  double n[3];
  normals->GetTuple(i, n);
  EXPECT_FLOAT_EQ(n[0], x) << i;
  EXPECT_FLOAT_EQ(n[1], y) << i;
  EXPECT_FLOAT_EQ(n[2], z) << i;
}
}

TEST(PointListReader, ReadsBlankSeparatedPoints)
{
  Read r = ReadText("# a scan\n1 2 3\n4\t5  6\n\n-7e-1 +8 9.5   # last\n");
  ASSERT_TRUE(r.Errors.empty()) << r.Errors;
  ASSERT_EQ(r.Output->GetNumberOfPoints(), 3);
  EXPECT_EQ(r.Output->GetNumberOfVerts(), 3) << "one vertex cell a point, for ParaView";
  EXPECT_EQ(r.Output->GetPointData()->GetNormals(), nullptr);
  ExpectPoint(r.Output, 0, 1, 2, 3);
  ExpectPoint(r.Output, 1, 4, 5, 6);
  ExpectPoint(r.Output, 2, -0.7, 8, 9.5);
}

TEST(PointListReader, SixValuesAreAPointAndItsNormal)
{
  Read r = ReadText("0 0 0 1 0 0\n1 0 0 0 1 0\n");
  ASSERT_TRUE(r.Errors.empty()) << r.Errors;
  ExpectNormal(r.Output, 0, 1, 0, 0);
  ExpectNormal(r.Output, 1, 0, 1, 0);
  // Seven (x y z intensity r g b, a .pts line): no normals.
  Read pts = ReadText("2\n0 0 0 10 255 0 0\n1 0 0 12 0 255 0\n", "scan.pts");
  ASSERT_TRUE(pts.Errors.empty()) << pts.Errors;
  ASSERT_EQ(pts.Output->GetNumberOfPoints(), 2) << "the count line of a .pts is skipped";
  EXPECT_EQ(pts.Output->GetPointData()->GetNormals(), nullptr);
}

TEST(PointListReader, AHeaderNamesTheColumns)
{
  // CSV with a header that puts the normal first and adds an intensity column.
  Read r =
    ReadText("Nx,Ny,Nz,intensity,X,Y,Z\n0,0,1,0.5,1.5,2.5,3.5\n0,1,0,0.7,4,5,6\n", "points.csv");
  ASSERT_TRUE(r.Errors.empty()) << r.Errors;
  ASSERT_EQ(r.Output->GetNumberOfPoints(), 2);
  ExpectPoint(r.Output, 0, 1.5, 2.5, 3.5);
  ExpectNormal(r.Output, 0, 0, 0, 1);
  ExpectNormal(r.Output, 1, 0, 1, 0);
  // CloudCompare's header, semicolons.
  Read cc = ReadText("//X;Y;Z;Nx;Ny;Nz\n1;2;3;0;0;-1\n", "cc.txt");
  ASSERT_TRUE(cc.Errors.empty()) << cc.Errors;
  ExpectPoint(cc.Output, 0, 1, 2, 3);
  ExpectNormal(cc.Output, 0, 0, 0, -1);
  // A header that names no normal: six columns are then not a normal.
  Read named = ReadText("x y z r g b\n1 2 3 255 0 0\n");
  ASSERT_TRUE(named.Errors.empty()) << named.Errors;
  EXPECT_EQ(named.Output->GetPointData()->GetNormals(), nullptr);
}

TEST(PointListReader, MalformedListsNameTheLine)
{
  struct Case
  {
    const char* Text;
    const char* Error;
  };
  for (const Case& c : {
         Case{ "", "no point in it" },
         Case{ "x y z\n", "no point in it" },
         Case{ "1 2\n3 4\n", "line 1: a point needs three coordinates x y z, and this line has 2" },
         Case{ "1 2 3\n4 5\n", "line 2: expected 3 values, as on line 1, and found 2" },
         Case{ "1 2 3\n4 5 6 7\n", "line 2: expected 3 values, as on line 1, and found more" },
         Case{ "1 2 3\n\n4 five 6\n", "line 3: 'five' is not a number" },
         Case{ "1 2 3\n4 nan 6\n", "line 2: value 2 is not finite" },
         Case{ "1,2,3\n4,inf,6\n", "line 2: value 2 is not finite" },
       })
  {
    Read r = ReadText(c.Text);
    EXPECT_NE(r.Errors.find(c.Error), std::string::npos) << c.Text << " -> " << r.Errors;
    EXPECT_EQ(r.Output->GetNumberOfPoints(), 0) << c.Text;
  }
}

TEST(PointListReader, CanReadFileLooksForAPoint)
{
  const std::string yes = TempPath("yes.xyz"), no = TempPath("no.xyz");
  std::ofstream(yes) << "x,y,z\n1,2,3\n";
  std::ofstream(no) << "solid ascii\nfacet normal 0 0 1\n";
  EXPECT_EQ(vtkPointListReader::CanReadFile(yes.c_str()), 1);
  EXPECT_EQ(vtkPointListReader::CanReadFile(no.c_str()), 0);
  EXPECT_EQ(vtkPointListReader::CanReadFile("/no/such/file.xyz"), 0);
  std::remove(yes.c_str());
  std::remove(no.c_str());
}
