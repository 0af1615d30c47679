// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimFreeSurfer.h
 * @brief FreeSurfer's binary surface and morphometry files (Documentation/Algorithms.md §12.1),
 * read and written in the project: no VTK inside.
 *
 * A triangle surface (`lh.white`, `lh.pial`, `lh.inflated`, `lh.sphere`, …) is, big-endian: the
 * 3-byte magic 0xFFFFFE, a "created by …" line ended by two newlines, the vertex and face counts
 * (int32), the vertices (float32 x, y, z in tkregister RAS millimetres), the faces (int32 × 3),
 * and optionally the volume-geometry footer (the int32 tag 2, 0, 20, then "key = value" lines:
 * valid, filename, volume, voxelsize, xras, yras, zras, c_ras). A morphometry file (`lh.curv`,
 * `lh.sulc`, `lh.thickness`, …) is the magic 0xFFFFFF, the vertex and face counts and the number
 * of values per vertex (int32, 1), then one float32 per vertex.
 */
#ifndef selfsimFreeSurfer_h
#define selfsimFreeSurfer_h

#include "SelfSimMeshModule.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace selfsim
{
/// The volume geometry a FreeSurfer surface may carry after its faces.
struct FreeSurferVolumeInfo
{
  bool Present = false;
  bool Valid = false;
  /// c_ras: tkregister RAS + CenterRAS = scanner RAS.
  std::array<double, 3> CenterRAS{ { 0.0, 0.0, 0.0 } };
  /// The footer's "key = value" lines as read (written back as they are).
  std::vector<std::string> Lines;
};

struct FreeSurferSurface
{
  /// #V × 3 float32 coordinates as stored (millimetres, tkregister RAS).
  Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> Vertices;
  /// #F × 3 zero-based vertex indices.
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> Faces;
  /// The first line as stored ("created by USER on DATE"); written back as it is ("created by
  /// SelfSim" when empty).
  std::string CreatedBy;
  FreeSurferVolumeInfo VolumeInfo;
};

/// Whether path starts with the triangle-surface magic (0xFFFFFE).
SELFSIMMESH_EXPORT bool IsFreeSurferSurface(const std::string& path);

/**
 * Reads a triangle surface into surface. Returns "" or what is wrong (a message for the user):
 * no such file, another magic (a quad surface, a morphometry file), a truncated file, a face
 * index out of range, a malformed footer.
 */
SELFSIMMESH_EXPORT std::string ReadFreeSurferSurface(
  const std::string& path, FreeSurferSurface& surface);

/// Writes surface (with its footer when VolumeInfo.Present); "" or what went wrong.
SELFSIMMESH_EXPORT std::string WriteFreeSurferSurface(
  const FreeSurferSurface& surface, const std::string& path);

/**
 * Reads a morphometry file's per-vertex values (float32 as stored). Returns "" or what is
 * wrong: no such file, another magic (the old 3-byte-count format is not read), more than one
 * value per vertex, a truncated file.
 */
SELFSIMMESH_EXPORT std::string ReadFreeSurferMorphometry(
  const std::string& path, std::vector<float>& values);

/// Writes per-vertex values as a morphometry file (faces: the face count stored in its
/// header, as FreeSurfer does; 0 when unknown); "" or what went wrong.
SELFSIMMESH_EXPORT std::string WriteFreeSurferMorphometry(
  const std::vector<float>& values, int faces, const std::string& path);
/// A FreeSurfer annotation (lh.aparc.annot): per-vertex structure indices and their table.
struct FreeSurferAnnotation
{
  /// Per vertex the structure index (the row of Names and Colours), −1 where the vertex's
  /// colour is in no row (unlabeled).
  std::vector<int> Labels;
  /// Per structure index its name ("" for an index the table skips).
  std::vector<std::string> Names;
  /// Per structure index R, G, B, A (A = 255 − the file's transparency).
  std::vector<std::array<unsigned char, 4>> Colours;
};

/**
 * Reads an annotation: the vertex count, (vertex, packed colour) pairs, then the colour table,
 * of version 2 (what FreeSurfer and nibabel write: rows, the original table's name, entries of
 * row, name, R, G, B, transparency) or of the old format (the entry count, the name, entries of
 * name, R, G, B, transparency in row order); a vertex's structure is the row whose colour
 * R + 256·G + 65536·B it has. Returns "" or what is wrong: no such file, a truncated file, a
 * vertex index out of range, no colour table, another table version.
 */
SELFSIMMESH_EXPORT std::string ReadFreeSurferAnnotation(
  const std::string& path, FreeSurferAnnotation& annotation);

/**
 * Writes an annotation with a version-2 colour table, atomically; unlabeled vertices (−1) get
 * the colour 0. Returns "" or what is wrong: a label outside the table, two rows of one colour
 * (FreeSurfer tells structures apart by colour), names and colours of different counts, a file
 * that cannot be written.
 */
SELFSIMMESH_EXPORT std::string WriteFreeSurferAnnotation(
  const FreeSurferAnnotation& annotation, const std::string& path);
} // namespace selfsim

#endif
