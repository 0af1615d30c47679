// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimMeshTopology.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <queue>

namespace selfsim
{
namespace
{
class DisjointSets
{
public:
  explicit DisjointSets(int n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }
  int Find(int x)
  {
    while (this->Parent[x] != x)
    {
      this->Parent[x] = this->Parent[this->Parent[x]];
      x = this->Parent[x];
    }
    return x;
  }
  void Union(int a, int b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
    {
      // Keep the smaller id as root so that numbering follows input order.
      this->Parent[std::max(a, b)] = std::min(a, b);
    }
  }

private:
  std::vector<int> Parent;
};

inline int CornerVertex(const FaceMatrix& faces, int f, int c)
{
  return faces(f, c % 3);
}
} // namespace

EdgeTopology ComputeEdgeTopology(const FaceMatrix& faces)
{
  const int numberOfFaces = static_cast<int>(faces.rows());
  const int numberOfVertices = numberOfFaces > 0 ? faces.maxCoeff() + 1 : 0;
  // Half-edges bucketed by their smaller vertex (a counting sort, O(#F)), then each small
  // bucket sorted by the larger vertex and the corner: the lexicographic order of the keys.
  struct HalfEdge
  {
    int Other;  // the larger vertex
    int Corner; // f*3 + c
  };
  std::vector<int> start(static_cast<size_t>(numberOfVertices) + 1, 0);
  for (int f = 0; f < numberOfFaces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = CornerVertex(faces, f, c + 1), b = CornerVertex(faces, f, c + 2);
      ++start[static_cast<size_t>(std::min(a, b)) + 1];
    }
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<HalfEdge> halfEdges(static_cast<size_t>(numberOfFaces) * 3);
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < numberOfFaces; ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        const int a = CornerVertex(faces, f, c + 1), b = CornerVertex(faces, f, c + 2);
        halfEdges[static_cast<size_t>(fill[static_cast<size_t>(std::min(a, b))]++)] = {
          std::max(a, b), 3 * f + c
        };
      }
    }
  }
  for (int v = 0; v < numberOfVertices; ++v)
  {
    std::sort(halfEdges.begin() + start[static_cast<size_t>(v)],
      halfEdges.begin() + start[static_cast<size_t>(v) + 1],
      [](const HalfEdge& x, const HalfEdge& y)
      { return x.Other < y.Other || (x.Other == y.Other && x.Corner < y.Corner); });
  }

  EdgeTopology topology;
  topology.FaceEdges.resize(numberOfFaces, 3);
  topology.EdgeFaceCorners.resize(static_cast<Eigen::Index>(halfEdges.size()));
  std::vector<int> offsets, lows, highs;
  offsets.reserve(halfEdges.size() / 2 + 1);
  lows.reserve(halfEdges.size() / 2 + 1);
  highs.reserve(halfEdges.size() / 2 + 1);
  for (int v = 0; v < numberOfVertices; ++v)
  {
    for (int i = start[static_cast<size_t>(v)]; i < start[static_cast<size_t>(v) + 1]; ++i)
    {
      const HalfEdge& h = halfEdges[static_cast<size_t>(i)];
      if (i == start[static_cast<size_t>(v)] ||
        h.Other != halfEdges[static_cast<size_t>(i) - 1].Other)
      {
        offsets.push_back(i);
        lows.push_back(v);
        highs.push_back(h.Other);
      }
      topology.EdgeFaceCorners[i] = h.Corner;
      topology.FaceEdges(h.Corner / 3, h.Corner % 3) = static_cast<int>(lows.size()) - 1;
    }
  }
  offsets.push_back(static_cast<int>(halfEdges.size()));

  const int numberOfEdges = static_cast<int>(lows.size());
  topology.Edges.resize(numberOfEdges, 2);
  topology.EdgeFaceOffsets.resize(numberOfEdges + 1);
  for (int e = 0; e < numberOfEdges; ++e)
  {
    topology.Edges(e, 0) = lows[static_cast<size_t>(e)];
    topology.Edges(e, 1) = highs[static_cast<size_t>(e)];
    topology.EdgeFaceOffsets[e] = offsets[static_cast<size_t>(e)];
  }
  topology.EdgeFaceOffsets[numberOfEdges] = offsets.back();

  topology.FaceAdjacency.setConstant(numberOfFaces, 3, -1);
  for (int e = 0; e < numberOfEdges; ++e)
  {
    if (topology.EdgeFaceCount(e) == 2)
    {
      const int c0 = topology.EdgeFaceCorners[offsets[e]];
      const int c1 = topology.EdgeFaceCorners[offsets[e] + 1];
      topology.FaceAdjacency(c0 / 3, c0 % 3) = c1 / 3;
      topology.FaceAdjacency(c1 / 3, c1 % 3) = c0 / 3;
    }
  }
  return topology;
}

void VertexNeighbours(const FaceMatrix& faces, int numberOfVertices, std::vector<int>& offsets,
  std::vector<int>& neighbours)
{
  std::vector<std::vector<int>> lists(static_cast<size_t>(numberOfVertices));
  for (int f = 0; f < faces.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      lists[static_cast<size_t>(faces(f, c))].push_back(faces(f, (c + 1) % 3));
      lists[static_cast<size_t>(faces(f, c))].push_back(faces(f, (c + 2) % 3));
    }
  }
  offsets.assign(static_cast<size_t>(numberOfVertices) + 1, 0);
  neighbours.clear();
  for (int v = 0; v < numberOfVertices; ++v)
  {
    std::vector<int>& list = lists[static_cast<size_t>(v)];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    neighbours.insert(neighbours.end(), list.begin(), list.end());
    offsets[static_cast<size_t>(v) + 1] = static_cast<int>(neighbours.size());
  }
}

Eigen::VectorXi BoundaryVertexMask(
  const FaceMatrix& faces, const EdgeTopology& topology, int numberOfVertices)
{
  (void)faces;
  Eigen::VectorXi mask = Eigen::VectorXi::Zero(numberOfVertices);
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (topology.EdgeFaceCount(e) == 1)
    {
      mask[topology.Edges(e, 0)] = 1;
      mask[topology.Edges(e, 1)] = 1;
    }
  }
  return mask;
}

std::vector<std::vector<int>> BoundaryLoops(const FaceMatrix& faces, const EdgeTopology& topology)
{
  (void)faces;
  // Undirected boundary graph: vertex -> incident boundary edges.
  std::vector<int> boundaryEdges;
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (topology.EdgeFaceCount(e) == 1)
    {
      boundaryEdges.push_back(e);
    }
  }
  std::vector<std::pair<int, int>> incidence; // (vertex, edge)
  incidence.reserve(boundaryEdges.size() * 2);
  for (int e : boundaryEdges)
  {
    incidence.emplace_back(topology.Edges(e, 0), e);
    incidence.emplace_back(topology.Edges(e, 1), e);
  }
  std::sort(incidence.begin(), incidence.end());
  auto edgesAt = [&incidence](int v)
  {
    auto first = std::lower_bound(incidence.begin(), incidence.end(), std::make_pair(v, -1));
    auto last = std::upper_bound(first, incidence.end(), std::make_pair(v, INT32_MAX));
    return std::make_pair(first, last);
  };

  std::vector<char> used(static_cast<size_t>(topology.NumberOfEdges()), 0);
  std::vector<std::vector<int>> loops;
  for (int start : boundaryEdges)
  {
    if (used[start])
    {
      continue;
    }
    used[start] = 1;
    const int first = topology.Edges(start, 0);
    int current = topology.Edges(start, 1);
    std::vector<int> loop{ first };
    while (current != first)
    {
      loop.push_back(current);
      int next = -1;
      auto range = edgesAt(current);
      for (auto it = range.first; it != range.second; ++it)
      {
        if (!used[it->second])
        {
          next = it->second;
          break;
        }
      }
      if (next < 0)
      {
        break; // an open chain: only possible next to non-manifold edges
      }
      used[next] = 1;
      current =
        topology.Edges(next, 0) == current ? topology.Edges(next, 1) : topology.Edges(next, 0);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

int ConnectedComponents(
  const FaceMatrix& faces, int numberOfVertices, Eigen::VectorXi& faceComponent)
{
  DisjointSets sets(numberOfVertices);
  const int numberOfFaces = static_cast<int>(faces.rows());
  for (int f = 0; f < numberOfFaces; ++f)
  {
    sets.Union(faces(f, 0), faces(f, 1));
    sets.Union(faces(f, 0), faces(f, 2));
  }
  std::vector<int> label(static_cast<size_t>(numberOfVertices), -1);
  faceComponent.resize(numberOfFaces);
  int count = 0;
  for (int f = 0; f < numberOfFaces; ++f)
  {
    const int root = sets.Find(faces(f, 0));
    if (label[root] < 0)
    {
      label[root] = count++;
    }
    faceComponent[f] = label[root];
  }
  return count;
}

std::vector<int> NonManifoldVertices(
  const FaceMatrix& faces, const EdgeTopology& topology, int numberOfVertices)
{
  const int numberOfFaces = static_cast<int>(faces.rows());
  // Union corners around a vertex across two-face edges; a vertex with corners in more than one
  // set has more than one fan.
  DisjointSets corners(3 * numberOfFaces);
  auto cornerAt = [&faces](int f, int v)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (faces(f, c) == v)
      {
        return 3 * f + c;
      }
    }
    return -1;
  };
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (topology.EdgeFaceCount(e) != 2)
    {
      continue;
    }
    const int f0 = topology.EdgeFaceCorners[topology.EdgeFaceOffsets[e]] / 3;
    const int f1 = topology.EdgeFaceCorners[topology.EdgeFaceOffsets[e] + 1] / 3;
    for (int k = 0; k < 2; ++k)
    {
      const int v = topology.Edges(e, k);
      corners.Union(cornerAt(f0, v), cornerAt(f1, v));
    }
  }
  std::vector<int> firstRoot(static_cast<size_t>(numberOfVertices), -1);
  std::vector<char> flagged(static_cast<size_t>(numberOfVertices), 0);
  for (int f = 0; f < numberOfFaces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int v = faces(f, c);
      const int root = corners.Find(3 * f + c);
      if (firstRoot[v] < 0)
      {
        firstRoot[v] = root;
      }
      else if (firstRoot[v] != root)
      {
        flagged[v] = 1;
      }
    }
  }
  std::vector<int> result;
  for (int v = 0; v < numberOfVertices; ++v)
  {
    if (flagged[v])
    {
      result.push_back(v);
    }
  }
  return result;
}

namespace
{
/// True when the two faces of a two-face edge traverse it in the same direction.
bool SameDirection(const FaceMatrix& faces, int corner0, int corner1)
{
  const int f0 = corner0 / 3, c0 = corner0 % 3;
  const int f1 = corner1 / 3, c1 = corner1 % 3;
  return faces(f0, (c0 + 1) % 3) == faces(f1, (c1 + 1) % 3);
}
} // namespace

int CountInconsistentlyOrientedEdges(const FaceMatrix& faces, const EdgeTopology& topology)
{
  int count = 0;
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (topology.EdgeFaceCount(e) == 2 &&
      SameDirection(faces, topology.EdgeFaceCorners[topology.EdgeFaceOffsets[e]],
        topology.EdgeFaceCorners[topology.EdgeFaceOffsets[e] + 1]))
    {
      ++count;
    }
  }
  return count;
}

OrientationResult OrientFaces(const VertexMatrix& vertices, const FaceMatrix& faces,
  const EdgeTopology& topology, FaceMatrix& orientedFaces, bool guessOpenPatches)
{
  const int numberOfFaces = static_cast<int>(faces.rows());
  OrientationResult result;
  orientedFaces = faces;
  std::vector<int> patch(static_cast<size_t>(numberOfFaces), -1);
  std::vector<char> flip(static_cast<size_t>(numberOfFaces), 0);
  std::vector<std::vector<int>> patches;

  for (int seed = 0; seed < numberOfFaces; ++seed)
  {
    if (patch[seed] >= 0)
    {
      continue;
    }
    const int id = static_cast<int>(patches.size());
    patches.emplace_back();
    bool orientable = true;
    std::queue<int> queue;
    queue.push(seed);
    patch[seed] = id;
    while (!queue.empty())
    {
      const int f = queue.front();
      queue.pop();
      patches[id].push_back(f);
      for (int c = 0; c < 3; ++c)
      {
        const int g = topology.FaceAdjacency(f, c);
        if (g < 0)
        {
          continue;
        }
        const int e = topology.FaceEdges(f, c);
        const int k0 = topology.EdgeFaceCorners[topology.EdgeFaceOffsets[e]];
        const int k1 = topology.EdgeFaceCorners[topology.EdgeFaceOffsets[e] + 1];
        // g must be flipped relative to f iff both traverse the edge the same way.
        const bool needFlip = SameDirection(faces, k0, k1) != (flip[f] != 0);
        if (patch[g] < 0)
        {
          patch[g] = id;
          flip[g] = needFlip ? 1 : 0;
          queue.push(g);
        }
        else if ((flip[g] != 0) != needFlip)
        {
          orientable = false;
        }
      }
    }
    if (!orientable)
    {
      ++result.NumberOfNonOrientablePatches;
    }
  }

  for (int f = 0; f < numberOfFaces; ++f)
  {
    if (flip[f])
    {
      std::swap(orientedFaces(f, 1), orientedFaces(f, 2));
    }
  }

  // Closed patches (every edge of every face has exactly two faces) must enclose positive
  // volume. The volume is taken relative to the patch centroid, which changes nothing for a
  // closed patch and makes the guess for open ones translation-invariant.
  for (const auto& faceList : patches)
  {
    bool closed = true;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int f : faceList)
    {
      for (int c = 0; c < 3; ++c)
      {
        closed = closed && topology.EdgeFaceCount(topology.FaceEdges(f, c)) == 2;
        centroid += vertices.row(orientedFaces(f, c)).transpose();
      }
    }
    centroid /= 3.0 * static_cast<double>(faceList.size());
    double volume = 0.0;
    for (int f : faceList)
    {
      const Eigen::Vector3d a = vertices.row(orientedFaces(f, 0)).transpose() - centroid;
      const Eigen::Vector3d b = vertices.row(orientedFaces(f, 1)).transpose() - centroid;
      const Eigen::Vector3d c = vertices.row(orientedFaces(f, 2)).transpose() - centroid;
      volume += a.dot(b.cross(c));
    }
    if ((closed || guessOpenPatches) && volume < 0.0)
    {
      ++result.NumberOfPatchesTurnedOutward;
      for (int f : faceList)
      {
        std::swap(orientedFaces(f, 1), orientedFaces(f, 2));
        flip[f] = !flip[f];
      }
    }
  }
  for (int f = 0; f < numberOfFaces; ++f)
  {
    result.NumberOfFlippedFaces += flip[f] ? 1 : 0;
  }
  return result;
}

VertexFaceIncidence ComputeVertexFaceIncidence(const FaceMatrix& faces, int numberOfVertices)
{
  VertexFaceIncidence incidence;
  incidence.Offsets = Eigen::VectorXi::Zero(numberOfVertices + 1);
  const int numberOfFaces = static_cast<int>(faces.rows());
  for (int f = 0; f < numberOfFaces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++incidence.Offsets[faces(f, c) + 1];
    }
  }
  for (int v = 0; v < numberOfVertices; ++v)
  {
    incidence.Offsets[v + 1] += incidence.Offsets[v];
  }
  incidence.FaceCorners.resize(3 * numberOfFaces);
  Eigen::VectorXi fill = incidence.Offsets.head(numberOfVertices);
  for (int f = 0; f < numberOfFaces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      incidence.FaceCorners[fill[faces(f, c)]++] = 3 * f + c;
    }
  }
  return incidence;
}

} // namespace selfsim
