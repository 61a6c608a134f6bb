// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "TestShapes.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkOFFReader.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace testshapes;

namespace
{
using Read = ReadResult;

Read ReadText(const std::string& text, const std::string& name)
{
  return ReadAsFile<vtkOFFReader>(text, name);
}

const char* Tetrahedron = "OFF\n"
                          "# a tetrahedron\n"
                          "4 4 6\n"
                          "0 0 0\n"
                          "1 0 0\n"
                          "0 1 0\n"
                          "0 0 1   # apex\n"
                          "3 0 2 1\n"
                          "3 0 1 3\n"
                          "3 0 3 2\n"
                          "3 1 2 3\n";
}

TEST(OFFReader, ReadsATriangleMesh)
{
  Read r = ReadText(Tetrahedron, "tetra.off");
  ASSERT_TRUE(r.Errors.empty()) << r.Errors;
  EXPECT_EQ(r.Output->GetNumberOfPoints(), 4);
  EXPECT_EQ(r.Output->GetNumberOfPolys(), 4);
  double p[3];
  r.Output->GetPoint(3, p);
  EXPECT_EQ(p[2], 1.0);
}

TEST(OFFReader, ReadsPolygonsColoursAndCountsOnTheHeaderLine)
{
  Read r = ReadText("COFF 4 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n"
                    "0 1 0 9 9 9 255\n4 0 1 2 3 1 0 0\n",
    "quad.off");
  ASSERT_TRUE(r.Errors.empty()) << r.Errors;
  EXPECT_EQ(r.Output->GetNumberOfPolys(), 1);
  EXPECT_EQ(r.Output->GetPolys()->GetMaxCellSize(), 4);
}

TEST(OFFReader, ReadsAnOrientedPointCloud)
{
  Read r = ReadText("NOFF\n2 0 0\n0 0 0 0 0 1\n1 0 0 0 1 0\n", "cloud.off");
  ASSERT_TRUE(r.Errors.empty()) << r.Errors;
  EXPECT_EQ(r.Output->GetNumberOfPoints(), 2);
  EXPECT_EQ(r.Output->GetNumberOfVerts(), 2);
  EXPECT_EQ(r.Output->GetNumberOfPolys(), 0);
  vtkDataArray* normals = r.Output->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  EXPECT_EQ(normals->GetComponent(1, 1), 1.0);
}

TEST(OFFReader, ReadsTheSampleInData)
{
  vtkNew<vtkOFFReader> reader;
  reader->SetFileName(CENTERLINEVOTE_DATA_DIR "/y-branch-partial.off");
  EXPECT_EQ(vtkOFFReader::CanReadFile(CENTERLINEVOTE_DATA_DIR "/y-branch-partial.off"), 1);
  reader->Update();
  EXPECT_GT(reader->GetOutput()->GetNumberOfPolys(), 1000);
}

// Each malformed file gives an error that names the problem, and an empty output.
struct BadFile
{
  const char* Name;
  const char* Text;
  const char* Expected;
};

class OFFReaderBadFile : public testing::TestWithParam<BadFile>
{
};

TEST_P(OFFReaderBadFile, IsRefusedWithAClearError)
{
  const BadFile& bad = GetParam();
  Read r = ReadText(bad.Text, std::string(bad.Name) + ".off");
  EXPECT_NE(r.Errors.find(bad.Expected), std::string::npos) << "got: " << r.Errors;
  EXPECT_EQ(r.Output->GetNumberOfPoints(), 0);
  EXPECT_EQ(r.Output->GetNumberOfCells(), 0);
}

INSTANTIATE_TEST_SUITE_P(Malformed, OFFReaderBadFile,
  testing::Values(BadFile{ "Empty", "", "empty" },
    BadFile{ "CommentsOnly", "# nothing\n\n", "empty" },
    BadFile{ "OtherFormat", "ply\nformat ascii 1.0\n", "not an OFF file" },
    BadFile{ "Binary", "OFF BINARY\n", "binary" },
    BadFile{ "FourDimensional", "4OFF\n1 0 0\n0 0 0 0\n", "only 3D" },
    BadFile{ "NoCounts", "OFF\n", "ends before" },
    BadFile{ "BadCounts", "OFF\n3 x 0\n", "expected the counts" },
    BadFile{ "NegativeCounts", "OFF\n-3 1 0\n", "expected the counts" },
    BadFile{ "HugeCounts", "OFF\n1000000000 1 0\n0 0 0\n", "larger than the file" },
    BadFile{ "TruncatedVertices", "OFF\n3 1 0\n0 0 0\n1 0 0\n", "after 2 of its 3 vertices" },
    BadFile{
      "TruncatedFaces", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "after 1 of its 2 faces" },
    BadFile{
      "ShortVertex", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "line 4: vertex 1 needs 3" },
    BadFile{ "NaNVertex", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", "non-finite" },
    BadFile{ "InfiniteVertex", "OFF\n3 1 0\n0 0 0\ninf 0 0\n0 1 0\n3 0 1 2\n", "non-finite" },
    BadFile{ "IndexOutOfRange", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "outside [0, 3)" },
    BadFile{ "TwoVertexFace", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "at least 3" },
    BadFile{ "ShortFace", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "fewer than its 3" },
    BadFile{ "NormalsMissing", "NOFF\n1 0 0\n0 0 0\n", "needs 6 numbers" }),
  [](const testing::TestParamInfo<BadFile>& info) { return std::string(info.param.Name); });

TEST(OFFReader, ReadsFromAnInputString)
{
  vtkNew<vtkOFFReader> reader;
  reader->ReadFromInputStringOn();
  reader->SetInputString(Tetrahedron);
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPolys(), 4);
  reader->SetInputString("OFF\n1 1 0\n0 0 0\n3 0 0 0\n");
  reader->Update(); // a new string re-executes the reader
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPolys(), 1);
}

TEST(OFFReader, FuzzCorpusAndRegressionsReadSafely)
{
  // Testing/Data/fuzz-off: the fuzzer's seeds and every input that ever broke the
  // reader. Each gives a valid mesh or an error with an empty output.
  int files = 0;
  for (const auto& entry :
    std::filesystem::directory_iterator(CENTERLINEVOTE_TEST_DATA_DIR "/fuzz-off"))
  {
    ++files;
    vtkNew<vtkOFFReader> reader;
    reader->SetFileName(entry.path().string().c_str());
    MessageLog log;
    log.Watch(reader);
    reader->Update();
    vtkPolyData* mesh = reader->GetOutput();
    if (!log.Errors().empty())
    {
      EXPECT_EQ(mesh->GetNumberOfPoints(), 0) << entry.path();
      continue;
    }
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      double p[3];
      mesh->GetPoint(i, p);
      ASSERT_TRUE(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
        << entry.path();
    }
    auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType k = 0; k < n; ++k)
      {
        ASSERT_TRUE(ids[k] >= 0 && ids[k] < mesh->GetNumberOfPoints()) << entry.path();
      }
    }
  }
  EXPECT_GE(files, 5);
}

TEST(OFFReader, MissingFileIsRefused)
{
  vtkNew<vtkOFFReader> reader;
  reader->SetFileName("/nonexistent/surface.off");
  MessageLog log;
  log.Watch(reader);
  reader->Update();
  EXPECT_NE(log.Errors().find("Cannot open"), std::string::npos) << log.Errors();
  EXPECT_EQ(vtkOFFReader::CanReadFile("/nonexistent/surface.off"), 0);
}
