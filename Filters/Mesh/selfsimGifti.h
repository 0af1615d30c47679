// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimGifti.h
 * @brief GIfTI files (Documentation/Algorithms.md §12.2) read and written through the reference
 * gifticlib (Debian's libgiftiio): no VTK inside.
 *
 * A GIfTI file is XML: file metadata, a label table (key, name, RGBA in [0, 1]) and data arrays.
 * Each array has an intent (NIFTI_INTENT_POINTSET for vertex coordinates, NIFTI_INTENT_TRIANGLE
 * for faces, NIFTI_INTENT_SHAPE, NIFTI_INTENT_LABEL, … for per-vertex data), a type (float32,
 * int32, uint8), one or two dimensions, its own metadata and coordinate systems, and an encoding
 * (ASCII, Base64Binary, GZipBase64Binary, or ExternalFileBinary: raw bytes in a file next to the
 * XML) in either byte order. A file whose name ends in `.gz` is the same XML, gzip-wrapped (as
 * nilearn ships fsaverage).
 */
#ifndef selfsimGifti_h
#define selfsimGifti_h

#include "SelfSimMeshModule.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace selfsim
{
/// GIfTI's encodings (the values of gifticlib's GIFTI_ENCODING_*).
enum class GiftiEncoding
{
  Ascii = 1,
  Base64Binary = 2,
  GZipBase64Binary = 3,
  ExternalFileBinary = 4
};

/// The stored types SelfSim reads and writes (NIFTI_TYPE_* codes).
enum class GiftiType
{
  UInt8 = 2,
  Int32 = 8,
  Float32 = 16
};

/// A coordinate system of a data array: DataSpace → TransformedSpace by a 4 × 4 matrix.
struct GiftiCoordinateSystem
{
  std::string DataSpace;
  std::string TransformedSpace;
  /// Row-major 4 × 4.
  std::array<double, 16> Transform{ { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 } };
};

struct GiftiDataArray
{
  /// The NIFTI intent code (1008 POINTSET, 1009 TRIANGLE, 2005 SHAPE, 1002 LABEL, …).
  int Intent = 0;
  GiftiType Type = GiftiType::Float32;
  /// Rows × Columns (Columns 1 for a one-dimensional array).
  long long Rows = 0;
  int Columns = 1;
  /// Rows × Columns values, row-major (every float32, int32 and uint8 value exactly).
  std::vector<double> Values;
  /// As read (written: the encoding the writer is given).
  GiftiEncoding Encoding = GiftiEncoding::GZipBase64Binary;
  std::vector<std::pair<std::string, std::string>> Metadata;
  std::vector<GiftiCoordinateSystem> CoordinateSystems;
};

struct GiftiLabel
{
  int Key = 0;
  std::string Name;
  std::array<float, 4> Colour{ { 0.f, 0.f, 0.f, 1.f } };
};

struct GiftiImage
{
  std::vector<std::pair<std::string, std::string>> Metadata;
  std::vector<GiftiLabel> Labels;
  std::vector<GiftiDataArray> Arrays;
};

/// NIFTI intent codes SelfSim names.
constexpr int GiftiIntentNone = 0;
constexpr int GiftiIntentLabel = 1002;
constexpr int GiftiIntentPointSet = 1008;
constexpr int GiftiIntentTriangle = 1009;
constexpr int GiftiIntentShape = 2005;

/// The intent's name as GIfTI writes it (NIFTI_INTENT_SHAPE), "" for an unknown code.
SELFSIMMESH_EXPORT std::string GiftiIntentName(int intent);

/// Whether path's name ends in .gii or .gii.gz (any case).
SELFSIMMESH_EXPORT bool IsGiftiFileName(const std::string& path);

/**
 * Reads a GIfTI file (gzip-wrapped when its name ends in .gz; external data files relative to
 * the file's folder). Returns "" or what is wrong, for the user: no such file, not GIfTI XML or
 * malformed (an unknown encoding or data type is reported by gifticlib as malformed), an
 * external data file missing or short, a stored type other than float32, int32 and uint8, more
 * than two dimensions.
 */
SELFSIMMESH_EXPORT std::string ReadGifti(const std::string& path, GiftiImage& image);

/**
 * Writes image with every array in the given encoding (ExternalFileBinary puts the raw data in
 * PATH.data next to it), little-endian, gzip-wrapped when path ends in .gz; atomically (a reader
 * never sees half a file). Returns "" or what went wrong.
 */
SELFSIMMESH_EXPORT std::string WriteGifti(
  const GiftiImage& image, GiftiEncoding encoding, const std::string& path);

/// The value of key in metadata, "" when absent.
SELFSIMMESH_EXPORT std::string GiftiMetadataValue(
  const std::vector<std::pair<std::string, std::string>>& metadata, const std::string& key);
} // namespace selfsim

#endif
