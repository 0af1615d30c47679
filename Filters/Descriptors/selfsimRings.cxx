// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimRings.h"

#include "selfsimMeshOperators.h"

#include <algorithm>
#include <cmath>

namespace selfsim
{
namespace
{
struct Segment
{
  int Face;
  int Edge[2];
  Eigen::Vector3d End[2];
};

Eigen::Vector3d Barycentric(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
  const Eigen::Vector3d& c, const Eigen::Vector3d& x)
{
  const Eigen::Vector3d v0 = b - a, v1 = c - a, v2 = x - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1);
  const double d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double denominator = d00 * d11 - d01 * d01;
  if (!(denominator > 0.0))
  {
    return Eigen::Vector3d::Constant(1.0 / 3.0);
  }
  const double s = (d11 * d20 - d01 * d21) / denominator;
  const double t = (d00 * d21 - d01 * d20) / denominator;
  return Eigen::Vector3d(1.0 - s - t, s, t);
}
} // namespace

SphereRings::SphereRings(const VertexMatrix& vertices, const FaceMatrix& faces)
  : V(vertices)
  , F(faces)
  , Topology(ComputeEdgeTopology(faces))
  , FaceArea(FaceAreas(vertices, faces))
{
  const int n = static_cast<int>(vertices.rows());
  std::vector<std::vector<int>> lists(static_cast<size_t>(n));
  this->FaceOffsets.assign(static_cast<size_t>(n) + 1, 0);
  for (int f = 0; f < faces.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      lists[static_cast<size_t>(faces(f, c))].push_back(faces(f, (c + 1) % 3));
      lists[static_cast<size_t>(faces(f, c))].push_back(faces(f, (c + 2) % 3));
      ++this->FaceOffsets[static_cast<size_t>(faces(f, c)) + 1];
    }
  }
  this->NeighbourOffsets.assign(static_cast<size_t>(n) + 1, 0);
  for (int v = 0; v < n; ++v)
  {
    std::vector<int>& list = lists[static_cast<size_t>(v)];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    this->Neighbours.insert(this->Neighbours.end(), list.begin(), list.end());
    this->NeighbourOffsets[static_cast<size_t>(v) + 1] = static_cast<int>(this->Neighbours.size());
    this->FaceOffsets[static_cast<size_t>(v) + 1] += this->FaceOffsets[static_cast<size_t>(v)];
  }
  this->Faces.resize(static_cast<size_t>(this->FaceOffsets.back()));
  std::vector<int> fill(this->FaceOffsets.begin(), this->FaceOffsets.end() - 1);
  for (int f = 0; f < faces.rows(); ++f)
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
  scratch.VertexStamp.assign(static_cast<size_t>(this->V.rows()), -1);
  scratch.ComponentStamp.assign(static_cast<size_t>(this->V.rows()), -1);
  scratch.FaceStamp.assign(static_cast<size_t>(this->F.rows()), -1);
  scratch.Distance.assign(static_cast<size_t>(this->V.rows()), 0.0);
  return scratch;
}

void SphereRings::Compute(int center, int count, double spacing, double sampleSpacing,
  Scratch& scratch, std::vector<Ring>& rings) const
{
  rings.assign(static_cast<size_t>(std::max(count, 0)), Ring());
  const Eigen::Vector3d p = this->V.row(center).transpose();
  const int distanceRun = ++scratch.Run;
  auto distance = [&](int x)
  {
    if (scratch.VertexStamp[static_cast<size_t>(x)] != distanceRun)
    {
      scratch.VertexStamp[static_cast<size_t>(x)] = distanceRun;
      scratch.Distance[static_cast<size_t>(x)] = (this->V.row(x).transpose() - p).norm();
    }
    return scratch.Distance[static_cast<size_t>(x)];
  };
  std::vector<Segment> segments;
  std::vector<std::pair<int, int>> ends; // (edge, 2·segment + end)
  for (int k = 0; k < count; ++k)
  {
    Ring& ring = rings[static_cast<size_t>(k)];
    const double radius = (k + 1) * spacing;
    const int run = ++scratch.Run;
    // The component of {|x − p| < radius} holding the centre.
    scratch.Region.assign(1, center);
    scratch.ComponentStamp[static_cast<size_t>(center)] = run;
    for (size_t head = 0; head < scratch.Region.size(); ++head)
    {
      const int w = scratch.Region[head];
      for (int i = this->NeighbourOffsets[static_cast<size_t>(w)];
           i < this->NeighbourOffsets[static_cast<size_t>(w) + 1]; ++i)
      {
        const int x = this->Neighbours[static_cast<size_t>(i)];
        if (scratch.ComponentStamp[static_cast<size_t>(x)] != run && distance(x) < radius)
        {
          scratch.ComponentStamp[static_cast<size_t>(x)] = run;
          scratch.Region.push_back(x);
        }
      }
    }
    // Faces of the component: whole ones add their area, cut ones a segment.
    segments.clear();
    for (int w : scratch.Region)
    {
      for (int i = this->FaceOffsets[static_cast<size_t>(w)];
           i < this->FaceOffsets[static_cast<size_t>(w) + 1]; ++i)
      {
        const int f = this->Faces[static_cast<size_t>(i)];
        if (scratch.FaceStamp[static_cast<size_t>(f)] == run)
        {
          continue;
        }
        scratch.FaceStamp[static_cast<size_t>(f)] = run;
        bool inside[3];
        int insideCount = 0;
        for (int c = 0; c < 3; ++c)
        {
          inside[c] = scratch.ComponentStamp[static_cast<size_t>(this->F(f, c))] == run;
          insideCount += inside[c];
        }
        if (insideCount == 3)
        {
          ring.Area += this->FaceArea[f];
          continue;
        }
        Segment segment;
        segment.Face = f;
        int found = 0;
        int lone = -1; // the corner on its own side
        for (int c = 0; c < 3; ++c)
        {
          const int a = this->F(f, (c + 1) % 3), b = this->F(f, (c + 2) % 3);
          if (inside[(c + 1) % 3] == inside[(c + 2) % 3])
          {
            lone = c;
            continue;
          }
          const int in = inside[(c + 1) % 3] ? a : b, out = inside[(c + 1) % 3] ? b : a;
          // Exact sphere–edge intersection from the inside end.
          const Eigen::Vector3d q = this->V.row(in).transpose() - p;
          const Eigen::Vector3d e = (this->V.row(out) - this->V.row(in)).transpose();
          const double ee = e.squaredNorm(), qe = q.dot(e);
          const double discriminant = std::max(0.0, qe * qe - ee * (q.squaredNorm() - radius * radius));
          const double t = ee > 0.0 ? std::clamp((-qe + std::sqrt(discriminant)) / ee, 0.0, 1.0) : 0.0;
          segment.Edge[found] = this->Topology.FaceEdges(f, c);
          segment.End[found] = this->V.row(in).transpose() + t * e;
          ++found;
        }
        if (found != 2 || lone < 0)
        {
          continue;
        }
        // The inside part of the face: the lone corner's triangle, or the rest of the face.
        const Eigen::Vector3d corner = this->V.row(this->F(f, lone)).transpose();
        const double cornerTriangle =
          0.5 * (segment.End[0] - corner).cross(segment.End[1] - corner).norm();
        ring.Area += inside[lone] ? cornerTriangle : std::max(0.0, this->FaceArea[f] - cornerTriangle);
        segments.push_back(segment);
      }
    }
    if (segments.empty())
    {
      continue; // the component lies inside the sphere: an empty ring
    }
    // Chain the segments through their shared edges.
    ends.clear();
    for (size_t s = 0; s < segments.size(); ++s)
    {
      ends.emplace_back(segments[s].Edge[0], static_cast<int>(2 * s));
      ends.emplace_back(segments[s].Edge[1], static_cast<int>(2 * s + 1));
    }
    std::sort(ends.begin(), ends.end());
    std::vector<int> endPartner(2 * segments.size(), -1);
    for (size_t i = 0; i + 1 < ends.size(); ++i)
    {
      if (ends[i].first == ends[i + 1].first && endPartner[static_cast<size_t>(ends[i].second)] < 0 &&
        endPartner[static_cast<size_t>(ends[i + 1].second)] < 0)
      {
        endPartner[static_cast<size_t>(ends[i].second)] = ends[i + 1].second;
        endPartner[static_cast<size_t>(ends[i + 1].second)] = ends[i].second;
        ++i;
      }
    }
    std::vector<char> used(segments.size(), 0);
    std::vector<Eigen::Vector3d> points;
    std::vector<int> pointFaces;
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
      std::vector<double> cumulative(points.size(), 0.0);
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
        sample.Barycentric = Barycentric(this->V.row(this->F(sample.Face, 0)).transpose(),
          this->V.row(this->F(sample.Face, 1)).transpose(),
          this->V.row(this->F(sample.Face, 2)).transpose(), sample.Point);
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
}

} // namespace selfsim
