// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimRings.h"

#include "selfsimMeshOperators.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <cmath>
#include <limits>

namespace selfsim
{

namespace
{
/// Spreads the low 10 bits of x to every third bit (for a 30-bit Morton code).
std::uint32_t Spread(std::uint32_t x)
{
  x &= 0x3ffu;
  x = (x | (x << 16)) & 0x030000ffu;
  x = (x | (x << 8)) & 0x0300f00fu;
  x = (x | (x << 4)) & 0x030c30c3u;
  x = (x | (x << 2)) & 0x09249249u;
  return x;
}
} // namespace

SurfaceRings::SurfaceRings(const VertexMatrix& inputVertices, const FaceMatrix& inputFaces,
  RingSampler sampler, const Eigen::MatrixXd& inputNormals)
  : Kind(sampler)
{
  const int n = static_cast<int>(inputVertices.rows());
  const int m = static_cast<int>(inputFaces.rows());
  // Internally vertices are numbered along a Morton curve and faces by their first vertex, so
  // that a region's vertices and faces are near each other in memory (the searches are memory
  // bound: 1.5–2× on scanned meshes). Ids are mapped back in every result.
  this->VertexOrder.resize(static_cast<size_t>(n));
  std::iota(this->VertexOrder.begin(), this->VertexOrder.end(), 0);
  if (n > 0)
  {
    const Eigen::RowVector3d low = inputVertices.colwise().minCoeff();
    const Eigen::RowVector3d extent =
      (inputVertices.colwise().maxCoeff() - low).cwiseMax(std::numeric_limits<double>::min());
    std::vector<std::uint32_t> code(static_cast<size_t>(n));
    for (int v = 0; v < n; ++v)
    {
      const Eigen::RowVector3d t = (inputVertices.row(v) - low).cwiseQuotient(extent) * 1023.0;
      code[static_cast<size_t>(v)] = Spread(static_cast<std::uint32_t>(t[0])) |
        (Spread(static_cast<std::uint32_t>(t[1])) << 1) |
        (Spread(static_cast<std::uint32_t>(t[2])) << 2);
    }
    std::stable_sort(this->VertexOrder.begin(), this->VertexOrder.end(),
      [&](int a, int b) { return code[static_cast<size_t>(a)] < code[static_cast<size_t>(b)]; });
  }
  this->VertexRank.resize(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v)
  {
    this->VertexRank[static_cast<size_t>(this->VertexOrder[static_cast<size_t>(v)])] = v;
  }
  std::vector<int> firstCorner(static_cast<size_t>(m));
  for (int f = 0; f < m; ++f)
  {
    firstCorner[static_cast<size_t>(f)] =
      std::min({ this->VertexRank[static_cast<size_t>(inputFaces(f, 0))],
        this->VertexRank[static_cast<size_t>(inputFaces(f, 1))],
        this->VertexRank[static_cast<size_t>(inputFaces(f, 2))] });
  }
  this->FaceOrder.resize(static_cast<size_t>(m));
  std::iota(this->FaceOrder.begin(), this->FaceOrder.end(), 0);
  std::stable_sort(this->FaceOrder.begin(), this->FaceOrder.end(),
    [&](int a, int b)
    { return firstCorner[static_cast<size_t>(a)] < firstCorner[static_cast<size_t>(b)]; });
  VertexMatrix vertices(n, 3);
  Eigen::MatrixXd normals(inputNormals.rows() == n ? n : 0, 3);
  for (int v = 0; v < n; ++v)
  {
    vertices.row(v) = inputVertices.row(this->VertexOrder[static_cast<size_t>(v)]);
    if (normals.rows() == n)
    {
      normals.row(v) = inputNormals.row(this->VertexOrder[static_cast<size_t>(v)]);
    }
  }
  FaceMatrix faces(m, 3);
  for (int f = 0; f < m; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      faces(f, c) =
        this
          ->VertexRank[static_cast<size_t>(inputFaces(this->FaceOrder[static_cast<size_t>(f)], c))];
    }
  }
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
  if (sampler == RingSampler::ExponentialMap)
  {
    const Eigen::MatrixXd N =
      normals.rows() == vertices.rows() ? normals : VertexNormals(vertices, faces);
    this->Normals.resize(static_cast<size_t>(n));
    for (int v = 0; v < n; ++v)
    {
      this->Normals[static_cast<size_t>(v)] = N.row(v).transpose();
    }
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

SurfaceRings::Scratch SurfaceRings::MakeScratch() const
{
  Scratch scratch;
  scratch.VertexStamp.assign(this->Points.size(), -1);
  scratch.BlockedStamp.assign(this->Points.size(), -1);
  scratch.Level.assign(this->Points.size(), 0);
  scratch.FaceStamp.assign(this->Corners.size(), -1);
  scratch.Distance.assign(this->Points.size(), 0.0);
  scratch.EdgeStamp.assign(static_cast<size_t>(this->NumberOfEdges), -1);
  scratch.EdgeEnd.assign(static_cast<size_t>(this->NumberOfEdges), -1);
  if (this->Kind == RingSampler::ExponentialMap)
  {
    scratch.Tangent.assign(this->Points.size(), Eigen::Vector2d::Zero());
    scratch.Weight.assign(this->Points.size(), 0.0);
  }
  return scratch;
}

namespace
{
constexpr unsigned char Outside = 255;
}

void SurfaceRings::Grow(int center, int count, double spacing, Scratch& scratch) const
{
  const Eigen::Vector3d p = this->Points[static_cast<size_t>(center)];
  const int run = scratch.Run;
  auto touch = [&](int x)
  {
    if (scratch.VertexStamp[static_cast<size_t>(x)] != run)
    {
      scratch.VertexStamp[static_cast<size_t>(x)] = run;
      scratch.Distance[static_cast<size_t>(x)] =
        (this->Points[static_cast<size_t>(x)] - p).squaredNorm();
      scratch.Level[static_cast<size_t>(x)] = Outside;
    }
  };
  // One breadth-first search grown ring by ring: vertices stopped by a smaller sphere wait in
  // Blocked and seed the next one, so every vertex is visited once.
  scratch.Region.clear();
  scratch.Blocked.clear();
  scratch.Frontier.clear();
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
        if (scratch.Level[static_cast<size_t>(x)] != Outside)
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
      bool frontier = false;
      for (int i = this->NeighbourOffsets[static_cast<size_t>(w)];
           i < this->NeighbourOffsets[static_cast<size_t>(w) + 1]; ++i)
      {
        const int x = this->Neighbours[static_cast<size_t>(i)];
        touch(x);
        if (scratch.Level[static_cast<size_t>(x)] != Outside)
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
          frontier = true;
          if (scratch.BlockedStamp[static_cast<size_t>(x)] != run)
          {
            scratch.BlockedStamp[static_cast<size_t>(x)] = run;
            scratch.Blocked.push_back(x);
          }
        }
      }
      // A neighbour of a higher level was outside when w was reached: only such vertices
      // touch faces that some ring cuts.
      if (frontier)
      {
        scratch.Frontier.push_back(w);
      }
    }
  }
}

void SurfaceRings::March(int center, int count, double spacing, Scratch& scratch) const
{
  const int run = scratch.Run;
  const bool exponential = this->Kind == RingSampler::ExponentialMap;
  const double largest = count * spacing;
  const Eigen::Vector3d p = this->Points[static_cast<size_t>(center)];
  // The exponential map's tangent frame at p.
  Eigen::Vector3d normalP = Eigen::Vector3d::UnitZ(), frameU = Eigen::Vector3d::UnitX(),
                  frameV = Eigen::Vector3d::UnitY();
  if (exponential)
  {
    normalP = this->Normals[static_cast<size_t>(center)];
    frameU = normalP.unitOrthogonal();
    frameV = normalP.cross(frameU);
  }
  auto touch = [&](int x)
  {
    if (scratch.VertexStamp[static_cast<size_t>(x)] != run)
    {
      scratch.VertexStamp[static_cast<size_t>(x)] = run;
      scratch.Distance[static_cast<size_t>(x)] = std::numeric_limits<double>::infinity();
      scratch.Level[static_cast<size_t>(x)] = Outside;
      if (exponential)
      {
        scratch.Weight[static_cast<size_t>(x)] = 0.0;
        scratch.Tangent[static_cast<size_t>(x)].setZero();
      }
    }
  };
  auto accepted = [&](int x)
  {
    return scratch.VertexStamp[static_cast<size_t>(x)] == run &&
      scratch.Level[static_cast<size_t>(x)] != Outside;
  };
  auto offer = [&](int x, double d)
  {
    if (d < scratch.Distance[static_cast<size_t>(x)])
    {
      scratch.Distance[static_cast<size_t>(x)] = d;
      scratch.Heap.emplace_back(-d, x);
      std::push_heap(scratch.Heap.begin(), scratch.Heap.end());
    }
  };
  // The edge from an accepted x to y carried into p's tangent plane (exponential map).
  auto carry = [&](int x, int y) -> Eigen::Vector2d
  {
    const Eigen::Vector3d& nx = this->Normals[static_cast<size_t>(x)];
    const Eigen::Vector3d edge =
      this->Points[static_cast<size_t>(y)] - this->Points[static_cast<size_t>(x)];
    Eigen::Vector3d t = edge - edge.dot(nx) * nx;
    const double length = t.norm();
    t = length > 0.0 ? Eigen::Vector3d(t * (edge.norm() / length)) : edge;
    // Rodrigues rotation taking nx onto normalP, applied to t.
    const double c = nx.dot(normalP);
    if (c > -0.999)
    {
      const Eigen::Vector3d k = nx.cross(normalP);
      t = t * c + k.cross(t) + k * (k.dot(t) / (1.0 + c));
    }
    return Eigen::Vector2d(t.dot(frameU), t.dot(frameV));
  };
  scratch.Region.clear();
  scratch.Heap.clear();
  touch(center);
  scratch.Distance[static_cast<size_t>(center)] = 0.0;
  if (exponential)
  {
    scratch.Tangent[static_cast<size_t>(center)].setZero();
  }
  scratch.Heap.emplace_back(0.0, center);
  while (!scratch.Heap.empty())
  {
    std::pop_heap(scratch.Heap.begin(), scratch.Heap.end());
    const double d = -scratch.Heap.back().first;
    const int x = scratch.Heap.back().second;
    scratch.Heap.pop_back();
    if (accepted(x) || d != scratch.Distance[static_cast<size_t>(x)])
    {
      continue; // a stale entry
    }
    if (exponential && x != center)
    {
      scratch.Tangent[static_cast<size_t>(x)] /= scratch.Weight[static_cast<size_t>(x)];
    }
    if (d >= largest)
    {
      break;
    }
    scratch.Level[static_cast<size_t>(x)] =
      static_cast<unsigned char>(std::min(count - 1, static_cast<int>(d / spacing)));
    scratch.Region.push_back(x);
    const Eigen::Vector3d& px = this->Points[static_cast<size_t>(x)];
    if (exponential)
    {
      const Eigen::Vector2d ux = scratch.Tangent[static_cast<size_t>(x)];
      for (int i = this->NeighbourOffsets[static_cast<size_t>(x)];
           i < this->NeighbourOffsets[static_cast<size_t>(x) + 1]; ++i)
      {
        const int y = this->Neighbours[static_cast<size_t>(i)];
        touch(y);
        if (accepted(y))
        {
          continue;
        }
        // Upwind averaging (Schmidt et al. §3): the mean of the estimates through every
        // accepted neighbour, weighted by 1/|x − y|², so that no single zig-zag path decides.
        const Eigen::Vector2d through =
          x == center ? carry(center, y) : Eigen::Vector2d(ux + carry(x, y));
        const double w = 1.0 /
          std::max((this->Points[static_cast<size_t>(y)] - px).squaredNorm(),
            std::numeric_limits<double>::min());
        scratch.Weight[static_cast<size_t>(y)] += w;
        scratch.Tangent[static_cast<size_t>(y)] += w * through;
        const double estimate =
          (scratch.Tangent[static_cast<size_t>(y)] / scratch.Weight[static_cast<size_t>(y)]).norm();
        scratch.Distance[static_cast<size_t>(y)] = estimate;
        scratch.Heap.emplace_back(-estimate, y);
        std::push_heap(scratch.Heap.begin(), scratch.Heap.end());
      }
      continue;
    }
    // Geodesic: every face of x offers updates to its other corners.
    for (int i = this->FaceOffsets[static_cast<size_t>(x)];
         i < this->FaceOffsets[static_cast<size_t>(x) + 1]; ++i)
    {
      const std::array<int, 3>& corner =
        this->Corners[static_cast<size_t>(this->Faces[static_cast<size_t>(i)])];
      const int own = corner[0] == x ? 0 : corner[1] == x ? 1 : 2;
      for (int c = 0; c < 3; ++c)
      {
        const int y = corner[static_cast<size_t>(c)];
        if (y == x)
        {
          continue;
        }
        touch(y);
        if (accepted(y))
        {
          continue;
        }
        const Eigen::Vector3d& py = this->Points[static_cast<size_t>(y)];
        if (x == center)
        {
          offer(y, (py - px).norm()); // the one-ring exactly
          continue;
        }
        double best = d + (py - px).norm();
        const int z = corner[static_cast<size_t>(3 - c - own)];
        touch(z);
        if (accepted(z))
        {
          // Unfold the triangle: x at the origin, z on the positive axis, y above it; the
          // virtual source below it, at distances d and d_z from x and z.
          const Eigen::Vector3d& pz = this->Points[static_cast<size_t>(z)];
          const double e = (pz - px).norm(), dz = scratch.Distance[static_cast<size_t>(z)];
          const double xy = (py - px).norm(), zy = (py - pz).norm();
          if (e > 0.0)
          {
            const double ya = (xy * xy - zy * zy + e * e) / (2.0 * e);
            const double yb = std::sqrt(std::max(0.0, xy * xy - ya * ya));
            const double sa = (d * d - dz * dz + e * e) / (2.0 * e);
            const double sb2 = d * d - sa * sa;
            if (sb2 >= 0.0)
            {
              const double sb = -std::sqrt(sb2);
              // Where the ray from the source to y crosses the axis.
              const double t = (0.0 - sb) / (yb - sb);
              const double crossing = sa + t * (ya - sa);
              if (crossing >= 0.0 && crossing <= e)
              {
                best = std::min(best, std::hypot(ya - sa, yb - sb));
              }
            }
            best = std::min(best, dz + zy);
          }
        }
        offer(y, best);
      }
    }
  }
}

void SurfaceRings::Neighbourhood(
  int center, double radius, Scratch& scratch, std::vector<std::pair<int, double>>& vertices) const
{
  vertices.clear();
  ++scratch.Run;
  const bool sphere = this->Kind == RingSampler::Sphere;
  center = this->VertexRank[static_cast<size_t>(center)];
  if (sphere)
  {
    this->Grow(center, 1, radius, scratch);
  }
  else
  {
    this->March(center, 1, radius, scratch);
  }
  for (int x : scratch.Region)
  {
    const double d = scratch.Distance[static_cast<size_t>(x)];
    vertices.emplace_back(this->VertexOrder[static_cast<size_t>(x)], sphere ? std::sqrt(d) : d);
  }
}

void SurfaceRings::RegionOf(
  const Scratch& scratch, std::vector<int>& vertices, std::vector<unsigned char>& levels) const
{
  vertices.resize(scratch.Region.size());
  levels.resize(scratch.Region.size());
  for (size_t i = 0; i < scratch.Region.size(); ++i)
  {
    const int x = scratch.Region[i];
    vertices[i] = this->VertexOrder[static_cast<size_t>(x)];
    levels[i] = scratch.Level[static_cast<size_t>(x)];
  }
}

void SurfaceRings::Compute(int center, int count, double spacing, double sampleSpacing,
  Scratch& scratch, std::vector<Ring>& rings, bool computeArea) const
{
  rings.assign(static_cast<size_t>(std::max(count, 0)), Ring());
  if (count <= 0)
  {
    return;
  }
  center = this->VertexRank[static_cast<size_t>(center)];
  const Eigen::Vector3d p = this->Points[static_cast<size_t>(center)];
  const int run = ++scratch.Run;
  const bool sphere = this->Kind == RingSampler::Sphere;
  if (sphere)
  {
    this->Grow(center, count, spacing, scratch);
  }
  else
  {
    this->March(center, count, spacing, scratch);
  }
  auto touch = [&](int x)
  {
    if (scratch.VertexStamp[static_cast<size_t>(x)] != run)
    {
      scratch.VertexStamp[static_cast<size_t>(x)] = run;
      scratch.Distance[static_cast<size_t>(x)] = sphere
        ? (this->Points[static_cast<size_t>(x)] - p).squaredNorm()
        : std::numeric_limits<double>::infinity();
      scratch.Level[static_cast<size_t>(x)] = Outside;
    }
  };

  // Every face touching the region once: whole for the rings from its highest corner level
  // on, cut by the rings from its lowest level up to that one.
  std::vector<std::vector<Segment>> segments(static_cast<size_t>(count));
  std::vector<double> wholeArea(static_cast<size_t>(count) + 1, 0.0);
  const bool frontierOnly = sphere && !computeArea;
  for (int w : frontierOnly ? scratch.Frontier : scratch.Region)
  {
    if (!computeArea && !frontierOnly)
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
          const Eigen::Vector3d e =
            this->Points[static_cast<size_t>(out)] - this->Points[static_cast<size_t>(in)];
          double t = 0.0;
          if (sphere)
          {
            // Exact sphere–edge intersection from the inside end.
            const Eigen::Vector3d q = this->Points[static_cast<size_t>(in)] - p;
            const double ee = e.squaredNorm(), qe = q.dot(e);
            const double discriminant =
              std::max(0.0, qe * qe - ee * (q.squaredNorm() - radius * radius));
            t = ee > 0.0 ? std::clamp((-qe + std::sqrt(discriminant)) / ee, 0.0, 1.0) : 0.0;
          }
          else
          {
            const double din = scratch.Distance[static_cast<size_t>(in)];
            const double dout = scratch.Distance[static_cast<size_t>(out)];
            t = std::isfinite(dout) && dout > din
              ? std::clamp((radius - din) / (dout - din), 0.0, 1.0)
              : 1.0;
          }
          segment.Edge[found] = this->Edges[static_cast<size_t>(f)][static_cast<size_t>(c)];
          segment.End[found] = this->Points[static_cast<size_t>(in)] + t * e;
          ++found;
        }
        if (found != 2 || lone < 0)
        {
          continue;
        }
        // The inside part of the face: the lone corner's triangle, or the rest of the face.
        const Eigen::Vector3d& apex =
          this->Points[static_cast<size_t>(corner[static_cast<size_t>(lone)])];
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
    this->Chain(
      segments[static_cast<size_t>(k)], sampleSpacing, scratch, rings[static_cast<size_t>(k)]);
  }
}

void SurfaceRings::Chain(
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
      sample.Face = this->FaceOrder[static_cast<size_t>(sample.Face)];
      ring.Samples.push_back(sample);
    }
  };
  // Open chains first (from an end on the mesh boundary), then the closed loops; each started
  // at its segment of the lowest input face id, so that where the resampling begins depends on
  // the mesh, not on the internal order or on how the mesh is placed.
  auto key = [&](int segment)
  { return this->FaceOrder[static_cast<size_t>(segments[static_cast<size_t>(segment)].Face)]; };
  std::vector<std::pair<int, int>> openEnds; // (input face id, 2·segment + end)
  for (size_t s = 0; s < segments.size(); ++s)
  {
    for (int end = 0; end < 2; ++end)
    {
      if (endPartner[2 * s + static_cast<size_t>(end)] < 0)
      {
        openEnds.emplace_back(key(static_cast<int>(s)), static_cast<int>(2 * s) + end);
      }
    }
  }
  std::sort(openEnds.begin(), openEnds.end());
  for (const auto& [face, id] : openEnds)
  {
    if (!used[static_cast<size_t>(id / 2)])
    {
      walk(id / 2, id % 2, true);
    }
  }
  for (size_t s = 0; s < segments.size(); ++s)
  {
    if (used[s])
    {
      continue;
    }
    // Go round the loop once for its segment of the lowest key; start there, End[0] first.
    int best = static_cast<int>(s), t = static_cast<int>(s), in = 0;
    while (true)
    {
      const int next = endPartner[static_cast<size_t>(2 * t + 1 - in)];
      if (next < 0 || next / 2 == static_cast<int>(s))
      {
        break;
      }
      t = next / 2;
      in = next % 2;
      if (key(t) < key(best))
      {
        best = t;
      }
    }
    walk(best, 0, false);
  }
  ring.LoopStart.push_back(static_cast<int>(ring.Samples.size()));
}

} // namespace selfsim
