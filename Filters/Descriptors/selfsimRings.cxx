// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimRings.h"

#include "selfsimMeshOperators.h"

#include <algorithm>
#include <cmath>

namespace selfsim
{

SphereRings::SphereRings(const VertexMatrix& vertices, const FaceMatrix& faces)
{
  const int n = static_cast<int>(vertices.rows());
  const int m = static_cast<int>(faces.rows());
  const EdgeTopology topology = ComputeEdgeTopology(faces);
  this->NumberOfEdges = topology.NumberOfEdges();
  const Eigen::VectorXd areas = FaceAreas(vertices, faces);
  this->Points.resize(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v)
  {
    this->Points[static_cast<size_t>(v)] = vertices.row(v).transpose();
  }
  this->Corners.resize(static_cast<size_t>(m));
  this->Edges.resize(static_cast<size_t>(m));
  this->FaceArea.resize(static_cast<size_t>(m));
  VertexNeighbours(faces, n, this->NeighbourOffsets, this->Neighbours);
  this->FaceOffsets.assign(static_cast<size_t>(n) + 1, 0);
  for (int f = 0; f < m; ++f)
  {
    this->FaceArea[static_cast<size_t>(f)] = areas[f];
    for (int c = 0; c < 3; ++c)
    {
      this->Corners[static_cast<size_t>(f)][static_cast<size_t>(c)] = faces(f, c);
      this->Edges[static_cast<size_t>(f)][static_cast<size_t>(c)] = topology.FaceEdges(f, c);
      ++this->FaceOffsets[static_cast<size_t>(faces(f, c)) + 1];
    }
  }
  for (int v = 0; v < n; ++v)
  {
    this->FaceOffsets[static_cast<size_t>(v) + 1] += this->FaceOffsets[static_cast<size_t>(v)];
  }
  this->Faces.resize(static_cast<size_t>(this->FaceOffsets.back()));
  std::vector<int> fill(this->FaceOffsets.begin(), this->FaceOffsets.end() - 1);
  for (int f = 0; f < m; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->Faces[static_cast<size_t>(fill[static_cast<size_t>(faces(f, c))]++)] = f;
    }
  }
}

SphereRings::Scratch SphereRings::MakeScratch() const
{
  Scratch scratch;
  scratch.VertexStamp.assign(this->Points.size(), -1);
  scratch.BlockedStamp.assign(this->Points.size(), -1);
  scratch.Level.assign(this->Points.size(), 0);
  scratch.FaceStamp.assign(this->Corners.size(), -1);
  scratch.Distance.assign(this->Points.size(), 0.0);
  scratch.EdgeStamp.assign(static_cast<size_t>(this->NumberOfEdges), -1);
  scratch.EdgeEnd.assign(static_cast<size_t>(this->NumberOfEdges), -1);
  return scratch;
}

void SphereRings::Compute(int center, int count, double spacing, double sampleSpacing,
  Scratch& scratch, std::vector<Ring>& rings, bool computeArea) const
{
  rings.assign(static_cast<size_t>(std::max(count, 0)), Ring());
  if (count <= 0)
  {
    return;
  }
  const Eigen::Vector3d p = this->Points[static_cast<size_t>(center)];
  const int run = ++scratch.Run;
  constexpr unsigned char outside = 255;
  // Level of a vertex: the first ring whose inside component holds it (255: none). Distances
  // and levels are valid where VertexStamp == run.
  auto touch = [&](int x)
  {
    if (scratch.VertexStamp[static_cast<size_t>(x)] != run)
    {
      scratch.VertexStamp[static_cast<size_t>(x)] = run;
      scratch.Distance[static_cast<size_t>(x)] =
        (this->Points[static_cast<size_t>(x)] - p).squaredNorm();
      scratch.Level[static_cast<size_t>(x)] = outside;
    }
  };
  // One breadth-first search grown ring by ring: vertices stopped by a smaller sphere wait in
  // Blocked and seed the next one, so every vertex is visited once.
  scratch.Region.clear();
  scratch.Blocked.clear();
  touch(center);
  scratch.Level[static_cast<size_t>(center)] = 0;
  scratch.Region.push_back(center);
  size_t head = 0;
  for (int k = 0; k < count; ++k)
  {
    const double radius = (k + 1) * spacing, limit = radius * radius;
    if (k > 0)
    {
      size_t kept = 0;
      for (int x : scratch.Blocked)
      {
        if (scratch.Level[static_cast<size_t>(x)] != outside)
        {
          continue;
        }
        if (scratch.Distance[static_cast<size_t>(x)] < limit)
        {
          scratch.Level[static_cast<size_t>(x)] = static_cast<unsigned char>(k);
          scratch.Region.push_back(x);
        }
        else
        {
          scratch.Blocked[kept++] = x;
        }
      }
      scratch.Blocked.resize(kept);
    }
    for (; head < scratch.Region.size(); ++head)
    {
      const int w = scratch.Region[head];
      for (int i = this->NeighbourOffsets[static_cast<size_t>(w)];
           i < this->NeighbourOffsets[static_cast<size_t>(w) + 1]; ++i)
      {
        const int x = this->Neighbours[static_cast<size_t>(i)];
        touch(x);
        if (scratch.Level[static_cast<size_t>(x)] != outside)
        {
          continue;
        }
        if (scratch.Distance[static_cast<size_t>(x)] < limit)
        {
          scratch.Level[static_cast<size_t>(x)] = static_cast<unsigned char>(k);
          scratch.Region.push_back(x);
        }
        else if (scratch.BlockedStamp[static_cast<size_t>(x)] != run)
        {
          scratch.BlockedStamp[static_cast<size_t>(x)] = run;
          scratch.Blocked.push_back(x);
        }
      }
    }
  }

  // Every face touching the region once: whole for the rings from its highest corner level
  // on, cut by the rings from its lowest level up to that one.
  std::vector<std::vector<Segment>> segments(static_cast<size_t>(count));
  std::vector<double> wholeArea(static_cast<size_t>(count) + 1, 0.0);
  for (int w : scratch.Region)
  {
    if (!computeArea)
    {
      // Only faces with a corner of a higher level can be cut: skip the interior.
      bool edge = false;
      const int own = scratch.Level[static_cast<size_t>(w)];
      for (int i = this->NeighbourOffsets[static_cast<size_t>(w)];
           i < this->NeighbourOffsets[static_cast<size_t>(w) + 1] && !edge; ++i)
      {
        edge = scratch.Level[static_cast<size_t>(this->Neighbours[static_cast<size_t>(i)])] > own;
      }
      if (!edge)
      {
        continue;
      }
    }
    for (int i = this->FaceOffsets[static_cast<size_t>(w)];
         i < this->FaceOffsets[static_cast<size_t>(w) + 1]; ++i)
    {
      const int f = this->Faces[static_cast<size_t>(i)];
      if (scratch.FaceStamp[static_cast<size_t>(f)] == run)
      {
        continue;
      }
      scratch.FaceStamp[static_cast<size_t>(f)] = run;
      const std::array<int, 3>& corner = this->Corners[static_cast<size_t>(f)];
      int level[3];
      for (int c = 0; c < 3; ++c)
      {
        touch(corner[static_cast<size_t>(c)]);
        level[c] = scratch.Level[static_cast<size_t>(corner[static_cast<size_t>(c)])];
      }
      const int low = std::min({ level[0], level[1], level[2] });
      const int high = std::max({ level[0], level[1], level[2] });
      if (high < count)
      {
        wholeArea[static_cast<size_t>(high)] += this->FaceArea[static_cast<size_t>(f)];
      }
      for (int k = low; k < std::min(high, count); ++k)
      {
        const double radius = (k + 1) * spacing;
        bool inside[3];
        for (int c = 0; c < 3; ++c)
        {
          inside[c] = level[c] <= k;
        }
        Segment segment;
        segment.Face = f;
        int found = 0, lone = -1;
        for (int c = 0; c < 3; ++c)
        {
          if (inside[(c + 1) % 3] == inside[(c + 2) % 3])
          {
            lone = c;
            continue;
          }
          const int a = corner[static_cast<size_t>((c + 1) % 3)];
          const int b = corner[static_cast<size_t>((c + 2) % 3)];
          const int in = inside[(c + 1) % 3] ? a : b, out = inside[(c + 1) % 3] ? b : a;
          // Exact sphere–edge intersection from the inside end.
          const Eigen::Vector3d q = this->Points[static_cast<size_t>(in)] - p;
          const Eigen::Vector3d e =
            this->Points[static_cast<size_t>(out)] - this->Points[static_cast<size_t>(in)];
          const double ee = e.squaredNorm(), qe = q.dot(e);
          const double discriminant =
            std::max(0.0, qe * qe - ee * (q.squaredNorm() - radius * radius));
          const double t =
            ee > 0.0 ? std::clamp((-qe + std::sqrt(discriminant)) / ee, 0.0, 1.0) : 0.0;
          segment.Edge[found] = this->Edges[static_cast<size_t>(f)][static_cast<size_t>(c)];
          segment.End[found] = this->Points[static_cast<size_t>(in)] + t * e;
          ++found;
        }
        if (found != 2 || lone < 0)
        {
          continue;
        }
        // The inside part of the face: the lone corner's triangle, or the rest of the face.
        const Eigen::Vector3d& apex = this->Points[static_cast<size_t>(corner[static_cast<size_t>(lone)])];
        const double cornerTriangle =
          0.5 * (segment.End[0] - apex).cross(segment.End[1] - apex).norm();
        rings[static_cast<size_t>(k)].Area += inside[lone]
          ? cornerTriangle
          : std::max(0.0, this->FaceArea[static_cast<size_t>(f)] - cornerTriangle);
        segments[static_cast<size_t>(k)].push_back(segment);
      }
    }
  }
  double whole = 0.0;
  for (int k = 0; k < count; ++k)
  {
    whole += wholeArea[static_cast<size_t>(k)];
    rings[static_cast<size_t>(k)].Area += whole;
    this->Chain(segments[static_cast<size_t>(k)], sampleSpacing, scratch, rings[static_cast<size_t>(k)]);
  }
}

void SphereRings::Chain(
  const std::vector<Segment>& segments, double sampleSpacing, Scratch& scratch, Ring& ring) const
{
  if (segments.empty())
  {
    return; // the component lies inside the sphere: an empty ring
  }
  // Chain the segments through their shared edges (an edge holds at most two cut ends; a
  // third, at a non-manifold edge, starts a new pair).
  const int run = ++scratch.Run;
  std::vector<int> endPartner(2 * segments.size(), -1);
  for (size_t s = 0; s < segments.size(); ++s)
  {
    for (int end = 0; end < 2; ++end)
    {
      const size_t edge = static_cast<size_t>(segments[s].Edge[end]);
      const int id = static_cast<int>(2 * s) + end;
      if (scratch.EdgeStamp[edge] == run && scratch.EdgeEnd[edge] >= 0)
      {
        endPartner[static_cast<size_t>(id)] = scratch.EdgeEnd[edge];
        endPartner[static_cast<size_t>(scratch.EdgeEnd[edge])] = id;
        scratch.EdgeEnd[edge] = -1;
      }
      else
      {
        scratch.EdgeStamp[edge] = run;
        scratch.EdgeEnd[edge] = id;
      }
    }
  }
  std::vector<char> used(segments.size(), 0);
  std::vector<Eigen::Vector3d> points;
  std::vector<int> pointFaces;
  std::vector<double> cumulative;
  auto walk = [&](int first, int entry, bool open)
  {
    points.clear();
    pointFaces.clear();
    points.push_back(segments[static_cast<size_t>(first)].End[entry]);
    int s = first, in = entry;
    bool closed = false;
    while (true)
    {
      used[static_cast<size_t>(s)] = 1;
      const int out = 1 - in;
      points.push_back(segments[static_cast<size_t>(s)].End[out]);
      pointFaces.push_back(segments[static_cast<size_t>(s)].Face);
      const int next = endPartner[static_cast<size_t>(2 * s + out)];
      if (next < 0)
      {
        break; // the mesh boundary
      }
      if (next / 2 == first && !open)
      {
        closed = true;
        break;
      }
      if (used[static_cast<size_t>(next / 2)])
      {
        break;
      }
      s = next / 2;
      in = next % 2;
    }
    // Arc-length resampling.
    cumulative.assign(points.size(), 0.0);
    for (size_t i = 1; i < points.size(); ++i)
    {
      cumulative[i] = cumulative[i - 1] + (points[i] - points[i - 1]).norm();
    }
    const double length = cumulative.back();
    ring.Length += length;
    ring.LoopStart.push_back(static_cast<int>(ring.Samples.size()));
    ring.LoopClosed.push_back(closed ? 1 : 0);
    ring.Partial = ring.Partial || !closed;
    const int samples = std::max(1, static_cast<int>(std::lround(length / sampleSpacing)));
    size_t piece = 1;
    for (int j = 0; j < samples; ++j)
    {
      const double at = (j + 0.5) * length / samples;
      while (piece + 1 < points.size() && cumulative[piece] < at)
      {
        ++piece;
      }
      const double span = cumulative[piece] - cumulative[piece - 1];
      const double t = span > 0.0 ? (at - cumulative[piece - 1]) / span : 0.0;
      RingSample sample;
      sample.Point = points[piece - 1] + t * (points[piece] - points[piece - 1]);
      sample.Face = pointFaces[piece - 1];
      const std::array<int, 3>& corner = this->Corners[static_cast<size_t>(sample.Face)];
      sample.Barycentric = BarycentricCoordinates(this->Points[static_cast<size_t>(corner[0])],
        this->Points[static_cast<size_t>(corner[1])], this->Points[static_cast<size_t>(corner[2])],
        sample.Point);
      ring.Samples.push_back(sample);
    }
  };
  // Open chains first (from an end on the mesh boundary), then the closed loops.
  for (size_t s = 0; s < segments.size(); ++s)
  {
    for (int end = 0; end < 2; ++end)
    {
      if (!used[s] && endPartner[2 * s + static_cast<size_t>(end)] < 0)
      {
        walk(static_cast<int>(s), end, true);
      }
    }
  }
  for (size_t s = 0; s < segments.size(); ++s)
  {
    if (!used[s])
    {
      walk(static_cast<int>(s), 0, false);
    }
  }
  ring.LoopStart.push_back(static_cast<int>(ring.Samples.size()));
}

} // namespace selfsim
