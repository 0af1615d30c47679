// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimMeshValidation.h"

#include "selfsimMeshOperators.h"
#include "selfsimMeshTopology.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace selfsim
{
namespace
{
double FaceArea(const VertexMatrix& V, const FaceMatrix& F, Eigen::Index f)
{
  const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
  return 0.5 * (b - a).cross(c - a).norm();
}

struct CellKey
{
  std::int64_t X, Y, Z;
  bool operator==(const CellKey& o) const { return X == o.X && Y == o.Y && Z == o.Z; }
};
struct CellKeyHash
{
  size_t operator()(const CellKey& k) const
  {
    return static_cast<size_t>(k.X * 73856093LL ^ k.Y * 19349663LL ^ k.Z * 83492791LL);
  }
};
} // namespace

int ClusterVertices(
  const VertexMatrix& V, double absoluteTolerance, Eigen::VectorXi& representative)
{
  const int n = static_cast<int>(V.rows());
  representative.resize(n);
  if (!(absoluteTolerance > 0.0))
  {
    std::vector<int> order(static_cast<size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    auto less = [&V](int a, int b)
    {
      for (int d = 0; d < 3; ++d)
      {
        if (V(a, d) != V(b, d))
        {
          return V(a, d) < V(b, d);
        }
      }
      return a < b;
    };
    std::sort(order.begin(), order.end(), less);
    int clusters = 0;
    for (int i = 0; i < n; ++i)
    {
      const int v = order[i];
      if (i > 0 && V.row(v) == V.row(order[i - 1]))
      {
        representative[v] = representative[order[i - 1]];
      }
      else
      {
        representative[v] = v; // lowest index first, as ties sort by index
        ++clusters;
      }
    }
    return clusters;
  }

  // Hash grid with cells of the tolerance's size; union vertices within tolerance.
  std::vector<int> parent(static_cast<size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](int x)
  {
    while (parent[x] != x)
    {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  };
  std::unordered_map<CellKey, std::vector<int>, CellKeyHash> grid;
  grid.reserve(static_cast<size_t>(n));
  const double squaredTolerance = absoluteTolerance * absoluteTolerance;
  for (int v = 0; v < n; ++v)
  {
    const CellKey key{ static_cast<std::int64_t>(std::floor(V(v, 0) / absoluteTolerance)),
      static_cast<std::int64_t>(std::floor(V(v, 1) / absoluteTolerance)),
      static_cast<std::int64_t>(std::floor(V(v, 2) / absoluteTolerance)) };
    for (int dx = -1; dx <= 1; ++dx)
    {
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dz = -1; dz <= 1; ++dz)
        {
          auto it = grid.find(CellKey{ key.X + dx, key.Y + dy, key.Z + dz });
          if (it == grid.end())
          {
            continue;
          }
          for (int w : it->second)
          {
            if ((V.row(v) - V.row(w)).squaredNorm() <= squaredTolerance)
            {
              const int a = find(v), b = find(w);
              if (a != b)
              {
                parent[std::max(a, b)] = std::min(a, b);
              }
            }
          }
        }
      }
    }
    grid[key].push_back(v);
  }
  int clusters = 0;
  for (int v = 0; v < n; ++v)
  {
    representative[v] = find(v);
    clusters += representative[v] == v ? 1 : 0;
  }
  return clusters;
}

ValidationReport ValidateMesh(
  const VertexMatrix& V, const FaceMatrix& F, const ValidationOptions& options)
{
  ValidationReport report;
  report.NumberOfVertices = static_cast<int>(V.rows());
  report.NumberOfFaces = static_cast<int>(F.rows());
  report.NumberOfNonFiniteCoordinates = static_cast<int>((!V.array().isFinite()).count());
  if (report.NumberOfNonFiniteCoordinates > 0)
  {
    return report;
  }
  const int numberOfVertices = report.NumberOfVertices;
  report.BoundingBoxDiagonal = BoundingBoxDiagonal(V);
  const double diagonal = report.BoundingBoxDiagonal;

  std::vector<char> referenced(static_cast<size_t>(numberOfVertices), 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      referenced[F(f, c)] = 1;
    }
  }
  const int numberReferenced =
    static_cast<int>(std::count(referenced.begin(), referenced.end(), 1));
  report.NumberOfUnreferencedVertices = numberOfVertices - numberReferenced;

  const double areaTolerance = options.DegenerateAreaTolerance * diagonal * diagonal;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    if (!(FaceArea(V, F, f) > areaTolerance))
    {
      ++report.NumberOfDegenerateFaces;
    }
  }

  Eigen::VectorXi representative;
  report.NumberOfDuplicateVertices = numberOfVertices - ClusterVertices(V, 0.0, representative);
  report.NumberOfNearDuplicateVertices =
    numberOfVertices - ClusterVertices(V, options.DuplicateTolerance * diagonal, representative);

  const EdgeTopology topology = ComputeEdgeTopology(F);
  report.NumberOfEdges = topology.NumberOfEdges();
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const int count = topology.EdgeFaceCount(e);
    report.NumberOfBoundaryEdges += count == 1 ? 1 : 0;
    report.NumberOfNonManifoldEdges += count > 2 ? 1 : 0;
  }
  const auto loops = BoundaryLoops(F, topology);
  report.NumberOfBoundaryLoops = static_cast<int>(loops.size());
  report.NumberOfNonManifoldVertices =
    static_cast<int>(NonManifoldVertices(F, topology, numberOfVertices).size());
  report.NumberOfInconsistentEdges = CountInconsistentlyOrientedEdges(F, topology);
  report.OrientationConsistent = report.NumberOfInconsistentEdges == 0;

  FaceMatrix oriented;
  const OrientationResult orientation = OrientFaces(V, F, topology, oriented);
  report.NumberOfNonOrientablePatches = orientation.NumberOfNonOrientablePatches;
  // Already consistent: any flip left is a closed patch turned outward, so it was inward.
  report.OutwardOriented = report.OrientationConsistent && orientation.NumberOfFlippedFaces == 0;

  report.EulerCharacteristic = numberReferenced - report.NumberOfEdges + report.NumberOfFaces;

  Eigen::VectorXi faceComponent;
  report.NumberOfComponents = ConnectedComponents(F, numberOfVertices, faceComponent);
  if (report.NumberOfNonManifoldEdges == 0 && report.NumberOfNonManifoldVertices == 0 &&
    report.NumberOfNonOrientablePatches == 0)
  {
    // χ_c and b_c per component; a component's genus is (2 − χ_c − b_c)/2.
    std::vector<int> chi(static_cast<size_t>(report.NumberOfComponents), 0);
    std::vector<int> boundaries(static_cast<size_t>(report.NumberOfComponents), 0);
    std::vector<int> vertexComponent(static_cast<size_t>(numberOfVertices), -1);
    for (Eigen::Index f = 0; f < F.rows(); ++f)
    {
      chi[faceComponent[f]] += 1;
      for (int c = 0; c < 3; ++c)
      {
        vertexComponent[F(f, c)] = faceComponent[f];
      }
    }
    for (int v = 0; v < numberOfVertices; ++v)
    {
      if (vertexComponent[v] >= 0)
      {
        chi[vertexComponent[v]] += 1;
      }
    }
    for (int e = 0; e < topology.NumberOfEdges(); ++e)
    {
      chi[vertexComponent[topology.Edges(e, 0)]] -= 1;
    }
    for (const auto& loop : loops)
    {
      boundaries[vertexComponent[loop.front()]] += 1;
    }
    int genus = 0;
    for (int c = 0; c < report.NumberOfComponents; ++c)
    {
      genus += (2 - chi[c] - boundaries[c]) / 2;
    }
    report.Genus = genus;
  }
  return report;
}

std::string FormatReport(const ValidationReport& r)
{
  std::ostringstream out;
  auto line = [&out](const char* label, const auto& value)
  {
    out << "  " << label;
    for (size_t i = std::char_traits<char>::length(label); i < 28; ++i)
    {
      out << ' ';
    }
    out << value << "\n";
  };
  out << "Mesh validation report\n";
  line("vertices", r.NumberOfVertices);
  line("faces", r.NumberOfFaces);
  if (r.NumberOfNonFiniteCoordinates > 0)
  {
    line("non-finite coordinates", r.NumberOfNonFiniteCoordinates);
    out << "  (geometry checks skipped: coordinates are not finite)\n";
    return out.str();
  }
  line("edges", r.NumberOfEdges);
  line("connected components", r.NumberOfComponents);
  line("boundary loops", r.NumberOfBoundaryLoops);
  line("boundary edges", r.NumberOfBoundaryEdges);
  line("non-manifold edges", r.NumberOfNonManifoldEdges);
  line("non-manifold vertices", r.NumberOfNonManifoldVertices);
  line("degenerate faces", r.NumberOfDegenerateFaces);
  line("duplicate vertices", r.NumberOfDuplicateVertices);
  line("near-duplicate vertices", r.NumberOfNearDuplicateVertices);
  line("unreferenced vertices", r.NumberOfUnreferencedVertices);
  line("non-finite coordinates", r.NumberOfNonFiniteCoordinates);
  line("inconsistent edges", r.NumberOfInconsistentEdges);
  line("orientation",
    r.OrientationConsistent
      ? (r.OutwardOriented ? "consistent, outward" : "consistent, inward")
      : (r.NumberOfNonOrientablePatches > 0 ? "non-orientable" : "inconsistent"));
  line("Euler characteristic", r.EulerCharacteristic);
  if (r.Genus >= 0)
  {
    line("genus", r.Genus);
  }
  else
  {
    line("genus", "undefined (not a manifold)");
  }
  line("bounding-box diagonal", r.BoundingBoxDiagonal);
  return out.str();
}

RepairResult RepairMesh(const VertexMatrix& V, const FaceMatrix& F, const RepairOptions& options,
  VertexMatrix& repairedV, FaceMatrix& repairedF)
{
  RepairResult result;
  const int numberOfVertices = static_cast<int>(V.rows());
  const double diagonal = BoundingBoxDiagonal(V);

  // 1. Merge duplicates onto the lowest index of each cluster.
  Eigen::VectorXi representative =
    Eigen::VectorXi::LinSpaced(numberOfVertices, 0, numberOfVertices - 1);
  if (options.MergeDuplicateVertices)
  {
    const int clusters = ClusterVertices(V, options.DuplicateTolerance * diagonal, representative);
    result.NumberOfMergedVertices = numberOfVertices - clusters;
  }

  // 2. Faces: remap, drop collapsed and degenerate ones.
  const double areaTolerance = options.DegenerateAreaTolerance * diagonal * diagonal;
  std::vector<std::array<int, 3>> faces;
  faces.reserve(static_cast<size_t>(F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    const std::array<int, 3> face{ representative[F(f, 0)], representative[F(f, 1)],
      representative[F(f, 2)] };
    const bool collapsed = face[0] == face[1] || face[1] == face[2] || face[0] == face[2];
    const bool degenerate = options.RemoveDegenerateFaces && !(FaceArea(V, F, f) > areaTolerance);
    if (collapsed || degenerate)
    {
      ++result.NumberOfRemovedFaces;
      continue;
    }
    faces.push_back(face);
    result.FaceSource.push_back(static_cast<int>(f));
  }

  // 3. The largest component (through shared vertices), by union-find over the kept faces.
  std::vector<char> droppedWithComponent(static_cast<size_t>(numberOfVertices), 0);
  if (options.KeepLargestComponent && !faces.empty())
  {
    std::vector<int> parent(static_cast<size_t>(numberOfVertices));
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&parent](int v)
    {
      while (parent[v] != v)
      {
        parent[v] = parent[parent[v]];
        v = parent[v];
      }
      return v;
    };
    for (const auto& face : faces)
    {
      const int root = find(face[0]);
      parent[find(face[1])] = root;
      parent[find(face[2])] = find(face[0]);
    }
    std::vector<int> facesPerRoot(static_cast<size_t>(numberOfVertices), 0);
    for (const auto& face : faces)
    {
      ++facesPerRoot[find(face[0])];
    }
    int largest = find(faces.front()[0]);
    for (const auto& face : faces)
    {
      const int root = find(face[0]);
      if (facesPerRoot[root] > facesPerRoot[largest])
      {
        largest = root;
      }
    }
    result.NumberOfRemovedComponents = static_cast<int>(std::count_if(facesPerRoot.begin(),
                                         facesPerRoot.end(), [](int count) { return count > 0; })) -
      1;
    std::vector<std::array<int, 3>> kept;
    std::vector<int> keptSource;
    for (size_t f = 0; f < faces.size(); ++f)
    {
      if (find(faces[f][0]) == largest)
      {
        kept.push_back(faces[f]);
        keptSource.push_back(result.FaceSource[f]);
      }
      else
      {
        ++result.NumberOfRemovedFaces;
      }
    }
    faces.swap(kept);
    result.FaceSource.swap(keptSource);
    // The other components' vertices go with them (they are not unreferenced input points).
    for (int v = 0; v < numberOfVertices; ++v)
    {
      if (representative[v] == v && find(v) != largest)
      {
        droppedWithComponent[v] = 1;
      }
    }
  }

  // 4. Vertices: keep representatives, and unreferenced ones unless asked to drop them.
  std::vector<char> referenced(static_cast<size_t>(numberOfVertices), 0);
  for (const auto& face : faces)
  {
    for (int v : face)
    {
      referenced[v] = 1;
    }
  }
  std::vector<int> newIndex(static_cast<size_t>(numberOfVertices), -1);
  for (int v = 0; v < numberOfVertices; ++v)
  {
    const bool keep = representative[v] == v && !droppedWithComponent[v] &&
      (referenced[v] || !options.RemoveUnreferencedVertices);
    if (keep)
    {
      newIndex[v] = static_cast<int>(result.VertexSource.size());
      result.VertexSource.push_back(v);
    }
  }
  result.NumberOfRemovedVertices = numberOfVertices - static_cast<int>(result.VertexSource.size());

  repairedV.resize(static_cast<Eigen::Index>(result.VertexSource.size()), 3);
  for (size_t i = 0; i < result.VertexSource.size(); ++i)
  {
    repairedV.row(static_cast<Eigen::Index>(i)) = V.row(result.VertexSource[i]);
  }
  repairedF.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      repairedF(static_cast<Eigen::Index>(f), c) = newIndex[faces[f][c]];
    }
  }

  // 5. Orientation.
  if (options.MakeOrientationConsistent)
  {
    FaceMatrix oriented;
    const OrientationResult orientation =
      OrientFaces(repairedV, repairedF, ComputeEdgeTopology(repairedF), oriented);
    repairedF = oriented;
    result.NumberOfFlippedFaces = orientation.NumberOfFlippedFaces;
    result.NumberOfPatchesTurnedOutward = orientation.NumberOfPatchesTurnedOutward;
    result.NumberOfNonOrientablePatches = orientation.NumberOfNonOrientablePatches;
  }
  return result;
}

} // namespace selfsim
