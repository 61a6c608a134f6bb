// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
//
// Every filter gives the same output whatever the vtkSMPTools backend and the
// number of threads, run after run; and an abort leaves no partial output.
#include "TestShapes.h"

#include "vtkAccumulationConfidence.h"
#include "vtkCallbackCommand.h"
#include "vtkCenterlineExtraction.h"
#include "vtkDataArray.h"
#include "vtkGeodesicCenterlineGraph.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkNormalAccumulation.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

using namespace testshapes;

namespace
{
// Everything the filters output, flattened: image arrays and graph points.
std::vector<double> Outputs(vtkPolyData* surface)
{
  Pipeline pipeline(surface, 8, false);
  vtkAccumulationConfidence* vote = pipeline.Vote;
  vtkGeodesicCenterlineGraph* graph = pipeline.Graph;
  graph->Update();
  std::vector<double> all;
  vtkImageData* image = vote->GetOutput();
  for (const char* name : { "Accumulation", "Confidence", "Radius" })
  {
    vtkDataArray* a = image->GetPointData()->GetArray(name);
    for (vtkIdType v = 0; v < a->GetNumberOfTuples(); ++v)
    {
      all.push_back(a->GetComponent(v, 0));
    }
  }
  vtkPolyData* g = graph->GetOutput();
  for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i)
  {
    double p[3];
    g->GetPoint(i, p);
    all.insert(all.end(), p, p + 3);
  }
  return all;
}
}

TEST(Threads, SameOutputOnEveryBackendAndThreadCount)
{
  // Flipped faces make the automatic orientation work too; one-sided for votes
  // that are not symmetric.
  auto surface = Reversed(OneSided(TubeSurface(YAxis(4, 16), 0.6), { 0, 0, 1 }), 0.2);
  ASSERT_TRUE(vtkSMPTools::SetBackend("Sequential"));
  const std::vector<double> reference = Outputs(surface);
  ASSERT_GT(reference.size(), 1000u);
  int runs = 0;
  for (const char* backend : { "STDThread", "TBB" })
  {
    if (!vtkSMPTools::SetBackend(backend))
    {
      continue; // not in this VTK
    }
    for (int threads : { 1, 2, 8 })
    {
      vtkSMPTools::Initialize(threads);
      // Some backends cap the count at the number of cores (2 on the CI machine).
      const int got = vtkSMPTools::GetEstimatedNumberOfThreads();
      ASSERT_GE(got, std::min(threads, 2)) << backend;
      std::cout << backend << ": " << threads << " threads asked, " << got << " running\n";
      for (int repeat = 0; repeat < 20; ++repeat, ++runs)
      {
        ASSERT_EQ(Outputs(surface), reference)
          << backend << ", " << threads << " threads, run " << repeat;
      }
    }
  }
  vtkSMPTools::SetBackend("Sequential");
  vtkSMPTools::Initialize(0);
  EXPECT_GE(runs, 60); // at least one threaded backend
}

TEST(Threads, AbortLeavesNoPartialOutput)
{
  auto surface = TubeSurface(YAxis(5, 30), 0.5);
  vtkNew<vtkCenterlineExtraction> extract;
  extract->SetInputData(surface);
  extract->SetAccumulationDistance(8);
  extract->Update();
  ASSERT_GT(extract->GetOutput()->GetNumberOfPoints(), 0);

  // ParaView's abort button sets AbortExecute while the filter runs.
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback(
    [](vtkObject* caller, unsigned long, void*, void*)
    {
      auto* algorithm = static_cast<vtkAlgorithm*>(caller);
      if (algorithm->GetProgress() > 0.05)
      {
        algorithm->SetAbortExecute(1);
      }
    });
  for (int stage = 0; stage < 3; ++stage)
  {
    Pipeline pipeline(surface, 8, false);
    vtkNormalAccumulation* accumulate = pipeline.Accumulate;
    vtkAccumulationConfidence* vote = pipeline.Vote;
    vtkGeodesicCenterlineGraph* graph = pipeline.Graph;
    vtkAlgorithm* aborted[3] = { accumulate, vote, graph };
    aborted[stage]->AddObserver(vtkCommand::ProgressEvent, abort);
    graph->Update();
    EXPECT_EQ(graph->GetOutput()->GetNumberOfPoints(), 0) << "stage " << stage;
    EXPECT_EQ(
      vtkDataSet::SafeDownCast(aborted[stage]->GetOutputDataObject(0))->GetNumberOfPoints(), 0)
      << "stage " << stage;
  }
}
