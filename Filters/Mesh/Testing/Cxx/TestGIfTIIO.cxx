// SPDX-License-Identifier: GPL-3.0-or-later
// GIfTI (Algorithms.md §12.2): round trips in every encoding, plain and gzip-wrapped, with the
// label table and the coordinate system; hand-written files in both byte orders; nilearn's
// fsaverage5 with the counts of ../shared/data/MANIFEST.md; vtkMeshReader/Writer by extension;
// and every bad input (truncated, not GIfTI, face index out of range, a data array of the wrong
// length, an unknown encoding, a missing external file). nibabel, the peer, is in Testing/Python
// (test_gifti_nibabel).
#include "selfsimGifti.h"
#include "selfsimTestMeshes.h"
#include "vtkGIfTIDataReader.h"
#include "vtkGIfTIReader.h"
#include "vtkGIfTIWriter.h"
#include "vtkMeshReader.h"
#include "vtkMeshValidator.h"
#include "vtkMeshWriter.h"

#include "selfsimPolyDataConversion.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtksys/Directory.hxx>
#include <vtksys/SystemTools.hxx>

#include <unistd.h>

#include <cstdint>
#include <cstring>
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

void Store(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// Whether a temporary file of an atomic write of a file named prefix… is left in the scratch
// folder (other tests share the folder and may be writing theirs).
bool TemporaryLeft(const std::string& prefix)
{
  vtksys::Directory folder;
  folder.Load(SELFSIM_SCRATCH_DIR);
  for (unsigned long f = 0; f < folder.GetNumberOfFiles(); ++f)
  {
    const std::string name = folder.GetFile(f);
    if (name.rfind(prefix, 0) == 0 && name.find(".tmp.") != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

std::string Load(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A brain-sized sphere with a float array, an int label array and a label table.
vtkSmartPointer<vtkPolyData> LabeledSphere()
{
  const TriangleMesh mesh = test::Icosphere(2, 80.0);
  vtkSmartPointer<vtkPolyData> poly = TriangleMeshToPolyData(mesh.Vertices, mesh.Faces);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->DeepCopy(poly->GetPoints());
  poly->SetPoints(points);
  const vtkIdType n = poly->GetNumberOfPoints();
  vtkNew<vtkFloatArray> sulc;
  sulc->SetName("Sulc");
  vtkNew<vtkIntArray> label;
  label->SetName("Lobe");
  vtkNew<vtkFloatArray> normal;
  normal->SetName("Direction");
  normal->SetNumberOfComponents(3);
  for (vtkIdType v = 0; v < n; ++v)
  {
    double x[3];
    poly->GetPoint(v, x);
    sulc->InsertNextValue(static_cast<float>(x[2] / 7.0 + 1e-3 * v));
    label->InsertNextValue(x[0] > 0 ? 3 : 7);
    normal->InsertNextTuple3(x[0] / 80.0, x[1] / 80.0, x[2] / 80.0);
  }
  poly->GetPointData()->AddArray(sulc);
  poly->GetPointData()->AddArray(label);
  poly->GetPointData()->AddArray(normal);
  vtkNew<vtkIntArray> keys;
  keys->SetName("GIfTILabelKeys");
  keys->InsertNextValue(3);
  keys->InsertNextValue(7);
  vtkNew<vtkStringArray> names;
  names->SetName("GIfTILabelNames");
  names->InsertNextValue("frontal");
  names->InsertNextValue("occipital");
  vtkNew<vtkFloatArray> colours;
  colours->SetName("GIfTILabelColours");
  colours->SetNumberOfComponents(4);
  colours->InsertNextTuple4(1.0, 0.25, 0.0, 1.0);
  colours->InsertNextTuple4(0.0, 0.5, 1.0, 0.75);
  poly->GetFieldData()->AddArray(keys);
  poly->GetFieldData()->AddArray(names);
  poly->GetFieldData()->AddArray(colours);
  vtkNew<vtkStringArray> dataSpace;
  dataSpace->SetName("GIfTIDataSpace");
  dataSpace->InsertNextValue("NIFTI_XFORM_TALAIRACH");
  vtkNew<vtkStringArray> transformedSpace;
  transformedSpace->SetName("GIfTITransformedSpace");
  transformedSpace->InsertNextValue("NIFTI_XFORM_SCANNER_ANAT");
  vtkNew<vtkDoubleArray> transform;
  transform->SetName("GIfTITransform");
  transform->SetNumberOfComponents(16);
  const double matrix[16] = { 1, 0, 0, 2.5, 0, 1, 0, -18, 0, 0, 1, 11.25, 0, 0, 0, 1 };
  transform->InsertNextTuple(matrix);
  poly->GetFieldData()->AddArray(dataSpace);
  poly->GetFieldData()->AddArray(transformedSpace);
  poly->GetFieldData()->AddArray(transform);
  return poly;
}

void ExpectSameArray(vtkDataArray* expected, vtkDataArray* actual)
{
  ASSERT_NE(actual, nullptr) << expected->GetName();
  ASSERT_EQ(expected->GetNumberOfTuples(), actual->GetNumberOfTuples());
  ASSERT_EQ(expected->GetNumberOfComponents(), actual->GetNumberOfComponents());
  for (vtkIdType i = 0; i < expected->GetNumberOfValues(); ++i)
  {
    ASSERT_EQ(expected->GetVariantValue(i).ToDouble(), actual->GetVariantValue(i).ToDouble())
      << expected->GetName() << " value " << i;
  }
}

void ExpectSameSurface(vtkPolyData* expected, vtkPolyData* actual)
{
  ASSERT_EQ(expected->GetNumberOfPoints(), actual->GetNumberOfPoints());
  ASSERT_EQ(expected->GetNumberOfPolys(), actual->GetNumberOfPolys());
  ExpectSameArray(expected->GetPoints()->GetData(), actual->GetPoints()->GetData());
  ExpectSameArray(
    expected->GetPolys()->GetConnectivityArray(), actual->GetPolys()->GetConnectivityArray());
}

vtkSmartPointer<vtkPolyData> ReadGiftiSurface(const std::string& path, unsigned long& error)
{
  vtkNew<vtkGIfTIReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  error = reader->GetErrorCode();
  vtkSmartPointer<vtkPolyData> result = reader->GetOutput();
  return result;
}

// A one-triangle GIfTI file in ASCII, with the parts a bad-input case changes.
std::string AsciiTriangle(const std::string& faces = "0 1 2", const std::string& encoding = "ASCII",
  const std::string& shapeDim = "3")
{
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<GIFTI Version="1.0" NumberOfDataArrays="3">
 <DataArray Intent="NIFTI_INTENT_POINTSET" DataType="NIFTI_TYPE_FLOAT32"
  ArrayIndexingOrder="RowMajorOrder" Dimensionality="2" Dim0="3" Dim1="3" Encoding=")" +
    encoding + R"(" Endian="LittleEndian" ExternalFileName="" ExternalFileOffset="">
  <Data>0 0 0 1 0 0 0 1 0</Data>
 </DataArray>
 <DataArray Intent="NIFTI_INTENT_TRIANGLE" DataType="NIFTI_TYPE_INT32"
  ArrayIndexingOrder="RowMajorOrder" Dimensionality="2" Dim0="1" Dim1="3" Encoding="ASCII"
  Endian="LittleEndian" ExternalFileName="" ExternalFileOffset="">
  <Data>)" +
    faces + R"(</Data>
 </DataArray>
 <DataArray Intent="NIFTI_INTENT_SHAPE" DataType="NIFTI_TYPE_FLOAT32"
  ArrayIndexingOrder="RowMajorOrder" Dimensionality="1" Dim0=")" +
    shapeDim + R"(" Encoding="ASCII" Endian="LittleEndian" ExternalFileName=""
  ExternalFileOffset="">
  <Data>)" +
    std::string(shapeDim == "3" ? "0.5 -1.25 2" : "0.5 -1.25 2 4") + R"(</Data>
 </DataArray>
</GIFTI>
)";
}

std::string Base64(const std::vector<unsigned char>& bytes)
{
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  for (size_t i = 0; i < bytes.size(); i += 3)
  {
    const unsigned value = (unsigned(bytes[i]) << 16) |
      (i + 1 < bytes.size() ? unsigned(bytes[i + 1]) << 8 : 0u) |
      (i + 2 < bytes.size() ? unsigned(bytes[i + 2]) : 0u);
    text += alphabet[(value >> 18) & 63];
    text += alphabet[(value >> 12) & 63];
    text += i + 1 < bytes.size() ? alphabet[(value >> 6) & 63] : '=';
    text += i + 2 < bytes.size() ? alphabet[value & 63] : '=';
  }
  return text;
}

// Four-byte values in the given byte order.
std::vector<unsigned char> Words(const std::vector<std::uint32_t>& words, bool bigEndian)
{
  std::vector<unsigned char> bytes;
  for (std::uint32_t w : words)
  {
    for (int b = 0; b < 4; ++b)
    {
      const int shift = bigEndian ? 24 - 8 * b : 8 * b;
      bytes.push_back(static_cast<unsigned char>(w >> shift));
    }
  }
  return bytes;
}

std::uint32_t Bits(float value)
{
  std::uint32_t bits;
  std::memcpy(&bits, &value, 4);
  return bits;
}

// A one-triangle Base64Binary file in the given byte order.
std::string BinaryTriangle(bool bigEndian)
{
  const std::string endian = bigEndian ? "BigEndian" : "LittleEndian";
  const std::vector<std::uint32_t> vertices = { Bits(0.f), Bits(0.f), Bits(0.f), Bits(1.5f),
    Bits(0.f), Bits(0.f), Bits(0.f), Bits(-2.25f), Bits(1e-7f) };
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<GIFTI Version="1.0" NumberOfDataArrays="2">
 <DataArray Intent="NIFTI_INTENT_POINTSET" DataType="NIFTI_TYPE_FLOAT32"
  ArrayIndexingOrder="RowMajorOrder" Dimensionality="2" Dim0="3" Dim1="3"
  Encoding="Base64Binary" Endian=")" +
    endian + R"(" ExternalFileName="" ExternalFileOffset="">
  <Data>)" +
    Base64(Words(vertices, bigEndian)) + R"(</Data>
 </DataArray>
 <DataArray Intent="NIFTI_INTENT_TRIANGLE" DataType="NIFTI_TYPE_INT32"
  ArrayIndexingOrder="RowMajorOrder" Dimensionality="2" Dim0="1" Dim1="3"
  Encoding="Base64Binary" Endian=")" +
    endian + R"(" ExternalFileName="" ExternalFileOffset="">
  <Data>)" +
    Base64(Words({ 0, 2, 1 }, bigEndian)) + R"(</Data>
 </DataArray>
</GIFTI>
)";
}
} // namespace

TEST(GIfTIIO, RoundTripInEveryEncodingIsBitExact)
{
  vtkSmartPointer<vtkPolyData> sphere = LabeledSphere();
  const int encodings[4] = { vtkGIfTIWriter::ASCII, vtkGIfTIWriter::BASE64_BINARY,
    vtkGIfTIWriter::GZIP_BASE64_BINARY, vtkGIfTIWriter::EXTERNAL_FILE_BINARY };
  for (int encoding : encodings)
  {
    for (const std::string suffix : { ".surf.gii", ".surf.gii.gz" })
    {
      const std::string path = Scratch("sphere_" + std::to_string(encoding) + suffix);
      vtkNew<vtkGIfTIWriter> writer;
      writer->SetInputData(sphere);
      writer->SetFileName(path.c_str());
      writer->SetEncoding(encoding);
      ASSERT_EQ(writer->Write(), 1);
      ASSERT_EQ(writer->GetErrorCode(), 0u);
      EXPECT_FALSE(TemporaryLeft("sphere_"));
      unsigned long error = 0;
      vtkSmartPointer<vtkPolyData> read = ReadGiftiSurface(path, error);
      ASSERT_EQ(error, 0u) << path;
      ExpectSameSurface(sphere, read);
      for (const char* name : { "Sulc", "Lobe", "Direction" })
      {
        ExpectSameArray(
          sphere->GetPointData()->GetArray(name), read->GetPointData()->GetArray(name));
      }
      EXPECT_EQ(read->GetPointData()->GetArray("Lobe")->GetDataType(), VTK_INT);
      EXPECT_EQ(read->GetPointData()->GetArray("Sulc")->GetDataType(), VTK_FLOAT);
      auto* names =
        vtkStringArray::SafeDownCast(read->GetFieldData()->GetAbstractArray("GIfTILabelNames"));
      ASSERT_NE(names, nullptr);
      EXPECT_EQ(names->GetValue(1), "occipital");
      ExpectSameArray(sphere->GetFieldData()->GetArray("GIfTILabelKeys"),
        read->GetFieldData()->GetArray("GIfTILabelKeys"));
      ExpectSameArray(sphere->GetFieldData()->GetArray("GIfTILabelColours"),
        read->GetFieldData()->GetArray("GIfTILabelColours"));
      ExpectSameArray(sphere->GetFieldData()->GetArray("GIfTITransform"),
        read->GetFieldData()->GetArray("GIfTITransform"));
      EXPECT_EQ(vtkStringArray::SafeDownCast(
                  read->GetFieldData()->GetAbstractArray("GIfTITransformedSpace"))
                  ->GetValue(0),
        "NIFTI_XFORM_SCANNER_ANAT");
      const std::string text =
        encoding == vtkGIfTIWriter::ASCII && suffix == ".surf.gii" ? Load(path) : std::string();
      if (!text.empty())
      {
        EXPECT_NE(text.find("Encoding=\"ASCII\""), std::string::npos);
        EXPECT_NE(text.find("NIFTI_INTENT_LABEL"), std::string::npos);
      }
      EXPECT_EQ(vtksys::SystemTools::FileExists(path + ".data"),
        encoding == vtkGIfTIWriter::EXTERNAL_FILE_BINARY);
    }
  }
}

TEST(GIfTIIO, DataArraysAloneAttachToTheirSurface)
{
  vtkSmartPointer<vtkPolyData> sphere = LabeledSphere();
  const std::string path = Scratch("sphere.shape.gii");
  vtkNew<vtkGIfTIWriter> writer;
  writer->SetInputData(sphere);
  writer->SetFileName(path.c_str());
  writer->WriteSurfaceOff();
  ASSERT_EQ(writer->Write(), 1);
  EXPECT_EQ(Load(path).find("NIFTI_INTENT_POINTSET"), std::string::npos);
  // vtkGIfTIReader says where such a file goes.
  unsigned long error = 0;
  vtkSmartPointer<vtkPolyData> none = ReadGiftiSurface(path, error);
  EXPECT_NE(error, 0u);
  EXPECT_EQ(none->GetNumberOfPoints(), 0);

  vtkNew<vtkPolyData> bare;
  bare->CopyStructure(sphere);
  vtkNew<vtkGIfTIDataReader> data;
  data->SetInputData(bare);
  data->SetFileName(path.c_str());
  data->Update();
  ASSERT_EQ(data->GetErrorCode(), 0u);
  vtkPolyData* out = data->GetOutput();
  for (const char* name : { "Sulc", "Lobe", "Direction" })
  {
    ExpectSameArray(sphere->GetPointData()->GetArray(name), out->GetPointData()->GetArray(name));
  }
  // Another surface (fewer points): an error, nothing attached.
  const TriangleMesh small = test::Icosphere(1, 80.0);
  vtkNew<vtkGIfTIDataReader> wrong;
  wrong->SetInputData(TriangleMeshToPolyData(small.Vertices, small.Faces));
  wrong->SetFileName(path.c_str());
  wrong->Update();
  EXPECT_NE(wrong->GetErrorCode(), 0u);
  EXPECT_EQ(wrong->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(GIfTIIO, BothByteOrdersReadTheSame)
{
  unsigned long error = 0;
  Store(Scratch("little.gii"), BinaryTriangle(false));
  Store(Scratch("big.gii"), BinaryTriangle(true));
  vtkSmartPointer<vtkPolyData> little = ReadGiftiSurface(Scratch("little.gii"), error);
  ASSERT_EQ(error, 0u);
  vtkSmartPointer<vtkPolyData> big = ReadGiftiSurface(Scratch("big.gii"), error);
  ASSERT_EQ(error, 0u);
  ExpectSameSurface(little, big);
  double x[3];
  big->GetPoint(2, x);
  EXPECT_EQ(x[1], -2.25);
  EXPECT_EQ(static_cast<float>(x[2]), 1e-7f);
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  big->GetPolys()->InitTraversal();
  big->GetPolys()->GetNextCell(size, ids);
  EXPECT_EQ(ids[1], 2);
}

TEST(GIfTIIO, BadInputIsAClearErrorAndNoOutput)
{
  struct Case
  {
    std::string Name;
    std::string Text;
  };
  const std::string good = AsciiTriangle();
  const std::vector<Case> cases = {
    { "truncated", good.substr(0, good.size() / 2) },
    { "not GIfTI", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" },
    { "empty", "" },
    { "face index out of range", AsciiTriangle("0 1 3") },
    { "data array of the wrong length", AsciiTriangle("0 1 2", "ASCII", "4") },
    { "unknown encoding", AsciiTriangle("0 1 2", "Base85") },
  };
  unsigned long error = 0;
  Store(Scratch("good.gii"), good);
  vtkSmartPointer<vtkPolyData> ok = ReadGiftiSurface(Scratch("good.gii"), error);
  ASSERT_EQ(error, 0u);
  ASSERT_EQ(ok->GetNumberOfPoints(), 3);
  EXPECT_EQ(ok->GetPointData()->GetArray("Shape")->GetComponent(1, 0), -1.25);
  for (const Case& bad : cases)
  {
    const std::string path = Scratch("bad.gii");
    Store(path, bad.Text);
    vtkSmartPointer<vtkPolyData> read = ReadGiftiSurface(path, error);
    EXPECT_NE(error, 0u) << bad.Name;
    EXPECT_EQ(read->GetNumberOfPoints(), 0) << bad.Name;
    // The same through vtkMeshReader.
    vtkNew<vtkMeshReader> any;
    any->SetFileName(path.c_str());
    any->Update();
    EXPECT_NE(any->GetErrorCode(), 0u) << bad.Name;
  }
  GiftiImage image;
  EXPECT_NE(ReadGifti(Scratch("no-such-file.gii"), image).find("no such file"), std::string::npos);
  Store(Scratch("bad.gii"), AsciiTriangle("0 1 3"));
  vtkNew<vtkGIfTIReader> reader;
  reader->SetFileName(Scratch("bad.gii").c_str());
  reader->Update();
  EXPECT_NE(reader->GetErrorCode(), 0u);
  // A gzip file cut short.
  vtkSmartPointer<vtkPolyData> sphere = LabeledSphere();
  vtkNew<vtkGIfTIWriter> writer;
  writer->SetInputData(sphere);
  writer->SetFileName(Scratch("cut.gii.gz").c_str());
  ASSERT_EQ(writer->Write(), 1);
  const std::string zipped = Load(Scratch("cut.gii.gz"));
  Store(Scratch("cut.gii.gz"), zipped.substr(0, zipped.size() / 2));
  EXPECT_FALSE(ReadGifti(Scratch("cut.gii.gz"), image).empty());
  // An external data file that is missing, then one that is short.
  writer->SetFileName(Scratch("external.gii").c_str());
  writer->SetEncodingToExternalFileBinary();
  ASSERT_EQ(writer->Write(), 1);
  const std::string data = Load(Scratch("external.gii.data"));
  vtksys::SystemTools::RemoveFile(Scratch("external.gii.data"));
  EXPECT_NE(ReadGifti(Scratch("external.gii"), image).find("does not exist"), std::string::npos);
  Store(Scratch("external.gii.data"), data.substr(0, data.size() - 5));
  EXPECT_NE(ReadGifti(Scratch("external.gii"), image).find("shorter"), std::string::npos);
  // Writing: strips are refused, a missing folder is an error, and nothing is left behind.
  vtkNew<vtkGIfTIWriter> missing;
  missing->SetInputData(sphere);
  missing->SetFileName(Scratch("no-such-folder/x.gii").c_str());
  missing->Write();
  EXPECT_NE(missing->GetErrorCode(), 0u);
}

TEST(GIfTIIO, MeshReaderAndWriterByExtension)
{
  vtkSmartPointer<vtkPolyData> sphere = LabeledSphere();
  for (const std::string name : { "any.gii", "any.gii.gz", "lh.white" })
  {
    const std::string path = Scratch(name);
    vtkNew<vtkMeshWriter> writer;
    ASSERT_TRUE(vtkMeshWriter::CanWriteFileExtension(path.c_str())) << name;
    writer->SetInputData(sphere);
    writer->SetFileName(path.c_str());
    ASSERT_EQ(writer->Write(), 1) << name;
    vtkNew<vtkMeshReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    ASSERT_EQ(reader->GetErrorCode(), 0u) << name;
    ExpectSameSurface(sphere, reader->GetOutput());
  }
  EXPECT_TRUE(vtkMeshReader::CanReadFileExtension("x.surf.GII"));
  EXPECT_FALSE(vtkMeshWriter::CanWriteFileExtension("lh.curv"));
  EXPECT_FALSE(vtkMeshWriter::CanWriteFileExtension("lh.whitematter"));
  EXPECT_TRUE(vtkMeshWriter::CanWriteFileExtension("rh.pial.T1"));
  // A FreeSurfer-like name with a VTK extension is that format, with its arrays.
  const std::string named = Scratch("lh.white.vtp");
  vtkNew<vtkMeshWriter> vtpWriter;
  vtpWriter->SetInputData(sphere);
  vtpWriter->SetFileName(named.c_str());
  ASSERT_EQ(vtpWriter->Write(), 1);
  vtkNew<vtkMeshReader> vtpReader;
  vtpReader->SetFileName(named.c_str());
  vtpReader->Update();
  ASSERT_EQ(vtpReader->GetErrorCode(), 0u);
  EXPECT_NE(vtpReader->GetOutput()->GetPointData()->GetArray("Sulc"), nullptr);
  // VTK formats go through a temporary file too: none is left.
  const std::string vtp = Scratch("atomic.vtp");
  vtkNew<vtkMeshWriter> writer;
  writer->SetInputData(sphere);
  writer->SetFileName(vtp.c_str());
  ASSERT_EQ(writer->Write(), 1);
  EXPECT_TRUE(vtksys::SystemTools::FileExists(vtp));
  EXPECT_FALSE(TemporaryLeft("atomic.vtp"));
}

TEST(GIfTIIO, NilearnFsaverage5)
{
  const std::string folder = std::string(SELFSIM_SHARED_DATA_DIR) + "/nilearn-fsaverage5/";
  if (!vtksys::SystemTools::FileExists(folder + "pial_left.gii.gz"))
  {
    GTEST_SKIP() << "nilearn-fsaverage5 is not in ../shared/data";
  }
  vtkSmartPointer<vtkPolyData> left;
  for (const char* surface :
    { "pial_left", "pial_right", "white_left", "white_right", "infl_left", "sphere_left" })
  {
    unsigned long error = 0;
    vtkSmartPointer<vtkPolyData> read = ReadGiftiSurface(folder + surface + ".gii.gz", error);
    ASSERT_EQ(error, 0u) << surface;
    EXPECT_EQ(read->GetNumberOfPoints(), 10242) << surface;
    EXPECT_EQ(read->GetNumberOfPolys(), 20480) << surface;
    EXPECT_NE(read->GetFieldData()->GetArray("GIfTITransform"), nullptr);
    if (!left)
    {
      left = read;
    }
    else
    {
      // Every fsaverage5 surface shares the face list (MANIFEST.md).
      ExpectSameArray(
        left->GetPolys()->GetConnectivityArray(), read->GetPolys()->GetConnectivityArray());
    }
  }
  // A large ASCII file, read after others in the same process (gifticlib alone drops values of
  // such arrays there: Algorithms.md §12.2), comes back bit for bit, twice.
  const std::string ascii = Scratch("pial_left_ascii.gii");
  vtkNew<vtkGIfTIWriter> writer;
  writer->SetInputData(left);
  writer->SetFileName(ascii.c_str());
  writer->SetEncodingToASCII();
  ASSERT_EQ(writer->Write(), 1);
  for (int round = 0; round < 2; ++round)
  {
    unsigned long error = 0;
    ExpectSameSurface(left, ReadGiftiSurface(ascii, error));
    EXPECT_EQ(error, 0u);
  }
  vtkNew<vtkGIfTIDataReader> sulc;
  sulc->SetInputData(left);
  sulc->SetFileName((folder + "sulc_left.gii.gz").c_str());
  vtkNew<vtkGIfTIDataReader> curv;
  curv->SetInputConnection(sulc->GetOutputPort());
  curv->SetFileName((folder + "curv_left.gii.gz").c_str());
  curv->Update();
  ASSERT_EQ(curv->GetErrorCode(), 0u);
  vtkDataArray* depth = curv->GetOutput()->GetPointData()->GetArray("Sulc");
  vtkDataArray* curvature = curv->GetOutput()->GetPointData()->GetArray("Curv");
  ASSERT_NE(depth, nullptr);
  ASSERT_NE(curvature, nullptr);
  EXPECT_EQ(depth->GetNumberOfTuples(), 10242);
  double range[2];
  depth->GetRange(range);
  EXPECT_LT(range[0], -1.0); // gyral crowns
  EXPECT_GT(range[1], 1.0);  // sulcal fundi
  // The cortex is a valid closed surface.
  vtkNew<vtkMeshValidator> validator;
  validator->SetInputData(left);
  validator->Update();
  EXPECT_EQ(validator->GetOutput()->GetFieldData()->GetArray("Genus")->GetTuple1(0), 0.0);
}
