// SPDX-License-Identifier: GPL-3.0-or-later
// vtkOFFReader / vtkOFFWriter (malformed files included) and vtkMeshReader / vtkMeshWriter
// round trips through every supported format.
#include "vtkMeshReader.h"
#include "vtkMeshWriter.h"
#include "vtkOFFReader.h"
#include "vtkOFFWriter.h"

#include "selfsimTestMeshes.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtksys/Directory.hxx>
#include <vtksys/SystemTools.hxx>

#include <gtest/gtest.h>

#include <fstream>
#include <string>

using selfsim::test::DataFile;
using selfsim::test::ScratchFile;

namespace
{
std::string WriteText(const std::string& name, const std::string& text)
{
  const std::string path = ScratchFile(name);
  std::ofstream(path) << text;
  return path;
}

vtkSmartPointer<vtkPolyData> ReadOFF(const std::string& path, unsigned long* code)
{
  vtkNew<vtkOFFReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  *code = reader->GetErrorCode();
  vtkSmartPointer<vtkPolyData> output = reader->GetOutput();
  return output;
}
} // namespace

TEST(OFFReader, ReadsRealFile)
{
  unsigned long code = 1;
  auto mesh = ReadOFF(DataFile("joint.off"), &code);
  EXPECT_EQ(code, 0u);
  EXPECT_EQ(mesh->GetNumberOfPoints(), 221);
  EXPECT_EQ(mesh->GetNumberOfPolys(), 446);
}

TEST(OFFReader, HeaderVariantsCommentsAndPolygons)
{
  unsigned long code = 1;
  // Counts on the header line, comments, blank lines, a quad.
  auto mesh = ReadOFF(WriteText("variant.off",
                        "OFF 5 2 0 # counts here\n\n# a comment\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                        "0.5 0.5 1 # apex\n4 0 1 2 3\n3 0 1 4\n"),
    &code);
  EXPECT_EQ(code, 0u);
  EXPECT_EQ(mesh->GetNumberOfPoints(), 5);
  EXPECT_EQ(mesh->GetNumberOfPolys(), 2);
  EXPECT_EQ(mesh->GetPolys()->GetNumberOfConnectivityIds(), 7);
  double p[3];
  mesh->GetPoint(4, p);
  EXPECT_EQ(p[2], 1.0);

  auto colored = ReadOFF(WriteText("colored.off",
                           "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 128\n"
                           "3 0 1 2\n"),
    &code);
  EXPECT_EQ(code, 0u);
  auto* colors = vtkUnsignedCharArray::SafeDownCast(colored->GetPointData()->GetArray("Colors"));
  ASSERT_NE(colors, nullptr);
  EXPECT_EQ(colors->GetNumberOfComponents(), 4);
  EXPECT_EQ(colors->GetTypedComponent(1, 1), 255);
  EXPECT_EQ(colors->GetTypedComponent(2, 3), 128);

  auto normals = ReadOFF(
    WriteText("normals.off", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n"),
    &code);
  EXPECT_EQ(code, 0u);
  ASSERT_NE(normals->GetPointData()->GetNormals(), nullptr);
  EXPECT_EQ(normals->GetPointData()->GetNormals()->GetComponent(2, 2), 1.0);
}

TEST(OFFReader, MalformedFilesAreErrors)
{
  const std::pair<const char*, const char*> cases[] = {
    { "empty.off", "" },
    { "noheader.off", "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" },
    { "nocounts.off", "OFF\n" },
    { "badcounts.off", "OFF\n-3 1 0\n" },
    { "shortvertices.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n" },
    { "notanumber.off", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n" },
    { "twovalues.off", "OFF\n3 1 0\n0 0\n1 0 0\n0 1 0\n3 0 1 2\n" },
    { "shortfaces.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" },
    { "outofrange.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n" },
    { "negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n" },
    { "twovertexface.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n" },
    { "truncatedface.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n" },
    { "binary.off", "OFF BINARY\n" },
    { "variant.off2", "XOFF\n3 1 0\n" },
  };
  for (const auto& entry : cases)
  {
    unsigned long code = 0;
    auto mesh = ReadOFF(WriteText(entry.first, entry.second), &code);
    EXPECT_EQ(code, static_cast<unsigned long>(vtkErrorCode::FileFormatError)) << entry.first;
    EXPECT_EQ(mesh->GetNumberOfPoints(), 0) << entry.first;
    EXPECT_EQ(mesh->GetNumberOfCells(), 0) << entry.first;
  }
  unsigned long code = 0;
  ReadOFF(ScratchFile("does-not-exist.off"), &code);
  EXPECT_EQ(code, static_cast<unsigned long>(vtkErrorCode::CannotOpenFileError));
}

TEST(OFFWriter, RoundTripIsExact)
{
  const selfsim::TriangleMesh sphere = selfsim::test::Icosphere(2, 1.2345678901234567);
  vtkSmartPointer<vtkPolyData> mesh = selfsim::test::ToPolyData(sphere);
  vtkNew<vtkOFFWriter> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(ScratchFile("roundtrip.off").c_str());
  ASSERT_EQ(writer->Write(), 1);
  unsigned long code = 1;
  auto back = ReadOFF(ScratchFile("roundtrip.off"), &code);
  ASSERT_EQ(code, 0u);
  ASSERT_EQ(back->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  ASSERT_EQ(back->GetNumberOfPolys(), mesh->GetNumberOfPolys());
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3];
    mesh->GetPoint(p, a);
    back->GetPoint(p, b);
    EXPECT_EQ(a[0], b[0]);
    EXPECT_EQ(a[1], b[1]);
    EXPECT_EQ(a[2], b[2]);
  }
  // Atomic: the write goes through a temporary file in the same folder, renamed over the
  // target. A target the rename cannot replace (a folder of that name): an error, the folder
  // left as it was and no temporary file behind.
  const std::string blocked = ScratchFile("blocked.off");
  vtksys::SystemTools::RemoveADirectory(blocked);
  vtksys::SystemTools::RemoveFile(blocked);
  ASSERT_TRUE(vtksys::SystemTools::MakeDirectory(blocked));
  writer->SetFileName(blocked.c_str());
  writer->SetGlobalWarningDisplay(0);
  writer->Write();
  writer->SetGlobalWarningDisplay(1);
  EXPECT_NE(writer->GetErrorCode(), 0u);
  EXPECT_TRUE(vtksys::SystemTools::FileIsDirectory(blocked));
  vtksys::Directory folder;
  ASSERT_TRUE(folder.Load(vtksys::SystemTools::GetFilenamePath(blocked)));
  for (unsigned long k = 0; k < folder.GetNumberOfFiles(); ++k)
  {
    const std::string name = folder.GetFile(k);
    EXPECT_NE(name.rfind("blocked.off.tmp.", 0), 0u) << name;
    EXPECT_NE(name.rfind("roundtrip.off.tmp.", 0), 0u) << name;
  }
  // A folder that does not exist: an error.
  writer->SetFileName(ScratchFile("no-such-folder/roundtrip.off").c_str());
  writer->SetGlobalWarningDisplay(0);
  writer->Write();
  writer->SetGlobalWarningDisplay(1);
  EXPECT_NE(writer->GetErrorCode(), 0u);
}

TEST(MeshReaderWriter, RoundTripThroughEveryFormat)
{
  vtkNew<vtkMeshReader> reader;
  reader->SetFileName(DataFile("hand_lowres.obj").c_str());
  reader->Update();
  vtkPolyData* original = reader->GetOutput();
  ASSERT_EQ(original->GetNumberOfPoints(), 810);
  for (const char* extension : { ".vtp", ".vtk", ".ply", ".obj", ".stl", ".off", ".VTP" })
  {
    for (bool binary : { true, false })
    {
      const std::string path =
        ScratchFile(std::string("roundtrip") + (binary ? "b" : "a") + extension);
      vtkNew<vtkMeshWriter> writer;
      writer->SetInputData(original);
      writer->SetFileName(path.c_str());
      writer->SetBinary(binary);
      ASSERT_EQ(writer->Write(), 1) << path;
      vtkNew<vtkMeshReader> back;
      back->SetFileName(path.c_str());
      back->Update();
      EXPECT_EQ(back->GetErrorCode(), 0u) << path;
      EXPECT_EQ(back->GetOutput()->GetNumberOfPoints(), 810) << path;
      EXPECT_EQ(back->GetOutput()->GetNumberOfPolys(), 1602) << path;
    }
  }
  EXPECT_TRUE(vtkMeshReader::CanReadFileExtension("a/b/c.OFF"));
  EXPECT_FALSE(vtkMeshReader::CanReadFileExtension("mesh.xyz"));
  EXPECT_TRUE(vtkMeshWriter::CanWriteFileExtension("x.stl"));
}

TEST(MeshReaderWriter, Errors)
{
  vtkNew<vtkMeshReader> reader;
  reader->SetFileName(ScratchFile("missing.obj").c_str());
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), static_cast<unsigned long>(vtkErrorCode::CannotOpenFileError));
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);

  reader->SetFileName(WriteText("mesh.xyz", "1 2 3\n").c_str());
  reader->Update();
  EXPECT_EQ(
    reader->GetErrorCode(), static_cast<unsigned long>(vtkErrorCode::UnrecognizedFileTypeError));

  reader->SetFileName(WriteText("garbage.vtp", "this is not xml").c_str());
  reader->Update();
  EXPECT_NE(reader->GetErrorCode(), 0u);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);

  vtkNew<vtkMeshWriter> writer;
  writer->SetInputData(selfsim::test::ToPolyData(selfsim::test::Grid(2)));
  writer->SetFileName(ScratchFile("mesh.xyz").c_str());
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_EQ(
    writer->GetErrorCode(), static_cast<unsigned long>(vtkErrorCode::UnrecognizedFileTypeError));
}

TEST(MeshReaderWriter, TellsMNIObjFromWavefrontByContent)
{
  // The shared MNI BIC surface (vtk-data): a .obj that Wavefront's reader finds empty.
  const std::string mni = std::string(SELFSIM_SHARED_DATA_DIR) + "/vtk-data/mni-surface-mesh.obj";
  if (!vtksys::SystemTools::FileExists(mni))
  {
    GTEST_SKIP() << "vtk-data/mni-surface-mesh.obj is not in ../shared/data";
  }
  vtkNew<vtkMeshReader> reader;
  reader->SetFileName(mni.c_str());
  reader->Update();
  ASSERT_EQ(reader->GetErrorCode(), 0u);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 1558);
  EXPECT_GT(reader->GetOutput()->GetNumberOfPolys(), 0);
  // A Wavefront file still goes to the Wavefront reader.
  vtkNew<vtkMeshReader> wavefront;
  wavefront->SetFileName(SELFSIM_DATA_DIR "/hand_lowres.obj");
  wavefront->Update();
  ASSERT_EQ(wavefront->GetErrorCode(), 0u);
  EXPECT_EQ(wavefront->GetOutput()->GetNumberOfPoints(), 810);
}
