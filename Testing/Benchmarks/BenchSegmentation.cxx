// SPDX-License-Identifier: GPL-3.0-or-later
// Min-cut segmentation (graph build + maxflow + components) on the turbine blade (99,519
// vertices), the blade split 1-to-4 then 1-to-3 at face centroids (1,194,076 vertices) and
// split 1-to-4 twice (1,592,274), the goal being under 2 s for 1,000,000 vertices on 2
// cores. A similarity map stands in as eight spherical
// "similar" blobs with a score falling off with the distance from them. Reports the filter end
// to end (first run: conversion, orientation, dual graph; re-run: graph cached) and the kernel
// steps, and, as the peer in the same run, the dual graph built the way a VTK pipeline would
// (vtkPolyData::GetCellEdgeNeighbors per edge, after BuildLinks).
//
// Usage: BenchSegmentation [--quick]   (without ../shared/data: the quick sphere only)
#include "selfsimBenchTiming.h"
#include "selfsimInstanceSplit.h"
#include "selfsimMeshTopology.h"
#include "selfsimMinCut.h"
#include "selfsimTestMeshes.h"
#include "vtkMinCutSegmentation.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <vector>
#include <vtksys/SystemTools.hxx>

namespace
{
using selfsim::bench::Median;
using selfsim::bench::Seconds;

/// One 1-to-4 midpoint subdivision.
selfsim::TriangleMesh Subdivide(const selfsim::TriangleMesh& mesh)
{
  const int n = mesh.NumberOfVertices();
  const selfsim::EdgeTopology topology = selfsim::ComputeEdgeTopology(mesh.Faces);
  selfsim::TriangleMesh out;
  out.Vertices.resize(n + topology.NumberOfEdges(), 3);
  out.Vertices.topRows(n) = mesh.Vertices;
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    out.Vertices.row(n + e) =
      0.5 * (mesh.Vertices.row(topology.Edges(e, 0)) + mesh.Vertices.row(topology.Edges(e, 1)));
  }
  out.Faces.resize(4 * mesh.NumberOfFaces(), 3);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const int a = mesh.Faces(f, 0), b = mesh.Faces(f, 1), c = mesh.Faces(f, 2);
    // FaceEdges(f, k) is the edge opposite corner k.
    const int bc = n + topology.FaceEdges(f, 0), ca = n + topology.FaceEdges(f, 1),
              ab = n + topology.FaceEdges(f, 2);
    out.Faces.row(4 * f) << a, ab, ca;
    out.Faces.row(4 * f + 1) << b, bc, ab;
    out.Faces.row(4 * f + 2) << c, ca, bc;
    out.Faces.row(4 * f + 3) << ab, bc, ca;
  }
  return out;
}

/// A 1-to-3 split of every face at its centroid.
selfsim::TriangleMesh SplitAtCentroids(const selfsim::TriangleMesh& mesh)
{
  const int n = mesh.NumberOfVertices(), m = mesh.NumberOfFaces();
  selfsim::TriangleMesh out;
  out.Vertices.resize(n + m, 3);
  out.Vertices.topRows(n) = mesh.Vertices;
  out.Faces.resize(3 * m, 3);
  for (int f = 0; f < m; ++f)
  {
    const int a = mesh.Faces(f, 0), b = mesh.Faces(f, 1), c = mesh.Faces(f, 2), o = n + f;
    out.Vertices.row(o) =
      (mesh.Vertices.row(a) + mesh.Vertices.row(b) + mesh.Vertices.row(c)) / 3.0;
    out.Faces.row(3 * f) << a, b, o;
    out.Faces.row(3 * f + 1) << b, c, o;
    out.Faces.row(3 * f + 2) << c, a, o;
  }
  return out;
}

/// The mesh with Similar / SimilarityLabel / SimilarityScore arrays of eight blobs.
vtkSmartPointer<vtkPolyData> Classified(const selfsim::TriangleMesh& mesh)
{
  vtkSmartPointer<vtkPolyData> poly = selfsim::test::ToPolyData(mesh);
  const int n = mesh.NumberOfVertices();
  const double diagonal =
    (mesh.Vertices.colwise().maxCoeff() - mesh.Vertices.colwise().minCoeff()).norm();
  const double radius = 0.04 * diagonal;
  vtkNew<vtkDoubleArray> score;
  score->SetName("SimilarityScore");
  score->SetNumberOfValues(n);
  for (int v = 0; v < n; ++v)
  {
    double nearest = 1e300;
    for (int k = 0; k < 8; ++k)
    {
      const int centre = static_cast<int>((static_cast<long long>(k) * n) / 8);
      nearest = std::min(nearest, (mesh.Vertices.row(v) - mesh.Vertices.row(centre)).norm());
    }
    score->SetValue(v, (radius - nearest) / diagonal);
  }
  vtkNew<vtkUnsignedCharArray> similar, labels;
  similar->SetName("Similar");
  labels->SetName("SimilarityLabel");
  similar->SetNumberOfValues(mesh.NumberOfFaces());
  labels->SetNumberOfValues(mesh.NumberOfFaces());
  labels->FillValue(0);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    bool inside = true;
    for (int c = 0; c < 3; ++c)
    {
      inside = inside && score->GetValue(mesh.Faces(f, c)) > 0.0;
    }
    similar->SetValue(f, inside ? 1 : 0);
    // The first blob is the labeled part (so the instance split runs, with one core per blob).
    bool labeled = inside;
    for (int c = 0; c < 3 && labeled; ++c)
    {
      labeled = (mesh.Vertices.row(mesh.Faces(f, c)) - mesh.Vertices.row(0)).norm() < radius;
    }
    labels->SetValue(f, labeled ? 1 : 0);
  }
  poly->GetPointData()->AddArray(score);
  poly->GetCellData()->AddArray(similar);
  poly->GetCellData()->AddArray(labels);
  return poly;
}

/// The dual graph as a VTK pipeline would build it: a neighbour query per cell edge.
size_t VTKDualGraph(vtkPolyData* poly, std::vector<std::pair<vtkIdType, vtkIdType>>& edges)
{
  edges.clear();
  poly->BuildLinks();
  vtkNew<vtkIdList> points, neighbours;
  for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c)
  {
    poly->GetCellPoints(c, points);
    for (vtkIdType i = 0; i < 3; ++i)
    {
      poly->GetCellEdgeNeighbors(c, points->GetId(i), points->GetId((i + 1) % 3), neighbours);
      for (vtkIdType k = 0; k < neighbours->GetNumberOfIds(); ++k)
      {
        if (neighbours->GetId(k) > c)
        {
          edges.emplace_back(c, neighbours->GetId(k));
        }
      }
    }
  }
  return edges.size();
}

void Run(const char* name, const selfsim::TriangleMesh& mesh, int repetitions)
{
  vtkSmartPointer<vtkPolyData> poly = Classified(mesh);
  std::vector<double> first, cached, topologyTimes, build, cut, components, splitTimes, peer;
  int segments = 0;
  for (int r = 0; r < repetitions; ++r)
  {
    vtkNew<vtkMinCutSegmentation> segmentation;
    segmentation->SetInputData(poly);
    auto start = std::chrono::steady_clock::now();
    segmentation->Update();
    first.push_back(Seconds(start));
    segmentation->SetOutsideWeight(2.0); // re-executes with the cached graph
    start = std::chrono::steady_clock::now();
    segmentation->Update();
    cached.push_back(Seconds(start));
    segments = static_cast<int>(
      segmentation->GetOutput()->GetFieldData()->GetArray("SegmentCount")->GetComponent(0, 0));

    Eigen::VectorXi faceNode =
      Eigen::VectorXi::LinSpaced(mesh.NumberOfFaces(), 0, mesh.NumberOfFaces() - 1);
    start = std::chrono::steady_clock::now();
    const selfsim::EdgeTopology topology = selfsim::ComputeEdgeTopology(mesh.Faces);
    topologyTimes.push_back(Seconds(start));
    start = std::chrono::steady_clock::now();
    const selfsim::CutGraph graph = selfsim::BuildCutGraph(mesh.Vertices, mesh.Faces, topology,
      faceNode, mesh.NumberOfFaces(), selfsim::DualGraphOptions());
    build.push_back(Seconds(start));
    std::vector<selfsim::TerminalLink> terminal(static_cast<size_t>(mesh.NumberOfFaces()));
    Eigen::VectorXd sink = Eigen::VectorXd::Zero(mesh.NumberOfFaces());
    vtkDataArray* similar = poly->GetCellData()->GetArray("Similar");
    vtkDataArray* score = poly->GetPointData()->GetArray("SimilarityScore");
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      terminal[static_cast<size_t>(f)] = similar->GetComponent(f, 0) != 0.0
        ? selfsim::TerminalLink::Source
        : selfsim::TerminalLink::None;
      sink[f] = std::max(0.0, -score->GetComponent(mesh.Faces(f, 0), 0)) * 50.0;
    }
    std::vector<unsigned char> side;
    start = std::chrono::steady_clock::now();
    selfsim::MinimumCut(graph, terminal, Eigen::VectorXd::Zero(mesh.NumberOfFaces()), sink, side);
    cut.push_back(Seconds(start));
    Eigen::VectorXi segment;
    start = std::chrono::steady_clock::now();
    const int pieces = selfsim::ConnectedNodes(graph, side, segment);
    components.push_back(Seconds(start));
    Eigen::MatrixXd centroids(mesh.NumberOfFaces(), 3);
    std::vector<unsigned char> reference(static_cast<size_t>(mesh.NumberOfFaces()));
    vtkDataArray* labels = poly->GetCellData()->GetArray("SimilarityLabel");
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      centroids.row(f) =
        (mesh.Vertices.row(mesh.Faces(f, 0)) + mesh.Vertices.row(mesh.Faces(f, 1)) +
          mesh.Vertices.row(mesh.Faces(f, 2))) /
        3.0;
      reference[static_cast<size_t>(f)] =
        labels->GetComponent(f, 0) == 1.0 && side[static_cast<size_t>(f)];
    }
    Eigen::VectorXi split;
    start = std::chrono::steady_clock::now();
    selfsim::SplitInstances(
      graph, centroids, segment, pieces, reference, selfsim::InstanceSplitOptions(), split);
    splitTimes.push_back(Seconds(start));

    std::vector<std::pair<vtkIdType, vtkIdType>> edges;
    vtkNew<vtkPolyData> copy;
    copy->DeepCopy(poly);
    start = std::chrono::steady_clock::now();
    const size_t count = VTKDualGraph(copy, edges);
    peer.push_back(Seconds(start));
    if (count != static_cast<size_t>(graph.Edges.rows()))
    {
      std::printf("mismatch: VTK %zu edges, SelfSim %lld\n", count,
        static_cast<long long>(graph.Edges.rows()));
    }
  }
  const double graphTime = Median(topologyTimes) + Median(build);
  const double kernel = graphTime + Median(cut) + Median(components) + Median(splitTimes);
  std::printf("%s: %d vertices, %d faces, %d segments (medians of %d)\n", name,
    mesh.NumberOfVertices(), mesh.NumberOfFaces(), segments, repetitions);
  std::printf("  filter, first run   %8.3f s  (conversion, orientation, graph, cut, arrays)\n",
    Median(first));
  std::printf("  filter, graph cached %7.3f s\n", Median(cached));
  std::printf("  kernel: graph %.3f s (edges %.3f + dual graph %.3f) + maxflow %.3f s + "
              "components %.3f s + instance split %.3f s = %.3f s\n",
    graphTime, Median(topologyTimes), Median(build), Median(cut), Median(components),
    Median(splitTimes), kernel);
  std::printf("  peer: VTK GetCellEdgeNeighbors graph %.3f s; ratio VTK/SelfSim (graph) %.1f\n",
    Median(peer), Median(peer) / graphTime);
}
} // namespace

int main(int argc, char** argv)
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::printf("threads: %d\n", omp_get_max_threads());
  if (quick)
  {
    Run("icosphere", selfsim::test::Icosphere(4), 1);
    return 0;
  }
  const std::string blade = std::string(SELFSIM_SHARED_DATA_DIR) + "/vtk-data/turbineblade.ply";
  selfsim::TriangleMesh mesh;
  if (!vtksys::SystemTools::FileExists(blade) || !selfsim::test::LoadCleanMesh(blade, mesh))
  {
    std::printf("skipped: %s is not present\n", blade.c_str());
    return 0;
  }
  Run("turbine blade", mesh, 5);
  Run("turbine blade, 1-to-4 then 1-to-3 at centroids", SplitAtCentroids(Subdivide(mesh)), 3);
  Run("turbine blade, 1-to-4 twice", Subdivide(Subdivide(mesh)), 3);
  return 0;
}
