// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimGiftiPolyData.h
 * @brief GIfTI data arrays ↔ VTK arrays, shared by vtkGIfTIReader, vtkGIfTIDataReader and
 * vtkGIfTIWriter (private to the Mesh module).
 */
#ifndef selfsimGiftiPolyData_h
#define selfsimGiftiPolyData_h

#include "selfsimGifti.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkDataArray;
class vtkFieldData;
class vtkPointData;

namespace selfsim
{
/// Whether an array holds per-vertex data (anything but the coordinates and the triangles).
bool IsGiftiVertexData(const GiftiDataArray& array);

/**
 * The point-array name of a data array: its metadata Name (a path's base name; a FreeSurfer
 * file name, lh.* or rh.*, gives its extension: lh.sulc → `Sulc`), else after its intent (`Shape`,
 * `Label`, `Data`); made unique among the arrays already in pointData by a number.
 */
std::string GiftiPointArrayName(const GiftiDataArray& array, vtkPointData* pointData);

/// A VTK array of the stored type (float, int, unsigned char) with Columns components.
vtkSmartPointer<vtkDataArray> ToVtkArray(const GiftiDataArray& array, const std::string& name);

/// Adds the label table as the field arrays GIfTILabelKeys, GIfTILabelNames, GIfTILabelColours.
void AddGiftiLabelTable(const GiftiImage& image, vtkFieldData* fieldData);

/// The label table in fieldData (empty when it has none or an inconsistent one).
std::vector<GiftiLabel> GiftiLabelTableFromFieldData(vtkFieldData* fieldData);
} // namespace selfsim

#endif
