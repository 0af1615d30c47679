// SPDX-License-Identifier: GPL-3.0-or-later
// FreeSurfer's binary surfaces, morphometry and annotation files (Algorithms.md §12.1): round trips
// through the project's writer and the readers (coordinates bit for bit), the volume-geometry
// footer and its c_ras, vtkMeshReader recognising a surface by content, and every bad input. The
// files written by nibabel, the peer, are read in Testing/Python (test_freesurfer_nibabel).
#include "selfsimFreeSurfer.h"
#include "selfsimTestMeshes.h"
#include "vtkFreeSurferMorphometryReader.h"
#include "vtkFreeSurferSurfaceReader.h"
#include "vtkMeshReader.h"

#include <gtest/gtest.h>

#include <vtksys/SystemTools.hxx>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace selfsim;

namespace
{
std::string Scratch(const std::string& name)
{
  return std::string(SELFSIM_SCRATCH_DIR) + "/" + name;
}

FreeSurferSurface Sphere(bool footer)
{
  const TriangleMesh mesh = test::Icosphere(3, 80.0); // millimetres, like a brain
  FreeSurferSurface surface;
  surface.Vertices = mesh.Vertices.cast<float>();
  surface.Faces = mesh.Faces;
  surface.CreatedBy = "created by selfsim-test on Mon Dec 21 00:00:00 2026";
  if (footer)
  {
    surface.VolumeInfo.Present = true;
    surface.VolumeInfo.Lines = { "valid = 1  # volume info valid", "filename = orig.mgz",
      "volume = 256 256 256", "voxelsize = 1 1 1", "xras   = -1 0 0", "yras   = 0 0 -1",
      "zras   = 0 1 0", "cras   = 1.5 -17.25 20" };
  }
  return surface;
}

std::vector<char> Bytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}

void Store(const std::string& path, const std::vector<char>& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

bool ReaderFails(const std::string& path, bool applyCenter = false)
{
  vtkNew<vtkFreeSurferSurfaceReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetApplyCenterRAS(applyCenter);
  reader->Update();
  return reader->GetErrorCode() != 0 && reader->GetOutput()->GetNumberOfPoints() == 0;
}
} // namespace

TEST(FreeSurferSurface, RoundTripIsBitExactWithItsFooter)
{
  const FreeSurferSurface written = Sphere(true);
  const std::string path = Scratch("lh.sphere_test");
  ASSERT_EQ(WriteFreeSurferSurface(written, path), "");
  EXPECT_TRUE(vtkFreeSurferSurfaceReader::CanReadFile(path.c_str()));
  vtkNew<vtkFreeSurferSurfaceReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  ASSERT_EQ(reader->GetErrorCode(), 0u);
  vtkPolyData* out = reader->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), written.Vertices.rows());
  ASSERT_EQ(out->GetNumberOfCells(), written.Faces.rows());
  EXPECT_EQ(out->GetPoints()->GetDataType(), VTK_FLOAT);
  for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
  {
    const double* x = out->GetPoint(v);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(static_cast<float>(x[c]), written.Vertices(v, c)) << v;
    }
  }
  for (vtkIdType f = 0; f < out->GetNumberOfCells(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(out->GetCell(f)->GetPointId(c), written.Faces(f, c)) << f;
    }
  }
  auto* createdBy =
    vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("FreeSurferCreatedBy"));
  ASSERT_NE(createdBy, nullptr);
  EXPECT_EQ(createdBy->GetValue(0), written.CreatedBy);
  vtkDataArray* centre = out->GetFieldData()->GetArray("FreeSurferCenterRAS");
  ASSERT_NE(centre, nullptr);
  EXPECT_EQ(centre->GetComponent(0, 1), -17.25);
  EXPECT_EQ(out->GetFieldData()->GetArray("FreeSurferCenterRASApplied")->GetComponent(0, 0), 0);
  // Read and written again: the same bytes.
  FreeSurferSurface again;
  ASSERT_EQ(ReadFreeSurferSurface(path, again), "");
  EXPECT_TRUE(again.VolumeInfo.Valid);
  ASSERT_EQ(WriteFreeSurferSurface(again, Scratch("lh.sphere_again")), "");
  EXPECT_EQ(Bytes(path), Bytes(Scratch("lh.sphere_again")));
  // Scanner coordinates: moved by c_ras.
  reader->ApplyCenterRASOn();
  reader->Update();
  ASSERT_EQ(reader->GetErrorCode(), 0u);
  EXPECT_FLOAT_EQ(reader->GetOutput()->GetPoint(7)[0], written.Vertices(7, 0) + 1.5f);
  EXPECT_FLOAT_EQ(reader->GetOutput()->GetPoint(7)[2], written.Vertices(7, 2) + 20.0f);
  // vtkMeshReader finds the format by content (the name has no extension it knows).
  vtkNew<vtkMeshReader> any;
  any->SetFileName(path.c_str());
  any->Update();
  ASSERT_EQ(any->GetErrorCode(), 0u);
  EXPECT_EQ(any->GetOutput()->GetNumberOfCells(), written.Faces.rows());
}

TEST(FreeSurferMorphometry, AttachesValuesNamedAfterTheFile)
{
  const FreeSurferSurface surface = Sphere(false);
  const std::string path = Scratch("lh.sphere_plain");
  ASSERT_EQ(WriteFreeSurferSurface(surface, path), "");
  std::vector<float> sulc(static_cast<size_t>(surface.Vertices.rows()));
  for (size_t v = 0; v < sulc.size(); ++v)
  {
    sulc[v] = std::sin(0.37f * static_cast<float>(v)) * 3.25f;
  }
  const std::string sulcPath = Scratch("lh.sulc");
  ASSERT_EQ(WriteFreeSurferMorphometry(sulc, static_cast<int>(surface.Faces.rows()), sulcPath), "");
  vtkNew<vtkFreeSurferSurfaceReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkFreeSurferMorphometryReader> morphometry;
  morphometry->SetInputConnection(reader->GetOutputPort());
  morphometry->SetFileName(sulcPath.c_str());
  morphometry->Update();
  ASSERT_EQ(morphometry->GetErrorCode(), 0u);
  vtkDataArray* values = morphometry->GetOutput()->GetPointData()->GetArray("Sulc");
  ASSERT_NE(values, nullptr);
  for (size_t v = 0; v < sulc.size(); ++v)
  {
    EXPECT_EQ(static_cast<float>(values->GetComponent(static_cast<vtkIdType>(v), 0)), sulc[v]);
  }
  EXPECT_EQ(vtkFreeSurferMorphometryReader::DefaultArrayName("/x/lh.thickness"), "Thickness");
  EXPECT_EQ(vtkFreeSurferMorphometryReader::DefaultArrayName("curvature"), "Morphometry");
  morphometry->SetArrayName("Depth");
  morphometry->Update();
  EXPECT_NE(morphometry->GetOutput()->GetPointData()->GetArray("Depth"), nullptr);
  // Values for another surface: an error, no output.
  sulc.pop_back();
  ASSERT_EQ(WriteFreeSurferMorphometry(sulc, 0, sulcPath), "");
  morphometry->Modified(); // the same file name: VTK re-reads only when told
  morphometry->Update();
  EXPECT_NE(morphometry->GetErrorCode(), 0u);
  EXPECT_EQ(morphometry->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(FreeSurferSurface, BadFilesAreRefusedWithNoOutput)
{
  const std::string good = Scratch("lh.good");
  ASSERT_EQ(WriteFreeSurferSurface(Sphere(false), good), "");
  const std::vector<char> bytes = Bytes(good);
  EXPECT_TRUE(ReaderFails(Scratch("lh.missing")));
  EXPECT_TRUE(ReaderFails(good, true)); // c_ras asked for, no footer
  // Truncated in the faces, and in the vertices.
  std::vector<char> cut(bytes.begin(), bytes.end() - 7);
  Store(Scratch("lh.cut"), cut);
  EXPECT_TRUE(ReaderFails(Scratch("lh.cut")));
  cut.resize(60);
  Store(Scratch("lh.cut"), cut);
  EXPECT_TRUE(ReaderFails(Scratch("lh.cut")));
  // Another magic: a morphometry file read as a surface.
  ASSERT_EQ(WriteFreeSurferMorphometry({ 1.0f, 2.0f }, 0, Scratch("lh.curv")), "");
  EXPECT_TRUE(ReaderFails(Scratch("lh.curv")));
  EXPECT_FALSE(vtkFreeSurferSurfaceReader::CanReadFile(Scratch("lh.curv").c_str()));
  // A face index out of range (the last face's last corner set to the vertex count).
  FreeSurferSurface outOfRange = Sphere(false);
  outOfRange.Faces(outOfRange.Faces.rows() - 1, 2) = static_cast<int>(outOfRange.Vertices.rows());
  ASSERT_EQ(WriteFreeSurferSurface(outOfRange, Scratch("lh.range")), "");
  EXPECT_TRUE(ReaderFails(Scratch("lh.range")));
  // Garbage after the faces.
  std::vector<char> trailing = bytes;
  for (char c : std::string("\x00\x00\x00\x07junk", 8))
  {
    trailing.push_back(c);
  }
  Store(Scratch("lh.trailing"), trailing);
  EXPECT_TRUE(ReaderFails(Scratch("lh.trailing")));
  // Morphometry: a surface read as values, more than one value per vertex, truncated.
  std::vector<float> values;
  EXPECT_NE(ReadFreeSurferMorphometry(good, values), "");
  std::vector<char> morph = Bytes(Scratch("lh.curv"));
  morph[14] = 2; // values per vertex (the low byte of the third int32)
  Store(Scratch("lh.curv2"), morph);
  EXPECT_NE(ReadFreeSurferMorphometry(Scratch("lh.curv2"), values), "");
  morph = Bytes(Scratch("lh.curv"));
  morph.pop_back();
  Store(Scratch("lh.curv3"), morph);
  EXPECT_NE(ReadFreeSurferMorphometry(Scratch("lh.curv3"), values), "");
}

#include "vtkFreeSurferSurfaceWriter.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>

TEST(FreeSurferSurfaceWriter, WritesBackWhatWasReadByteForByte)
{
  const std::string path = Scratch("lh.written_by_test");
  ASSERT_EQ(WriteFreeSurferSurface(Sphere(true), path), "");
  std::vector<float> thickness(642);
  for (size_t v = 0; v < thickness.size(); ++v)
  {
    thickness[v] = 1.5f + 0.001f * static_cast<float>(v);
  }
  ASSERT_EQ(WriteFreeSurferMorphometry(thickness, 1280, Scratch("lh.thickness")), "");
  for (bool applyCenter : { false, true })
  {
    vtkNew<vtkFreeSurferSurfaceReader> reader;
    reader->SetFileName(path.c_str());
    reader->SetApplyCenterRAS(applyCenter);
    vtkNew<vtkFreeSurferMorphometryReader> morphometry;
    morphometry->SetInputConnection(reader->GetOutputPort());
    morphometry->SetFileName(Scratch("lh.thickness").c_str());
    vtkNew<vtkFreeSurferSurfaceWriter> writer;
    writer->SetInputConnection(morphometry->GetOutputPort());
    writer->SetFileName(Scratch("lh.rewritten").c_str());
    writer->SetMorphometryArrayName("Thickness");
    writer->SetMorphometryFileName(Scratch("lh.thickness_rewritten").c_str());
    ASSERT_EQ(writer->Write(), 1);
    ASSERT_EQ(writer->GetErrorCode(), 0u);
    // Back in tkregister coordinates (c_ras taken off again): the same bytes. Float rounding
    // of x + c − c can differ from x, so with c_ras only the coordinates are compared.
    if (!applyCenter)
    {
      EXPECT_EQ(Bytes(path), Bytes(Scratch("lh.rewritten")));
    }
    else
    {
      FreeSurferSurface a, b;
      ASSERT_EQ(ReadFreeSurferSurface(path, a), "");
      ASSERT_EQ(ReadFreeSurferSurface(Scratch("lh.rewritten"), b), "");
      EXPECT_LT((a.Vertices - b.Vertices).cwiseAbs().maxCoeff(), 1e-5f);
      EXPECT_EQ(a.Faces, b.Faces);
      EXPECT_EQ(a.VolumeInfo.Lines, b.VolumeInfo.Lines);
    }
    EXPECT_EQ(Bytes(Scratch("lh.thickness")), Bytes(Scratch("lh.thickness_rewritten")));
  }
  // Not triangles: a quad is an error, and so is a missing morphometry array.
  vtkNew<vtkPolyData> quad;
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 4; ++i)
  {
    points->InsertNextPoint(i % 2, i / 2, 0.0);
  }
  quad->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  const vtkIdType ids[4] = { 0, 1, 3, 2 };
  cells->InsertNextCell(4, ids);
  quad->SetPolys(cells);
  vtkNew<vtkFreeSurferSurfaceWriter> writer;
  writer->SetInputData(quad);
  writer->SetFileName(Scratch("lh.quad").c_str());
  writer->Write();
  EXPECT_NE(writer->GetErrorCode(), 0u);
  vtkSmartPointer<vtkPolyData> sphere = test::ToPolyData(test::Icosphere(1));
  writer->SetInputData(sphere);
  writer->SetMorphometryArrayName("Curv");
  writer->SetMorphometryFileName(Scratch("lh.nocurv").c_str());
  writer->Write();
  EXPECT_NE(writer->GetErrorCode(), 0u);
}

#include "vtkFreeSurferAnnotationReader.h"
#include "vtkFreeSurferAnnotationWriter.h"

#include <vtkUnsignedCharArray.h>

namespace
{
/// Big-endian int32s and strings, to build annotation files by hand.
struct AnnotationBytes
{
  std::vector<char> Bytes;
  void Int(std::int32_t value)
  {
    for (int shift = 24; shift >= 0; shift -= 8)
    {
      this->Bytes.push_back(static_cast<char>((static_cast<std::uint32_t>(value) >> shift) & 0xFF));
    }
  }
  void String(const std::string& text)
  {
    this->Int(static_cast<std::int32_t>(text.size() + 1));
    this->Bytes.insert(this->Bytes.end(), text.begin(), text.end());
    this->Bytes.push_back('\0');
  }
};

/// Four vertices: 0 and 2 "gyrus" (colour 10, 20, 30), 1 "sulcus" (200, 0, 5), 3 unlabeled; the
/// table (version 2) optionally left out.
std::vector<char> Annotation(bool table = true, int vertexOf3 = 3, bool oldTable = false)
{
  AnnotationBytes file;
  const std::int32_t gyrus = 10 + 256 * 20 + 65536 * 30, sulcus = 200 + 65536 * 5;
  file.Int(4);
  const std::int32_t pairs[4][2] = { { 0, gyrus }, { 1, sulcus }, { 2, gyrus }, { vertexOf3, 0 } };
  for (const auto& pair : pairs)
  {
    file.Int(pair[0]);
    file.Int(pair[1]);
  }
  if (!table)
  {
    return file.Bytes;
  }
  file.Int(1); // has a table
  if (oldTable)
  {
    file.Int(2); // the old format: the entry count, the name, then name, R, G, B, T per row
    file.String("NOFILE");
  }
  else
  {
    file.Int(-2); // version 2
    file.Int(2);  // rows
    file.String("NOFILE");
    file.Int(2); // entries
    file.Int(0);
  }
  file.String("gyrus");
  for (int value : { 10, 20, 30, 0 })
  {
    file.Int(value);
  }
  if (!oldTable)
  {
    file.Int(1);
  }
  file.String("sulcus");
  for (int value : { 200, 0, 5, 55 })
  {
    file.Int(value);
  }
  return file.Bytes;
}

bool AnnotationFails(vtkPolyData* mesh, const std::string& path)
{
  vtkNew<vtkFreeSurferAnnotationReader> reader;
  reader->SetInputData(mesh);
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetErrorCode() != 0 && reader->GetOutput()->GetNumberOfPoints() == 0;
}
} // namespace

TEST(FreeSurferAnnotation, LabelsAndTableAndBadFiles)
{
  vtkNew<vtkPolyData> mesh; // four points: the annotation needs only their count
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(4);
  for (vtkIdType p = 0; p < 4; ++p)
  {
    points->SetPoint(p, static_cast<double>(p), 0.0, 0.0);
  }
  mesh->SetPoints(points);
  Store(Scratch("lh.test.annot"), Annotation());
  vtkNew<vtkFreeSurferAnnotationReader> reader;
  reader->SetInputData(mesh);
  reader->SetFileName(Scratch("lh.test.annot").c_str());
  reader->Update();
  ASSERT_EQ(reader->GetErrorCode(), 0u);
  vtkPolyData* out = reader->GetOutput();
  vtkDataArray* labels = out->GetPointData()->GetArray("Annotation");
  ASSERT_NE(labels, nullptr);
  EXPECT_EQ(labels->GetComponent(0, 0), 0);
  EXPECT_EQ(labels->GetComponent(1, 0), 1);
  EXPECT_EQ(labels->GetComponent(2, 0), 0);
  EXPECT_EQ(labels->GetComponent(3, 0), -1);
  auto* names =
    vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("AnnotationNames"));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(1), "sulcus");
  auto* colours =
    vtkUnsignedCharArray::SafeDownCast(out->GetFieldData()->GetArray("AnnotationColours"));
  ASSERT_NE(colours, nullptr);
  EXPECT_EQ(colours->GetComponent(1, 0), 200);
  EXPECT_EQ(colours->GetComponent(1, 3), 200); // alpha = 255 − transparency 55
  // No table, a vertex out of range, truncated, another vertex count, no file.
  Store(Scratch("lh.notable.annot"), Annotation(false));
  EXPECT_TRUE(AnnotationFails(mesh, Scratch("lh.notable.annot")));
  Store(Scratch("lh.range.annot"), Annotation(true, 4));
  EXPECT_TRUE(AnnotationFails(mesh, Scratch("lh.range.annot")));
  std::vector<char> cut = Annotation();
  cut.resize(cut.size() - 3);
  Store(Scratch("lh.cut.annot"), cut);
  EXPECT_TRUE(AnnotationFails(mesh, Scratch("lh.cut.annot")));
  vtkSmartPointer<vtkPolyData> other = test::ToPolyData(test::Icosphere(1));
  EXPECT_TRUE(AnnotationFails(other, Scratch("lh.test.annot")));
  EXPECT_TRUE(AnnotationFails(mesh, Scratch("lh.none.annot")));

  // The old colour-table format reads the same labels, names and colours.
  Store(Scratch("lh.old.annot"), Annotation(true, 3, true));
  vtkNew<vtkFreeSurferAnnotationReader> old;
  old->SetInputData(mesh);
  old->SetFileName(Scratch("lh.old.annot").c_str());
  old->Update();
  ASSERT_EQ(old->GetErrorCode(), 0u);
  for (vtkIdType v = 0; v < 4; ++v)
  {
    EXPECT_EQ(old->GetOutput()->GetPointData()->GetArray("Annotation")->GetComponent(v, 0),
      labels->GetComponent(v, 0));
  }
  EXPECT_EQ(vtkStringArray::SafeDownCast(
              old->GetOutput()->GetFieldData()->GetAbstractArray("AnnotationNames"))
              ->GetValue(1),
    "sulcus");

  // Written back: the same bytes as the hand-built version-2 file but for the table's name, and
  // read again the same labels, names and colours.
  vtkNew<vtkFreeSurferAnnotationWriter> writer;
  writer->SetInputData(out);
  writer->SetFileName(Scratch("lh.written.annot").c_str());
  ASSERT_EQ(writer->Write(), 1);
  vtkNew<vtkFreeSurferAnnotationReader> again;
  again->SetInputData(mesh);
  again->SetFileName(Scratch("lh.written.annot").c_str());
  again->Update();
  ASSERT_EQ(again->GetErrorCode(), 0u);
  vtkPolyData* back = again->GetOutput();
  for (vtkIdType v = 0; v < 4; ++v)
  {
    EXPECT_EQ(
      back->GetPointData()->GetArray("Annotation")->GetComponent(v, 0), labels->GetComponent(v, 0));
  }
  for (int c = 0; c < 4; ++c)
  {
    EXPECT_EQ(back->GetFieldData()->GetArray("AnnotationColours")->GetComponent(1, c),
      colours->GetComponent(1, c));
  }
  // A segmentation without a table gets one; labels beyond it, or colours shared by two rows,
  // are refused and nothing is written.
  vtkNew<vtkPolyData> segmented;
  segmented->CopyStructure(mesh);
  vtkNew<vtkIntArray> segments;
  segments->SetName("SegmentId");
  for (int value : { 2, -1, 0, 1 })
  {
    segments->InsertNextValue(value);
  }
  segmented->GetPointData()->AddArray(segments);
  vtkNew<vtkFreeSurferAnnotationWriter> segmentWriter;
  segmentWriter->SetInputData(segmented);
  segmentWriter->SetArrayName("SegmentId");
  segmentWriter->SetFileName(Scratch("lh.segments.annot").c_str());
  ASSERT_EQ(segmentWriter->Write(), 1);
  selfsim::FreeSurferAnnotation read;
  ASSERT_EQ(selfsim::ReadFreeSurferAnnotation(Scratch("lh.segments.annot"), read), "");
  EXPECT_EQ(read.Labels, (std::vector<int>{ 2, -1, 0, 1 }));
  EXPECT_EQ(read.Names.size(), 3u);
  segments->SetValue(0, -4);
  segmented->Modified();
  segmentWriter->SetFileName(Scratch("lh.refused.annot").c_str());
  segmentWriter->Write();
  EXPECT_NE(segmentWriter->GetErrorCode(), 0u);
  EXPECT_FALSE(vtksys::SystemTools::FileExists(Scratch("lh.refused.annot")));
  selfsim::FreeSurferAnnotation twins;
  twins.Labels = { 0, 1 };
  twins.Names = { "a", "b" };
  twins.Colours = { { { 1, 2, 3, 255 } }, { { 1, 2, 3, 255 } } };
  EXPECT_NE(selfsim::WriteFreeSurferAnnotation(twins, Scratch("lh.twins.annot")), "");
}
